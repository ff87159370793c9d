#include <meso/io/mesh/gltf_reader.h>

#include <meso/io/mesh/assimp_reader.h>
#include <meso/io/mesh/gltf_writer.h>
#include <meso_support/mesh/procedural.h>
#include "support/mesh_compare.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace meso {

namespace {

const test::ScratchDir& scratch() {
    static const test::ScratchDir dir("gltf-reader");
    return dir;
}

Result<Mesh> parse(const std::string& text) {
    return parseGltf(std::span<const char>(text.data(), text.size()), "/models/test.gltf", false);
}

// Base64 of the little-endian bytes of `values`.
template <class T>
std::string base64(const std::vector<T>& values) {
    static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* p = reinterpret_cast<const unsigned char*>(values.data());
    const size_t n = values.size() * sizeof(T);
    std::string out;
    for (size_t i = 0; i < n; i += 3) {
        const size_t left = n - i;
        uint32_t v = uint32_t(p[i]) << 16;
        if (left > 1) v |= uint32_t(p[i + 1]) << 8;
        if (left > 2) v |= p[i + 2];
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += left > 1 ? kDigits[(v >> 6) & 63] : '=';
        out += left > 2 ? kDigits[v & 63] : '=';
    }
    return out;
}

// One triangle per node (two nodes, one mesh, two materials), with COLOR_0 as unsigned bytes.
std::string twoNodeGltf() {
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::vector<uint8_t> colors = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    std::vector<uint8_t> bytes(36 + 12);
    std::memcpy(bytes.data(), positions.data(), 36);
    std::memcpy(bytes.data() + 36, colors.data(), 12);
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
      "nodes":[{"name":"barrel","mesh":0},{"name":"grip","mesh":1,"translation":[2,0,0]}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0,"COLOR_0":1},"material":0}]},
                {"primitives":[{"attributes":{"POSITION":0},"material":1}]}],
      "materials":[{"name":"steel","pbrMetallicRoughness":{"baseColorFactor":[0.5,0.5,0.5,1],
                    "baseColorTexture":{"index":0}}},
                   {"name":"rubber","pbrMetallicRoughness":{"metallicFactor":0.25,
                    "roughnessFactor":0.75,"metallicRoughnessTexture":{"index":0,
                    "extensions":{"KHR_texture_transform":{"offset":[0.5,0.25],
                    "scale":[2,4],"rotation":0.5}}}},
                    "emissiveFactor":[1,0.5,0],
                    "extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":4}},
                    "occlusionTexture":{"index":0,"strength":0.5},
                    "normalTexture":{"index":0,"scale":2,"texCoord":1},
                    "alphaMode":"MASK","alphaCutoff":0.3}],
      "textures":[{"source":0}],"images":[{"uri":"tex/steel%20base.png"}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                   {"bufferView":1,"componentType":5121,"normalized":true,"count":3,"type":"VEC4"}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},
                     {"buffer":0,"byteOffset":36,"byteLength":12}],
      "buffers":[{"byteLength":48,"uri":"data:application/octet-stream;base64,)" +
           base64(bytes) + R"("}]})";
}

} // namespace

TEST(GltfReader, SameGeometryAsAssimpOnMesosOwnFiles) {
    Mesh sphere = makeUvSphere(12, 24);
    sphere.tangents.assign(sphere.vertexCount(), glm::vec4(1, 0, 0, -1));
    for (const char* name : {"sphere.glb", "sphere.gltf"}) {
        SCOPED_TRACE(name);
        const std::string path = scratch() / name;
        ASSERT_TRUE(writeGltf(path, sphere).ok());
        Result<Mesh> ours = readGltf(path), assimp = readMeshAssimp(path);
        ASSERT_TRUE(ours.ok()) << ours.error().message();
        ASSERT_TRUE(assimp.ok()) << assimp.error().message();
        test::expectSameGeometry(*ours, *assimp);
    }
}

// A GLB's buffer is read in place from its BIN chunk (tinygltf gets a stand-in): the mesh is
// exactly the one tinygltf's own copy gives for the same data as a .gltf.
TEST(GltfReader, GlbReadInPlaceEqualsTheGltf) {
    Mesh sphere = makeUvSphere(16, 32);
    sphere.tangents.assign(sphere.vertexCount(), glm::vec4(0, 1, 0, 1));
    const std::string glb = scratch() / "in_place.glb", gltf = scratch() / "in_place.gltf";
    ASSERT_TRUE(writeGltf(glb, sphere).ok());
    ASSERT_TRUE(writeGltf(gltf, sphere).ok());
    Result<Mesh> a = readGltf(glb), b = readGltf(gltf);
    ASSERT_TRUE(a.ok()) << a.error().message();
    ASSERT_TRUE(b.ok()) << b.error().message();
    EXPECT_EQ(a->positions, b->positions);
    EXPECT_EQ(a->normals, b->normals);
    EXPECT_EQ(a->tangents, b->tangents);
    EXPECT_EQ(a->uvSets, b->uvSets);
    EXPECT_EQ(a->indices, b->indices);
    EXPECT_EQ(a->positions.size(), sphere.positions.size());
}

TEST(GltfReader, NodesBecomePartsAndMaterialsKeepTheirBaseColour) {
    Result<Mesh> mesh = parse(twoNodeGltf());
    ASSERT_TRUE(mesh.ok()) << mesh.error().message();
    ASSERT_EQ(mesh->triangleCount(), 2u);
    EXPECT_EQ(mesh->partNames, (std::vector<std::string>{"barrel", "grip"}));
    EXPECT_EQ(mesh->trianglePart, (std::vector<uint32_t>{0, 1}));
    ASSERT_EQ(mesh->materials.size(), 2u);
    EXPECT_EQ(mesh->materials[0].name, "steel");
    EXPECT_EQ(mesh->materials[0].baseColorFactor, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    EXPECT_EQ(mesh->materials[0].baseColorTexture.path, "/models/tex/steel base.png");
    EXPECT_EQ(mesh->materials[1].baseColorTexture.path, "");
    // The defaults of glTF, and the rest of the metallic-roughness material as the file says.
    const MeshMaterial& steel = mesh->materials[0];
    EXPECT_EQ(steel.metallicFactor, 1.0f);
    EXPECT_EQ(steel.roughnessFactor, 1.0f);
    EXPECT_EQ(steel.alphaMode, AlphaMode::kOpaque);
    const MeshMaterial& rubber = mesh->materials[1];
    EXPECT_EQ(rubber.metallicFactor, 0.25f);
    EXPECT_EQ(rubber.roughnessFactor, 0.75f);
    EXPECT_EQ(rubber.metallicRoughnessTexture.path, "/models/tex/steel base.png");
    EXPECT_EQ(rubber.metallicRoughnessTexture.offset, glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(rubber.metallicRoughnessTexture.scale, glm::vec2(2.0f, 4.0f));
    EXPECT_EQ(rubber.metallicRoughnessTexture.rotation, 0.5f);
    EXPECT_EQ(rubber.emissiveFactor, glm::vec3(4.0f, 2.0f, 0.0f)); // times emissiveStrength
    EXPECT_EQ(rubber.occlusionStrength, 0.5f);
    EXPECT_EQ(rubber.normalScale, 2.0f);
    EXPECT_EQ(rubber.normalTexture.uvSet, 1);
    EXPECT_EQ(rubber.alphaMode, AlphaMode::kMask);
    EXPECT_EQ(rubber.alphaCutoff, 0.3f);
    EXPECT_EQ(mesh->positions[4], glm::vec3(3, 0, 0)); // the grip node's translation
    ASSERT_EQ(mesh->colorSets.size(), 1u);
    EXPECT_EQ(mesh->colorSets[0][1], glm::vec4(0, 1, 0, 1));
    EXPECT_EQ(mesh->colorSets[0][3], glm::vec4(1.0f)); // the grip has no COLOR_0
}

TEST(GltfReader, DamagedFilesAreNamedPrecisely) {
    const std::string good = twoNodeGltf();
    const auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    struct Case {
        std::string text;
        const char* problem;
    };
    const Case cases[] = {
        {replaced(R"("count":3,"type":"VEC3")", R"("count":3000000000,"type":"VEC3")"),
         "accessor outside its buffer view"},
        {replaced(R"("byteOffset":36,"byteLength":12)", R"("byteOffset":36,"byteLength":120)"),
         "buffer view outside its buffer"},
        {replaced(R"("POSITION":0,"COLOR_0":1)", R"("POSITION":7)"), "accessor index out of range"},
        {replaced(R"("nodes":[0,1])", R"("nodes":[0,1,1])"), "node hierarchy is not a tree"},
        {replaced(R"("name":"barrel","mesh":0)", R"("name":"barrel","mesh":0,"children":[0])"),
         "node hierarchy is not a tree"},
        {replaced(R"("type":"VEC3")", R"("type":"VEC2")"), "accessor has the wrong type"},
        {good.substr(0, good.size() / 2), "cannot read glTF"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.problem);
        Result<Mesh> r = parse(c.text);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().problem.substr(0, std::strlen(c.problem)), c.problem)
            << r.error().message();
        EXPECT_EQ(r.error().message().find('\n'), std::string::npos);
    }
}

} // namespace meso
