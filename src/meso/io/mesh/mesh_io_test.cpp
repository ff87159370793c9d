#include <meso/io/mesh/mesh_io.h>

#include <meso/core/text.h>
#include <meso/io/mesh/gltf_writer.h>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace meso {

namespace fs = std::filesystem;

namespace {

// One scratch folder for the whole suite, removed when the test binary exits.
fs::path scratch() {
    static const test::ScratchDir dir("mesh-io");
    return dir.path();
}

std::string write(const std::string& name, const std::string& text) {
    const std::string path = (scratch() / name).string();
    std::ofstream(path) << text;
    return path;
}

// A two-triangle quad with normals and UVs.
const char* kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                       "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

Mesh quad() {
    Result<Mesh> mesh = readMesh(write("quad.obj", kQuadObj));
    EXPECT_TRUE(mesh.ok());
    return *mesh;
}

// The quad exported through Assimp's writer `id` (a file ending in `ext`).
std::string exportedQuad(const char* id, const char* ext) {
    const Mesh source = quad();
    aiScene scene;
    scene.mRootNode = new aiNode();
    scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
    scene.mNumMaterials = 1;
    scene.mMeshes = new aiMesh* [1] { new aiMesh() };
    scene.mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned[1]{0};
    scene.mRootNode->mNumMeshes = 1;
    aiMesh* m = scene.mMeshes[0];
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mNumVertices = 4;
    m->mVertices = new aiVector3D[4];
    m->mNormals = new aiVector3D[4];
    for (unsigned i = 0; i < 4; ++i) {
        const glm::vec3 p = source.positions[i];
        m->mVertices[i] = aiVector3D(p.x, p.y, p.z);
        m->mNormals[i] = aiVector3D(0, 0, 1);
    }
    m->mNumFaces = 2;
    m->mFaces = new aiFace[2];
    for (unsigned f = 0; f < 2; ++f) {
        m->mFaces[f].mNumIndices = 3;
        m->mFaces[f].mIndices = new unsigned[3];
        for (unsigned k = 0; k < 3; ++k) m->mFaces[f].mIndices[k] = source.indices[3 * f + k];
    }
    Assimp::Exporter exporter;
    const std::string path = (scratch() / (std::string("exported") + ext)).string();
    EXPECT_EQ(exporter.Export(&scene, id, path), AI_SUCCESS) << exporter.GetErrorString();
    return path;
}

} // namespace

TEST(MeshIo, ObjKeepsTriangulationAndVertexOrder) {
    const Mesh mesh = quad();
    ASSERT_EQ(mesh.vertexCount(), 4u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(mesh.positions[2], glm::vec3(1, 1, 0));
    ASSERT_EQ(mesh.uvSets.size(), 1u);
    EXPECT_EQ(mesh.uvSets[0][3], glm::vec2(0, 1));
    EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1));
}

TEST(MeshIo, ObjSplitsVerticesThatDifferInAnyAttribute) {
    // Same position, two UVs: a seam gives two meso vertices.
    const std::string path =
        write("seam.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\n"
                          "vt 0 1\nvt 0.5 0.5\nf 1/1 2/2 3/3\nf 1/4 3/3 2/2\n");
    Result<Mesh> mesh = readMesh(path);
    ASSERT_TRUE(mesh.ok());
    EXPECT_EQ(mesh->vertexCount(), 4u);
    EXPECT_FALSE(mesh->hasNormals());
}

TEST(MeshIo, ObjQuadsAreFanTriangulated) {
    Result<Mesh> mesh =
        readMesh(write("poly.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
    ASSERT_TRUE(mesh.ok());
    EXPECT_EQ(mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(MeshIo, GltfRoundTripKeepsGeometryAndFlipsUvsBack) {
    Mesh mesh = quad();
    mesh.tangents.assign(4, glm::vec4(1, 0, 0, -1));
    for (const char* ext : {".gltf", ".glb"}) {
        SCOPED_TRACE(ext);
        const std::string path = (scratch() / (std::string("quad") + ext)).string();
        ASSERT_TRUE(writeGltf(path, mesh).ok());
        Result<Mesh> back = readMesh(path);
        ASSERT_TRUE(back.ok()) << back.error().message();
        ASSERT_EQ(back->triangleCount(), 2u);
        ASSERT_EQ(back->vertexCount(), 4u);
        for (size_t c = 0; c < 6; ++c) {
            EXPECT_EQ(back->cornerPosition(c), mesh.cornerPosition(c));
            EXPECT_EQ(back->uvSets[0][back->indices[c]], mesh.uvSets[0][mesh.indices[c]]);
        }
        ASSERT_TRUE(back->hasTangents());
        EXPECT_EQ(back->tangents[0], glm::vec4(1, 0, 0, -1)); // handedness survives
    }
}

TEST(MeshIo, AssimpFormatsReadTheSameTriangles) {
    // Export the quad through Assimp's writers, then read each back through meso.
    const Mesh source = quad();
    const std::pair<const char*, const char*> formats[] = {
        {"ply", ".ply"}, {"stl", ".stl"}, {"fbxa", ".fbx"}, {"glb2", ".glb"}};
    for (const auto& [id, ext] : formats) {
        SCOPED_TRACE(id);
        const std::string path = exportedQuad(id, ext);
        Result<Mesh> back = readMesh(path);
        ASSERT_TRUE(back.ok()) << back.error().message();
        ASSERT_EQ(back->triangleCount(), 2u);
        float scale = 1.0f; // FBX exports may carry a unit scale
        const Bounds b = computeBounds(*back);
        if (b.extent().x > 0) scale = 1.0f / b.extent().x;
        for (size_t c = 0; c < 6; ++c) {
            const glm::vec3 p = (back->cornerPosition(c) - b.min) * scale;
            EXPECT_NEAR(glm::distance(p, source.cornerPosition(c)), 0.0f, 1e-5f) << "corner " << c;
        }
    }
}

// A file's bytes held in memory read as the file does, in meso's own readers and in Assimp's
// child (FBX: the child's copy of the bytes, no file); damage is named by the name given.
TEST(MeshIo, BytesInMemoryReadAsTheirFiles) {
    const Mesh source = quad();
    const std::string glb = (scratch() / "bytes.glb").string();
    ASSERT_TRUE(writeGltf(glb, source).ok());
    const std::string files[] = {(scratch() / "quad.obj").string(), exportedQuad("ply", ".ply"),
                                 exportedQuad("stl", ".stl"), exportedQuad("fbxa", ".fbx"), glb};
    for (const std::string& path : files) {
        SCOPED_TRACE(path);
        const std::string bytes = test::readBytes(path);
        Result<Mesh> fromFile = readMesh(path);
        Result<Mesh> fromMemory = readMeshBytes(bytes, lowerExtension(path), path);
        ASSERT_TRUE(fromFile.ok() && fromMemory.ok());
        EXPECT_EQ(fromMemory->positions, fromFile->positions);
        EXPECT_EQ(fromMemory->indices, fromFile->indices);
        EXPECT_EQ(fromMemory->normals, fromFile->normals);
    }
    const std::string fbx = test::readBytes((scratch() / "exported.fbx").string());
    Result<Mesh> cut = readMeshBytes(std::span<const char>(fbx).first(fbx.size() / 3), "fbx",
                                     "scene.zip#part.fbx");
    ASSERT_FALSE(cut.ok());
    EXPECT_EQ(cut.error().file, "scene.zip#part.fbx") << cut.error().message();
    Result<Mesh> unknown = readMeshBytes(fbx, "xyz", "scene.zip#part.xyz");
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().file, "scene.zip#part.xyz");
}

TEST(MeshIo, BadInputIsNamedPrecisely) {
    struct Case {
        const char* name;
        const char* text;
        const char* problem;
    };
    const Case cases[] = {
        {"empty.obj", "# nothing\n", "mesh has no triangles"},
        {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "NaN or infinite position"},
        {"inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n", "NaN or infinite position"},
        {"nan-uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt nan 0\nf 1/1 2/1 3/1\n", "NaN"},
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "index out of range"},
        {"garbage.ply", "ply\nformat ascii 1.0\nelement vertex 99\nend_header\n1 2\n", ""},
        {"garbage.stl", "solid x\nfacet normal 0 0\n", ""},
        {"garbage.glb", "glTF\x02", ""},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string path = write(c.name, c.text);
        Result<Mesh> r = readMesh(path);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().file, path);
        EXPECT_EQ(r.error().kind, ErrorKind::kInput);
        EXPECT_NE(r.error().message().find(c.problem), std::string::npos) << r.error().message();
        EXPECT_EQ(r.error().message().find('\n'), std::string::npos);
    }
}

TEST(MeshIo, UnknownExtensionAndMissingFile) {
    EXPECT_EQ(readMesh("model.xyz").error().message(),
              "unknown mesh extension (use .obj, .ply, .stl, .gltf, .glb, .fbx, .dae, .3ds or "
              "another format Assimp reads) 'model.xyz'");
    EXPECT_EQ(readMesh("/nonexistent/a.obj").error().message(),
              "file not found '/nonexistent/a.obj'");
}

} // namespace meso
