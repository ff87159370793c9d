// Images as GL textures. Upload convention: Mesh UVs are v-up and images have row 0 at the top,
// so rows are flipped on upload: uv (0, 0) samples the image's bottom-left texel and texel
// (x, y) has its centre at uv ((x + 0.5) / W, 1 - (y + 0.5) / H), as mesh/mesh.h states.
// Every texture repeats, is trilinear-filtered and has a full mip chain.
#pragma once

#include <meso/core/image.h>

namespace meso::render {

enum class TextureKind {
    kColor,  // albedo: linear float RGB (the file's sRGB curve is undone on read); RGBA16F
    kNormal, // tangent-space normal, encoded (n + 1) / 2, linear; RGBA16 unorm (exact for 8/16-bit)
    kHeight, // height in [0, 1] from channel 0; R32F (16-bit heights keep their precision)
    kGloss,  // gloss in [0, 1] from channel 0; R16 unorm
};

// Owns one GL texture object; move-only. A 1- or 2-channel image is read as grey (colour) or
// as channel 0 (height, gloss); a normal map needs at least 3 channels (the caller checks).
class Texture {
public:
    Texture(const Image& image, TextureKind kind);
    // Takes ownership of an existing texture object (compressed_texture.h's uploads).
    explicit Texture(unsigned adoptedId) : mId(adoptedId) {}
    ~Texture();
    Texture(Texture&& other) noexcept : mId(other.mId) { other.mId = 0; }
    Texture& operator=(Texture&& other) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    unsigned id() const { return mId; }
    void bind(int unit) const;

private:
    unsigned mId = 0;
};

// The default texture for a map that is absent: white (colour, gloss), flat (0.5, 0.5, 1)
// (normal) or 0 (height), 1×1.
Image defaultMapImage(TextureKind kind);

} // namespace meso::render
