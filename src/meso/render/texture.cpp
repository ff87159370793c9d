#include <meso/render/texture.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace meso::render {

namespace {

// Rows bottom-up (GL's first row is v = 0), `outChannels` values per texel.
std::vector<float> flippedTexels(const Image& image, int outChannels, bool grey) {
    const int w = image.width(), h = image.height(), c = image.channels();
    std::vector<float> out(size_t(w) * size_t(h) * size_t(outChannels));
    for (int y = 0; y < h; ++y) {
        const float* src = image.pixel(0, h - 1 - y);
        float* dst = out.data() + size_t(y) * size_t(w) * size_t(outChannels);
        for (int x = 0; x < w; ++x, src += c, dst += outChannels)
            for (int k = 0; k < outChannels; ++k)
                dst[k] = k == 3 ? (c == 4 ? src[3] : 1.0f)
                         : grey ? src[0]
                                : src[std::min(k, c - 1)];
    }
    return out;
}

GLenum formatOfChannels(int channels) {
    const GLenum formats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    return formats[std::clamp(channels, 1, 4) - 1];
}

} // namespace

Texture::Texture(int width, int height, int levels, unsigned internalFormat)
    : mWidth(width), mHeight(height) {
    glCreateTextures(GL_TEXTURE_2D, 1, &mId);
    glTextureStorage2D(mId, levels, internalFormat, width, height);
    glTextureParameteri(mId, GL_TEXTURE_MIN_FILTER,
                        levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(mId, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(mId, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(mId, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

Texture Texture::fromMap(const Image& image, TextureKind kind) {
    const bool single = kind == TextureKind::kHeight || kind == TextureKind::kGloss;
    const int channels = single ? 1 : 4;
    const GLenum internal = kind == TextureKind::kColor    ? GL_RGBA16F
                            : kind == TextureKind::kNormal ? GL_RGBA16
                            : kind == TextureKind::kHeight ? GL_R32F
                                                           : GL_R16;
    const std::vector<float> texels =
        flippedTexels(image, channels, !single && image.channels() < 3);
    Texture texture(image.width(), image.height(), fullMipLevels(image.width(), image.height()),
                    internal);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(texture.mId, 0, 0, 0, image.width(), image.height(),
                        single ? GL_RED : GL_RGBA, GL_FLOAT, texels.data());
    texture.generateMipmaps();
    return texture;
}

Texture::~Texture() {
    if (mId) glDeleteTextures(1, &mId);
}

Texture::Texture(Texture&& other) noexcept
    : mId(other.mId), mWidth(other.mWidth), mHeight(other.mHeight) {
    other.mId = 0;
}

Texture& Texture::operator=(Texture&& other) noexcept {
    if (this != &other) {
        if (mId) glDeleteTextures(1, &mId);
        mId = other.mId, mWidth = other.mWidth, mHeight = other.mHeight;
        other.mId = 0;
    }
    return *this;
}

void Texture::setLevel(int level, const Image& image) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(mId, level, 0, 0, image.width(), image.height(),
                        formatOfChannels(image.channels()), GL_FLOAT, image.data());
}

void Texture::setLevelUint(int level, int width, int height, const uint32_t* texels) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(mId, level, 0, 0, width, height, GL_RGBA_INTEGER, GL_UNSIGNED_INT, texels);
}

void Texture::setFilter(unsigned minFilter, unsigned magFilter) {
    glTextureParameteri(mId, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glTextureParameteri(mId, GL_TEXTURE_MAG_FILTER, GLint(magFilter));
}

void Texture::setMaxLevel(int level) { glTextureParameteri(mId, GL_TEXTURE_MAX_LEVEL, level); }

void Texture::generateMipmaps() { glGenerateTextureMipmap(mId); }

void Texture::bind(int unit) const { glBindTextureUnit(GLuint(unit), mId); }

Image defaultMapImage(TextureKind kind) {
    Image image(1, 1, 4);
    float* p = image.pixel(0, 0);
    switch (kind) {
    case TextureKind::kColor:
    case TextureKind::kGloss: p[0] = p[1] = p[2] = p[3] = 1; break;
    case TextureKind::kNormal: p[0] = p[1] = 0.5f, p[2] = p[3] = 1; break;
    case TextureKind::kHeight: p[0] = p[1] = p[2] = 0, p[3] = 1; break;
    }
    return image;
}

Image flippedRows(const Image& image) {
    Image out(image.width(), image.height(), image.channels());
    const size_t row = size_t(image.width()) * size_t(image.channels()) * sizeof(float);
    for (int y = 0; y < image.height(); ++y)
        if (row) std::memcpy(out.pixel(0, y), image.pixel(0, image.height() - 1 - y), row);
    return out;
}

int fullMipLevels(int width, int height) {
    return 1 + int(std::floor(std::log2(float(std::max(width, height)))));
}

} // namespace meso::render
