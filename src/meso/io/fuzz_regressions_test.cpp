// Every input the fuzzers ever broke a reader with (tests/fuzz/regressions/<target>/), and every
// seed, read again through the reader it broke: each must give a Mesh (or image) or an Error,
// never a crash (the sanitized suite also catches memory errors and undefined behaviour here).
#include <meso/io/mesh/assimp_reader.h>
#include <meso/io/mesh/gltf_reader.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mapped_file.h>
#include <meso/io/mesh/mtl_reader.h>
#include <meso/io/mesh/obj_reader.h>
#include <meso/io/mesh/ply_reader.h>
#include <meso/io/texture/dds_file.h>
#include <meso/io/texture/ktx2_file.h>
#include <meso/io/image/png_file.h>
#include <meso/io/mesh/stl_reader.h>
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace meso {

namespace {

namespace fs = std::filesystem;

// Reads `file` as the fuzz target `target` does; true if a Mesh (or image) or an Error came back.
bool readsCleanly(const std::string& target, const fs::path& file) {
    Result<MappedFile> mapped = MappedFile::open(file.string());
    if (!mapped) return false;
    const std::span<const char> bytes = mapped->bytes();
    const std::string path = file.string();
    if (target == "obj") {
        ObjParseOptions options;
        options.readMaterialLibraries = false;
        options.chunkBytes = 64;
        (void)parseObj(bytes, path, options);
    } else if (target == "mtl") {
        (void)parseMtl(bytes, "/fuzz");
    } else if (target == "ply") {
        (void)parsePly(bytes, path);
    } else if (target == "stl") {
        (void)parseStl(bytes, path);
    } else if (target == "gltf") {
        (void)parseGltf(bytes, path, false);
    } else if (target == "png") {
        (void)readPngFile(path);
        (void)readPngFile(path, true);
    } else if (target == "textures") {
        const std::span<const uint8_t> data(reinterpret_cast<const uint8_t*>(bytes.data()),
                                            bytes.size());
        Result<BlockTexture> texture =
            hasKtx2Signature(data) ? parseKtx2File(data, path) : parseDdsFile(data, path);
        if (texture)
            for (const BlockImage& level : texture->levels) {
                (void)decodeBlocks(level, path);
                (void)flippedVertically(level, path);
            }
    } else if (target == "assimp") {
        // The first byte picks the extension (fuzz_assimp.cpp); the crash must stay in the child.
        static const char* kExtensions[] = {".fbx", ".dae", ".3ds",  ".off",
                                            ".x",   ".ase", ".ms3d", ".lwo"};
        if (bytes.empty()) return true;
        static const test::ScratchDir dir("fuzz-regressions");
        const std::string copy = dir / ("input" + std::string(kExtensions[uint8_t(bytes[0]) % 8]));
        std::FILE* f = std::fopen(copy.c_str(), "wb");
        std::fwrite(bytes.data() + 1, 1, bytes.size() - 1, f);
        std::fclose(f);
        Result<Mesh> mesh = readMeshAssimpIsolated(copy, 20.0);
        if (!mesh) {
            EXPECT_EQ(mesh.error().kind, ErrorKind::kInput);
        }
    } else if (target == "images") {
        // The first byte picks the extension and the colour space (fuzz_images.cpp).
        static const char* kExtensions[] = {".tif", ".exr", ".tga", ".hdr", ".jpg"};
        if (bytes.empty()) return true;
        static const test::ScratchDir dir("fuzz-images");
        const uint8_t pick = uint8_t(bytes[0]);
        const std::string copy = dir / ("input" + std::string(kExtensions[pick % 5]));
        std::FILE* f = std::fopen(copy.c_str(), "wb");
        std::fwrite(bytes.data() + 1, 1, bytes.size() - 1, f);
        std::fclose(f);
        Result<LoadedImage> image =
            readImage(copy, pick / 5 % 2 ? ColorSpace::kSrgb : ColorSpace::kLinear);
        if (!image) {
            EXPECT_EQ(image.error().kind, ErrorKind::kInput) << image.error().message();
            EXPECT_EQ(image.error().message().find('\n'), std::string::npos)
                << image.error().message();
        }
    } else {
        ADD_FAILURE() << "no reader for fuzz target " << target;
    }
    return true;
}

void readAll(const std::string& folder) {
    const fs::path root = test::sourcePath(folder);
    ASSERT_TRUE(fs::is_directory(root)) << root;
    size_t files = 0;
    for (const fs::directory_entry& target : fs::directory_iterator(root)) {
        // Job and scene files are read by tests/job_and_scene_inputs_test.cpp (above io).
        if (!target.is_directory() || target.path().filename() == "job" ||
            target.path().filename() == "scene")
            continue;
        for (const fs::directory_entry& input : fs::directory_iterator(target.path())) {
            SCOPED_TRACE(input.path().string());
            EXPECT_TRUE(readsCleanly(target.path().filename().string(), input.path()));
            ++files;
        }
    }
    EXPECT_GT(files, 0u);
}

} // namespace

TEST(FuzzInputs, RegressionsReadCleanly) { readAll("tests/fuzz/regressions"); }

TEST(FuzzInputs, SeedsReadCleanly) { readAll("tests/fuzz/seeds"); }

} // namespace meso
