// MTL materials in glTF's metallic-roughness terms, as Blender's OBJ importer reads them.
#include <meso/io/mesh/mtl_reader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string_view>

namespace meso {
namespace {

std::vector<MeshMaterial> parse(std::string_view text) {
    return parseMtl(std::span<const char>(text.data(), text.size()), "/assets");
}

TEST(MtlReader, PbrStatementsAndTheirTextures) {
    const std::vector<MeshMaterial> m = parse(R"(newmtl painted
Kd 0.8 0.6 0.2
Pr 0.3
Pm 1
map_Pr -s 2 2 1 rough.png
map_Pm metal.png
Ke 1 0.5 0
map_Ke glow.png
norm -bm 0.5 detail_normal.png
newmtl glass
Kd 0.1 0.2 0.3
Ns 250
d 0.25
map_d -o 0.5 0.25 mask.png
map_Bump -bm 2 bumps_normal.png
newmtl plain
)");
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0].roughnessFactor, 0.3f);
    EXPECT_EQ(m[0].metallicFactor, 1.0f);
    EXPECT_EQ(m[0].roughnessTexture.path, "/assets/rough.png");
    EXPECT_EQ(m[0].roughnessTexture.scale, glm::vec2(2.0f));
    EXPECT_EQ(m[0].roughnessTexture.offset, glm::vec2(0.0f, -1.0f)); // v-down: 1 - 2 - 0
    EXPECT_EQ(m[0].metallicTexture.path, "/assets/metal.png");
    EXPECT_EQ(m[0].emissiveFactor, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_EQ(m[0].emissiveTexture.path, "/assets/glow.png");
    EXPECT_EQ(m[0].normalTexture.path, "/assets/detail_normal.png");
    EXPECT_EQ(m[0].normalScale, 0.5f);
    EXPECT_EQ(m[0].alphaMode, AlphaMode::kOpaque);
    // Without Pr: 1 - sqrt(Ns / 1000); transparency makes a blended material.
    EXPECT_FLOAT_EQ(m[1].roughnessFactor, 1.0f - std::sqrt(0.25f));
    EXPECT_EQ(m[1].metallicFactor, 0.0f);
    EXPECT_EQ(m[1].baseColorFactor, glm::vec4(0.1f, 0.2f, 0.3f, 0.25f));
    EXPECT_EQ(m[1].opacityTexture.path, "/assets/mask.png");
    EXPECT_EQ(m[1].opacityTexture.offset, glm::vec2(0.5f, -0.25f)); // v-down: 1 - 1 - 0.25
    EXPECT_EQ(m[1].alphaMode, AlphaMode::kBlend);
    EXPECT_EQ(m[1].normalTexture.path, "/assets/bumps_normal.png"); // Blender writes map_Bump
    EXPECT_EQ(m[1].normalScale, 2.0f);
    // A material of no statements: OBJ's defaults (dielectric, roughness 1).
    EXPECT_EQ(m[2].metallicFactor, 0.0f);
    EXPECT_EQ(m[2].roughnessFactor, 1.0f);
    EXPECT_TRUE(m[2].normalTexture.empty());
}

} // namespace
} // namespace meso
