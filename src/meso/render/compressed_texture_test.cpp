// Compressed uploads render like the uncompressed map: each format's blocks, uploaded as they
// are, against (a) the same blocks decoded by meso and uploaded uncompressed (GL's decoder and
// meso's agree) and (b) the source map (no further from it than the format's own error).
#include <meso/render/compressed_texture.h>

#include <meso/render/offscreen.h>
#include <meso/render/scene_renderer.h>
#include <meso/render/technique_registry.h>
#include "support/test_scenes.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>

namespace meso::render {
namespace {

using namespace meso::render::test;

constexpr int kSize = 160;

Image renderWith(const LoadedScene& scene, const std::string& technique, const std::string& name) {
    Result<std::unique_ptr<Technique>> t = createTechnique(technique);
    EXPECT_TRUE(t.ok());
    Result<OffscreenResult> r = renderOffscreen(scene, **t, *techniqueValues((*t)->info(), {}));
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (!r.ok()) return Image(scene.description.width, scene.description.height, 3);
    dumpForLooking(r->image, name);
    return r->image;
}

LoadedScene planeScene() {
    Camera c;
    c.lookAt = true, c.eye = {0.15f, -0.2f, 1.45f}, c.target = {0, 0, 0}, c.up = {0, 1, 0};
    LoadedScene s = makeScene(makeCentredPlane(8), kSize, kSize, c, {-0.6f, 0.5f, 0.8f});
    s.description.material.shininess = 32;
    s.description.material.specular = glm::vec3(0.25f);
    return s;
}

// Tangent-space normal codes of gentle waves (tilts up to about 35°).
Image waveNormalCodes(int size) {
    Image codes(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float gx = 0.7f * std::sin(x * 0.19f) * std::cos(y * 0.07f);
            const float gy = 0.5f * std::cos(x * 0.05f + y * 0.23f);
            const glm::vec3 n = glm::normalize(glm::vec3(-gx, -gy, 1.0f));
            for (int c = 0; c < 3; ++c) codes.at(x, y, c) = n[c] * 0.5f + 0.5f;
        }
    return codes;
}

Image colourMap(int size) {
    Image image(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float* p = image.pixel(x, y);
            p[0] = 0.5f + 0.4f * std::sin(x * 0.15f), p[1] = 0.5f + 0.4f * std::cos(y * 0.11f);
            p[2] = float(x + y) / float(2 * size), p[3] = 1.0f;
        }
    return image;
}

Image heightMap(int size) {
    Image image(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            image.at(x, y, 0) = 0.5f + 0.4f * std::sin(x * 0.2f) * std::sin(y * 0.17f);
    return image;
}

// Level 0 only: the maps are 64² on a plane about 110 pixels wide, magnified, so every upload
// samples its level 0 bilinearly (meso's chain and glGenerateTextureMipmap's never mix in).
// `normalLayout`: the metadata of a tangent-space map (bc5 needs it; ASTC stores xxxy, or rg
// where "encoding" says so).
BlockTexture oneLevel(const Image& image, BlockFormat format, const char* normalLayout = nullptr) {
    std::map<std::string, std::string> metadata;
    if (format == BlockFormat::kBc5 || normalLayout) metadata["map"] = "normal";
    if (normalLayout) metadata["encoding"] = normalLayout;
    Result<BlockTexture> texture = encodeBlockTexture({&image, 1}, format, false, metadata, "test");
    EXPECT_TRUE(texture.ok());
    return *texture;
}

double psnr(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.values().size(); ++i) {
        const double d = double(a.values()[i]) - b.values()[i];
        sum += d * d;
    }
    return 10 * std::log10(1.0 / std::max(sum / double(a.values().size()), 1e-20));
}

struct Renders {
    Image compressed, decoded, source;
};

// `srgb`: the maps are sRGB codes, decoded to linear for the uncompressed renders as readImage
// does for the albedo slot (which sRGB-samples S3TC and ASTC blocks of any stated space).
Renders renderThreeWays(MapSlot slot, const Image& source, BlockFormat format,
                        const std::string& technique, const char* normalLayout = nullptr,
                        bool srgb = false) {
    const BlockTexture blocks = oneLevel(source, format, normalLayout);
    LoadedScene s = planeScene();
    Renders r;
    const auto asRead = [&](const Image& image) { return srgb ? srgbDecoded(image) : image; };
    s.maps[int(slot)] = asRead(source);
    r.source = renderWith(s, technique, "source");
    s.maps[int(slot)] = asRead((*decodeBlockTexture(blocks, "test"))[0]);
    r.decoded = renderWith(s, technique, "decoded");
    s.blockMaps[int(slot)] = *flippedForUpload(blocks, "test");
    r.compressed = renderWith(s, technique, "compressed");
    return r;
}

} // namespace

// GL decodes the blocks to 8-bit codes before filtering, meso to the exact palette values: the
// two renders agree within 2 sRGB codes nearly everywhere. Against the source map the compressed
// upload loses no more than the format itself (the decoded map's render) plus that 8-bit
// rounding of the palette (measured on llvmpipe: 0.1 dB for bc7, 0.5 dB bc4, 1.9 dB bc5).
void expectRendersLikeTheFormat(const Renders& r) {
    EXPECT_GE(shareWithin(r.compressed, r.decoded, 2), 0.99);
    const double formatError = psnr(r.decoded, r.source);
    EXPECT_GE(psnr(r.compressed, r.source), formatError - 2.5) << "format's own: " << formatError;
}

TEST(CompressedTexture, Bc5NormalMapRendersLikeTheDecodedMap) {
    expectRendersLikeTheFormat(
        renderThreeWays(MapSlot::kNormal, waveNormalCodes(64), BlockFormat::kBc5, "normal"));
}

TEST(CompressedTexture, Bc7AlbedoRendersLikeTheDecodedMap) {
    expectRendersLikeTheFormat(
        renderThreeWays(MapSlot::kAlbedo, colourMap(64), BlockFormat::kBc7, "phong"));
}

TEST(CompressedTexture, Bc4HeightRendersLikeTheDecodedMap) {
    expectRendersLikeTheFormat(
        renderThreeWays(MapSlot::kHeight, heightMap(64), BlockFormat::kBc4, "bump"));
}

// ASTC blocks go up as the file holds them, rows top first, where the driver has
// GL_KHR_texture_compression_astc_ldr (llvmpipe does), and the shaders sample them at 1 − v; the
// normal layouts are swizzled to bc5's (x, y, 0). The renders match the decoded map's, which a
// wrong flip or layout would not (the maps are asymmetric in v). Without the extension
// uploadBlockTexture gives 0 and the renderer uploads the decoded texels.
void expectAstcUpload(const BlockTexture& texture, bool colourSlot) {
    ASSERT_TRUE(headlessContext(GlProfile::kCore45).ok());
    EXPECT_TRUE(topRowFirst(texture));
    const unsigned id = uploadBlockTexture(*flippedForUpload(texture, "test"), colourSlot);
    if (!glSamples(texture, colourSlot)) {
        EXPECT_EQ(id, 0u);
        return;
    }
    ASSERT_NE(id, 0u);
    GLint compressed = 0, internal = 0;
    glGetTextureLevelParameteriv(id, 0, GL_TEXTURE_COMPRESSED, &compressed);
    glGetTextureLevelParameteriv(id, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
    GLuint name = id;
    glDeleteTextures(1, &name);
    EXPECT_EQ(compressed, GL_TRUE);
    // 6x6, sRGB in the albedo slot.
    EXPECT_EQ(internal, (colourSlot ? GL_COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR
                                    : GL_COMPRESSED_RGBA_ASTC_4x4_KHR) +
                            4);
}

TEST(CompressedTexture, AstcNormalMapXxxyRendersLikeTheDecodedMap) {
    const Image normals = waveNormalCodes(64);
    expectAstcUpload(oneLevel(normals, BlockFormat::kAstc6x6, "xxxy"), false);
    expectRendersLikeTheFormat(
        renderThreeWays(MapSlot::kNormal, normals, BlockFormat::kAstc6x6, "normal", "xxxy"));
}

TEST(CompressedTexture, AstcNormalMapRgRendersLikeTheDecodedMap) {
    const Image normals = waveNormalCodes(64);
    expectAstcUpload(oneLevel(normals, BlockFormat::kAstc6x6, "rg"), false);
    expectRendersLikeTheFormat(
        renderThreeWays(MapSlot::kNormal, normals, BlockFormat::kAstc6x6, "normal", "rg"));
}

TEST(CompressedTexture, AstcAlbedoRendersLikeTheDecodedMap) {
    const Image colour = colourMap(64);
    expectAstcUpload(oneLevel(colour, BlockFormat::kAstc6x6), true);
    expectRendersLikeTheFormat(
        renderThreeWays(MapSlot::kAlbedo, colour, BlockFormat::kAstc6x6, "phong", nullptr, true));
}

TEST(CompressedTexture, FlipRefusesLevelsThatSplitBlocks) {
    const Image odd = heightMap(10);
    EXPECT_FALSE(flippedForUpload(oneLevel(odd, BlockFormat::kBc4), "odd.ktx2").ok());
}

} // namespace meso::render
