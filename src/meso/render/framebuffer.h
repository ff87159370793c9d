// An offscreen render target: a linear RGBA16F colour buffer and a 24-bit depth buffer,
// optionally multisampled (resolved into a single-sampled colour buffer before read-back).
// Techniques write linear RGB; encoding to sRGB happens at the file or window boundary.
#pragma once

#include <meso/core/image.h>

namespace meso::render {

class Framebuffer {
public:
    // samples: 1 (no MSAA) or the MSAA sample count (clamped to GL_MAX_SAMPLES).
    Framebuffer(int width, int height, int samples = 1);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int samples() const { return mSamples; }

    // Binds the (multisampled) draw target and sets the viewport to the whole buffer.
    void bindForDrawing() const;
    // Resolves MSAA (if any) and returns the colour as a linear float RGB image, row 0 at the top.
    Image readColor() const;
    // Resolves MSAA (if any) and returns the single-sampled colour texture (for presenting).
    unsigned resolvedTexture() const;

private:
    void resolve() const;

    int mWidth, mHeight, mSamples;
    unsigned mDrawFramebuffer = 0, mResolveFramebuffer = 0;
    unsigned mColor = 0, mDepth = 0, mResolved = 0;
};

} // namespace meso::render
