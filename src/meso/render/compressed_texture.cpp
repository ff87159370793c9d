#include <meso/render/compressed_texture.h>

#include <epoxy/gl.h>

namespace meso::render {

namespace {

// `colourSlot`: the albedo, whose texels are sRGB colour by meso's rule (as the decoded path reads
// them), whether or not a legacy DXT file, or an ASTC file of unstated space, says so.
GLenum internalFormat(const BlockTexture& texture, bool colourSlot) {
    const bool srgbS3tc = texture.srgb || colourSlot;
    switch (texture.format) {
    case BlockFormat::kBc4: return GL_COMPRESSED_RED_RGTC1;
    case BlockFormat::kBc5: return GL_COMPRESSED_RG_RGTC2;
    case BlockFormat::kBc7:
        return texture.srgb ? GL_COMPRESSED_SRGB_ALPHA_BPTC_UNORM : GL_COMPRESSED_RGBA_BPTC_UNORM;
    case BlockFormat::kBc1:
        // The RGB forms sample code 3 of three-colour blocks as opaque black (opaqueBc1).
        if (texture.opaqueBc1)
            return srgbS3tc ? GL_COMPRESSED_SRGB_S3TC_DXT1_EXT : GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
        return srgbS3tc ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT : GL_COMPRESSED_RGBA_S3TC_DXT1_EXT;
    case BlockFormat::kBc2:
        return srgbS3tc ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT : GL_COMPRESSED_RGBA_S3TC_DXT3_EXT;
    case BlockFormat::kBc3:
        return srgbS3tc ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT : GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
    case BlockFormat::kBc6h: return GL_COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT;
    case BlockFormat::kBc6hSigned: return GL_COMPRESSED_RGB_BPTC_SIGNED_FLOAT;
    default: break;
    }
    // ASTC, by block size: the KHR enums run 4x4 .. 12x12 in BlockFormat's order, the sRGB ones
    // likewise from their own base. sRGB in the albedo slot, as S3TC.
    const int step = int(texture.format) - int(BlockFormat::kAstc4x4);
    return GLenum(
        (srgbS3tc ? GL_COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR : GL_COMPRESSED_RGBA_ASTC_4x4_KHR) +
        step);
}

} // namespace

bool glSamples(const BlockTexture& texture, bool colourSlot) {
    const BlockFormat f = texture.format;
    // ASTC and S3TC are extensions to GL 4.5 core (S3TC: patents kept it out of the core).
    if (isAstc(f)) return epoxy_has_gl_extension("GL_KHR_texture_compression_astc_ldr");
    if (f != BlockFormat::kBc1 && f != BlockFormat::kBc2 && f != BlockFormat::kBc3) return true;
    return epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc") &&
           (!(texture.srgb || colourSlot) || epoxy_has_gl_extension("GL_EXT_texture_sRGB"));
}

bool topRowFirst(const BlockTexture& texture) { return isAstc(texture.format); }

Result<BlockTexture> flippedForUpload(const BlockTexture& texture, const std::string& path) {
    if (topRowFirst(texture)) return texture;
    BlockTexture flipped = texture;
    for (size_t l = 0; l < texture.levels.size(); ++l) {
        Result<BlockImage> level = flippedVertically(texture.levels[l], path);
        if (!level) {
            Error error = level.error();
            error.place =
                "mip level " + std::to_string(l) + (error.place.empty() ? "" : ", " + error.place);
            return error;
        }
        flipped.levels[l] = std::move(*level);
    }
    return flipped;
}

unsigned uploadBlockTexture(const BlockTexture& flipped, bool greyColour) {
    if (!glSamples(flipped, greyColour)) return 0;
    const BlockImage& base = flipped.levels.at(0);
    const int levels = int(flipped.levels.size());
    const GLenum internal = internalFormat(flipped, greyColour);
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, levels, internal, base.width, base.height);
    for (int l = 0; l < levels; ++l) {
        const BlockImage& level = flipped.levels[size_t(l)];
        glCompressedTextureSubImage2D(id, l, 0, 0, level.width, level.height, internal,
                                      GLsizei(level.bytes.size()), level.bytes.data());
    }
    glTextureParameteri(id, GL_TEXTURE_MAX_LEVEL, levels - 1);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER,
                        levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (greyColour && flipped.format == BlockFormat::kBc4) {
        glTextureParameteri(id, GL_TEXTURE_SWIZZLE_G, GL_RED);
        glTextureParameteri(id, GL_TEXTURE_SWIZZLE_B, GL_RED);
    }
    // ASTC normal layouts read as bc5 does, (x, y, 0): the shaders rebuild z where blue is 0.
    const BlockContent layout = astcNormalLayout(flipped);
    if (layout == BlockContent::kTangentNormal) // xxxy: x in RGB, y in alpha
        glTextureParameteri(id, GL_TEXTURE_SWIZZLE_G, GL_ALPHA);
    if (layout != BlockContent::kData) glTextureParameteri(id, GL_TEXTURE_SWIZZLE_B, GL_ZERO);
    return id;
}

} // namespace meso::render
