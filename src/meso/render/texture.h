// GL textures, one RAII type for the scene's maps and for everything a technique derives from
// them (gradients, maximum mipmaps, filtered normal chains, lit atlases).
//
// Upload convention for scene maps: Mesh UVs are v-up and images have row 0 at the top, so rows
// are flipped on upload: uv (0, 0) samples the image's bottom-left texel and texel (x, y) has
// its centre at uv ((x + 0.5) / W, 1 - (y + 0.5) / H), as mesh/mesh.h states. A map texture
// repeats, is trilinear-filtered and has a full mip chain. Techniques that build levels
// themselves upload them as they are (setLevel does not flip).
#pragma once

#include <meso/core/image.h>

#include <cstdint>

namespace meso::render {

enum class TextureKind {
    kColor,  // albedo: linear float RGB (the file's sRGB curve is undone on read); RGBA16F
    kNormal, // tangent-space normal, encoded (n + 1) / 2, linear; RGBA16 unorm (exact for 8/16-bit)
    kHeight, // height in [0, 1] from channel 0; R32F (16-bit heights keep their precision)
    kGloss,  // gloss in [0, 1] from channel 0; R16 unorm
};

// Owns one GL texture object (immutable storage); move-only. Needs a current context to
// create and destroy.
class Texture {
public:
    Texture() = default;
    // Storage for `levels` levels of width × height texels in `internalFormat` (GL_RGBA32F,
    // GL_R32F, ...), linear filtering, repeat.
    Texture(int width, int height, int levels, unsigned internalFormat);
    // Takes ownership of an existing texture object (compressed_texture.h's uploads).
    explicit Texture(unsigned adoptedId) : mId(adoptedId) {}
    ~Texture();
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    // A scene map: rows flipped, format by kind, full mip chain, trilinear, repeat. A 1- or
    // 2-channel image is read as grey (colour) or as channel 0 (height, gloss); a normal map
    // needs at least 3 channels (the caller checks).
    static Texture fromMap(const Image& image, TextureKind kind);

    unsigned id() const { return mId; }
    explicit operator bool() const { return mId != 0; }
    int width() const { return mWidth; }
    int height() const { return mHeight; }

    // Uploads `image` (1 to 4 float channels, rows as stored) into level `level` at (0, 0).
    void setLevel(int level, const Image& image);
    // Uploads width × height RGBA texels of 32-bit unsigned integers (an RGBA32UI texture).
    void setLevelUint(int level, int width, int height, const uint32_t* texels);
    void setFilter(unsigned minFilter, unsigned magFilter);
    void setMaxLevel(int level);
    void generateMipmaps();
    void bind(int unit) const;

private:
    unsigned mId = 0;
    int mWidth = 0, mHeight = 0;
};

// The default image for a map that is absent: white (colour, gloss), flat (0.5, 0.5, 1)
// (normal) or 0 (height), 1×1.
Image defaultMapImage(TextureKind kind);

// The image with its rows in GL order (row 0 is the image's bottom row, v = 0): what a map
// texture holds, for techniques that derive textures texel for texel from a map.
Image flippedRows(const Image& image);

// Levels of a full mip chain for a width × height texture.
int fullMipLevels(int width, int height);

} // namespace meso::render
