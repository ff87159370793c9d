// Every binding point, uniform block layout and vertex attribute location the shaders use, in
// one place. The GLSL side never spells a number: the shader library (shader_library.h) puts
// glslPreamble()'s #defines after each stage's #version line, and shaders/lib/blocks.glsl
// declares the blocks below member for member. shader_test.cpp (Bindings.*) links every technique
// and checks the driver's view (block sizes, member offsets, attribute locations, sampler units)
// against these declarations.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace meso::render {

// Vertex attribute locations.
inline constexpr int kAttributePosition = 0; // vec3, object space
inline constexpr int kAttributeNormal = 1;   // vec3, object space
inline constexpr int kAttributeUv = 2;       // vec2, v up (mesh convention)
inline constexpr int kAttributeTangent = 3;  // vec4, xyz object space, w handedness

// Uniform block binding points.
inline constexpr int kBlockFrame = 0;     // FrameBlock: matrices, camera, light
inline constexpr int kBlockMaterial = 1;  // MaterialBlock: Blinn-Phong and map switches
inline constexpr int kBlockTechnique = 2; // TechniqueBlock: each technique's own parameters

// Texture units. A map that is absent or switched off is replaced by a 1×1 default texture
// (white albedo and gloss, flat normal (0.5, 0.5, 1), height 0), so shaders always sample.
inline constexpr int kTextureAlbedo = 0; // sRGB colour, decoded to linear on upload
inline constexpr int kTextureNormal = 1; // tangent-space normal, linear, +Y green
inline constexpr int kTextureHeight = 2; // height in [0, 1], linear
inline constexpr int kTextureGloss = 3;  // gloss in [0, 1] scaling the Blinn-Phong exponent
inline constexpr int kTextureCount = 4;
// The viewer's present pass (shaders/present/present.frag): the two frames of a split view.
inline constexpr int kTexturePresentLeft = 0;
inline constexpr int kTexturePresentRight = 1;
// Textures a technique binds itself (not scene maps).
inline constexpr int kTextureMaxMip = 4; // maxmip: the height map's maximum mipmap, R32F
inline constexpr int kTextureLit = 4;    // texture-space: the lit atlas, mip-mapped, RGBA16F
// Normal filtering (toksvig, lean, vmf, box): the textures of the filtered chain
// (src/meso/filter/normal_mips.h), RGBA32F with every level, sampled with the mesh's UVs;
// vmf: level 0 as RGBA32F, then its lobes as two RGBA32UI chains (render/vmf_lobe_pairs.h).
inline constexpr int kTextureFiltered0 = 4;
inline constexpr int kTextureFilteredCount = 4; // units kTextureFiltered0 .. + 3
// Displacement techniques: the height map's central differences per texel, RG32F (shading).
inline constexpr int kTextureHeightGradient = 5;

// Atomic counter buffer bindings (the instrumented shader variants of the benchmarks).
inline constexpr int kCounterFetches = 0; // texture fetches of the displacement marches

// Fragment outputs.
inline constexpr int kOutputColor = 0; // linear RGB, alpha 1

// MaterialBlock::specularModel values.
inline constexpr int kSpecularBlinnPhong = 0; // pow(max(N·H, 0), shininess · gloss)
inline constexpr int kSpecularPhong = 1; // pow(max(R·V, 0), shininess · gloss), R = reflect(-L, N)

// std140 layout. Matrices are column-major mat4; every vec3 is padded to a vec4.
struct FrameBlock {
    glm::mat4 model;            // object → world
    glm::mat4 view;             // world → camera
    glm::mat4 projection;       // camera → clip
    glm::mat4 modelView;        // object → camera
    glm::mat4 normalModel;      // inverse transpose of model (upper 3×3 used)
    glm::mat4 normalModelView;  // inverse transpose of modelView (upper 3×3 used)
    glm::vec4 cameraWorld;      // camera position, world space, w = 1
    glm::vec4 lightWorld;       // point light position, world space, w = 1
    glm::vec4 lightColor;       // linear RGB × intensity, w unused
    glm::vec4 lightAttenuation; // constant, linear, quadratic (1 / (c + l·d + q·d²)), w unused
    glm::vec4 viewport;         // width, height in pixels, 1/width, 1/height
    glm::vec4 cameraObject;     // camera position, object space, w = 1
    glm::vec4 lightObject;      // light position, object space, w = 1
};

struct MaterialBlock {
    glm::vec4 albedo;      // linear RGB multiplied with the albedo map, w unused
    glm::vec4 specular;    // linear RGB, w unused
    float ambient = 0;     // share of albedo lit without the light
    float shininess = 0;   // Blinn-Phong exponent; the gloss map scales it
    float heightScale = 0; // bump: mesh units of height per unit of the height map, over a
                           // surface whose tangent and bitangent span one mesh unit per UV unit
    int specularModel = 0; // kSpecularBlinnPhong or kSpecularPhong
    // Per map slot (albedo, normal, height, gloss): 1 where the bound texture holds the file's
    // rows top first, as ASTC blocks uploaded as they are do (compressed_texture.h); the shaders
    // sample it at v' = 1 − v (lib/maps.glsl). 0 for every other texture (rows flipped on
    // upload) and for the 1×1 defaults.
    glm::ivec4 mapTopRowFirst{0};
};

// Sixteen free floats for each technique; techniques document which they use.
struct TechniqueBlock {
    glm::vec4 values[4];
};

// One member of a block as the C++ side lays it out; for the Bindings tests (shader_test.cpp).
struct BlockMember {
    std::string_view name; // GLSL member name, as glGetProgramResourceIndex sees it
    size_t offset;         // bytes from the block's start
};
struct BlockLayout {
    std::string_view name; // GLSL block name
    int binding;
    size_t size;
    std::vector<BlockMember> members;
};

// The three blocks' layouts (name, binding, size, members).
const std::vector<BlockLayout>& blockLayouts();

// Sampler uniform names with their texture units ("uAlbedoMap" → kTextureAlbedo, ...).
struct SamplerBinding {
    std::string_view name;
    int unit;
};
const std::vector<SamplerBinding>& samplerBindings();

// Attribute names with their locations ("aPosition" → kAttributePosition, ...).
struct AttributeBinding {
    std::string_view name;
    int location;
};
const std::vector<AttributeBinding>& attributeBindings();

// The #define lines every GLSL stage gets after its #version line: MESO_ATTRIBUTE_POSITION,
// MESO_BLOCK_FRAME, MESO_TEXTURE_ALBEDO, MESO_FLAG_NORMAL_MAP, ... (one per constant above).
std::string glslPreamble();

} // namespace meso::render
