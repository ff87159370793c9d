#include <meso/render/framebuffer.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <vector>

namespace meso::render {

Framebuffer::Framebuffer(int width, int height, int samples)
    : mWidth(width), mHeight(height), mSamples(std::max(samples, 1)) {
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    mSamples = std::min(mSamples, int(maxSamples));
    glCreateTextures(GL_TEXTURE_2D, 1, &mResolved);
    glTextureStorage2D(mResolved, 1, GL_RGBA16F, width, height);
    glTextureParameteri(mResolved, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(mResolved, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCreateFramebuffers(1, &mResolveFramebuffer);
    glNamedFramebufferTexture(mResolveFramebuffer, GL_COLOR_ATTACHMENT0, mResolved, 0);
    glCreateRenderbuffers(1, &mDepth);
    if (mSamples > 1) {
        glCreateFramebuffers(1, &mDrawFramebuffer);
        glCreateRenderbuffers(1, &mColor);
        glNamedRenderbufferStorageMultisample(mColor, mSamples, GL_RGBA16F, width, height);
        glNamedRenderbufferStorageMultisample(mDepth, mSamples, GL_DEPTH_COMPONENT24, width,
                                              height);
        glNamedFramebufferRenderbuffer(mDrawFramebuffer, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       mColor);
    } else {
        mDrawFramebuffer = mResolveFramebuffer;
        glNamedRenderbufferStorage(mDepth, GL_DEPTH_COMPONENT24, width, height);
    }
    glNamedFramebufferRenderbuffer(mDrawFramebuffer, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, mDepth);
}

Framebuffer::~Framebuffer() {
    if (mDrawFramebuffer != mResolveFramebuffer) glDeleteFramebuffers(1, &mDrawFramebuffer);
    glDeleteFramebuffers(1, &mResolveFramebuffer);
    if (mColor) glDeleteRenderbuffers(1, &mColor);
    glDeleteRenderbuffers(1, &mDepth);
    glDeleteTextures(1, &mResolved);
}

void Framebuffer::bindForDrawing() const {
    glBindFramebuffer(GL_FRAMEBUFFER, mDrawFramebuffer);
    glViewport(0, 0, mWidth, mHeight);
}

void Framebuffer::resolve() const {
    if (mSamples > 1)
        glBlitNamedFramebuffer(mDrawFramebuffer, mResolveFramebuffer, 0, 0, mWidth, mHeight, 0, 0,
                               mWidth, mHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

unsigned Framebuffer::resolvedTexture() const {
    resolve();
    return mResolved;
}

Image Framebuffer::readColor() const {
    resolve();
    std::vector<float> rgba(size_t(mWidth) * size_t(mHeight) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mResolveFramebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, mWidth, mHeight, GL_RGBA, GL_FLOAT, rgba.data());
    Image image(mWidth, mHeight, 3);
    for (int y = 0; y < mHeight; ++y) {
        const float* src = rgba.data() + size_t(mHeight - 1 - y) * size_t(mWidth) * 4;
        float* dst = image.pixel(0, y);
        for (int x = 0; x < mWidth; ++x, src += 4, dst += 3)
            dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
    }
    return image;
}

} // namespace meso::render
