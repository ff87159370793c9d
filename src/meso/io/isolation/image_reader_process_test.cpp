#include <meso/io/isolation/image_reader_process.h>

#include <meso/io/texture/mip_chain_io.h>
#include <meso/io/image/oiio_backend.h>
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

namespace meso {

namespace {

const test::ScratchDir& scratch() {
    static const test::ScratchDir dir("image-reader");
    return dir;
}

Image gradient(int width, int height, int channels, float scale) {
    Image image(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                image.pixel(x, y)[c] = scale * float((x * 7 + y * 13 + c * 29) % 97) / 96.0f;
    return image;
}

// An EXR of half floats with meso's metadata, written once.
const std::string& metadataExr() {
    static const std::string path = [] {
        const std::string p = scratch() / "metadata.exr";
        ImageWriteOptions options;
        options.bits = 16;
        options.metadata = {{"space", "tangent"}, {"green", "+y"}};
        EXPECT_TRUE(writeImage(p, gradient(37, 21, 3, 2.0f), options).ok());
        return p;
    }();
    return path;
}

bool sameValues(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels() &&
           std::memcmp(a.data(), b.data(), a.values().size() * sizeof(float)) == 0;
}

Result<LoadedImage> readInThisProcess(const std::string& path) {
    const Result<const OiioBackend*> backend = oiioBackend(path);
    if (!backend) return backend.error();
    return (*backend)->readImage(path);
}

} // namespace

TEST(ImageReaderProcess, HandsTheImageBackAsMesoWouldReadIt) {
    Result<ImageReply> reply = askImageReader(ImageReaderOp::kReadImage, metadataExr());
    ASSERT_TRUE(reply.ok()) << reply.error().message();
    ASSERT_FALSE(reply->error) << reply->error->message();
    Result<LoadedImage> direct = readInThisProcess(metadataExr());
    ASSERT_TRUE(direct.ok()) << direct.error().message();
    ASSERT_EQ(reply->images.size(), 1u);
    EXPECT_TRUE(sameValues(reply->images[0], direct->image));
    EXPECT_EQ(reply->info.format, "openexr");
    EXPECT_EQ(reply->info.bitsPerChannel, 16);
    EXPECT_TRUE(reply->info.isFloat);
    EXPECT_EQ(reply->info.colorSpaceTag, direct->info.colorSpaceTag);
    EXPECT_EQ(reply->info.metadata, direct->info.metadata);
    EXPECT_EQ(reply->info.metadata.at("space"), "tangent");
}

TEST(ImageReaderProcess, PixelsThroughSharedMemoryAreTheSame) {
    // The path where the system refuses process_vm_readv, taken on purpose; then the direct one.
    for (const PixelCopy copy : {PixelCopy::kSharedMemory, PixelCopy::kDirect}) {
        Result<ImageReply> reply =
            askImageReader(ImageReaderOp::kReadImage, metadataExr(), 0, copy);
        ASSERT_TRUE(reply.ok()) << reply.error().message();
        ASSERT_FALSE(reply->error) << reply->error->message();
        ASSERT_EQ(reply->images.size(), 1u);
        EXPECT_TRUE(sameValues(reply->images[0], readInThisProcess(metadataExr())->image));
    }
}

TEST(ImageReaderProcess, HandsEveryLevelBack) {
    const std::string path = scratch() / "levels.exr";
    MipChainOutput chain{
        path,
        {gradient(8, 6, 2, 1), gradient(4, 3, 2, 3), gradient(2, 1, 2, 5), gradient(1, 1, 2, 7)},
        {}};
    chain.options.bits = 32;
    ASSERT_TRUE(writeMipChains({&chain, 1}).ok());
    Result<ImageReply> reply = askImageReader(ImageReaderOp::kReadLevels, path);
    ASSERT_TRUE(reply.ok()) << reply.error().message();
    ASSERT_FALSE(reply->error) << reply->error->message();
    ASSERT_EQ(reply->images.size(), chain.levels.size());
    for (size_t i = 0; i < chain.levels.size(); ++i)
        EXPECT_TRUE(sameValues(reply->images[i], chain.levels[i])) << "level " << i;
    Result<ImageReply> shared =
        askImageReader(ImageReaderOp::kReadLevels, path, 0, PixelCopy::kSharedMemory);
    ASSERT_TRUE(shared.ok() && !shared->error);
    ASSERT_EQ(shared->images.size(), chain.levels.size());
    for (size_t i = 0; i < chain.levels.size(); ++i)
        EXPECT_TRUE(sameValues(shared->images[i], chain.levels[i])) << "level " << i;
}

TEST(ImageReaderProcess, HandsTheFilesErrorBack) {
    const std::string path = scratch() / "damaged.tif";
    std::ofstream(path, std::ios::binary) << std::string("II*\0garbage", 11);
    Result<ImageReply> reply = askImageReader(ImageReaderOp::kReadImage, path);
    ASSERT_TRUE(reply.ok()) << reply.error().message();
    ASSERT_TRUE(reply->error);
    const Result<LoadedImage> direct = readInThisProcess(path);
    ASSERT_FALSE(direct.ok());
    EXPECT_EQ(reply->error->message(), direct.error().message());
    EXPECT_EQ(reply->error->kind, ErrorKind::kInput);
}

TEST(ImageReaderProcess, RelativePathsFollowTheCallersDirectory) {
    // The reader starts (or already runs) in this directory; the caller then moves.
    ASSERT_TRUE(readImageThroughOiio(metadataExr()).ok());
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::current_path(std::filesystem::path(metadataExr()).parent_path());
    const Result<LoadedImage> read = readImageThroughOiio("metadata.exr");
    const Result<LoadedImage> missing = readImageThroughOiio("no-such.exr");
    std::ofstream("damaged-here.tif", std::ios::binary) << std::string("II*\0garbage", 11);
    const Result<LoadedImage> damaged = readImageThroughOiio("damaged-here.tif");
    std::filesystem::current_path(before);
    ASSERT_TRUE(read.ok()) << read.error().message();
    EXPECT_EQ(read->image.width(), 37);
    ASSERT_FALSE(damaged.ok());
    EXPECT_EQ(damaged.error().file, "damaged-here.tif");
    ASSERT_FALSE(missing.ok());
}

namespace {

// The reader build that answers the test requests, for the rest of this test's process (each
// test runs in a process of its own).
void useTestReader() { ::setenv("MESO_IMAGE_READER", MESO_TEST_IMAGE_READER, 1); }

} // namespace

TEST(ImageReaderProcess, TheInstalledReaderRefusesTestRequests) {
    Result<ImageReply> reply = askImageReader(ImageReaderOp::kCrashForTest, metadataExr());
    ASSERT_TRUE(reply.ok()) << reply.error().message();
    ASSERT_TRUE(reply->error.has_value());
    EXPECT_EQ(reply->error->problem, "meso-image-reader takes no test requests");
    Result<LoadedImage> next = readImageThroughOiio(metadataExr());
    ASSERT_TRUE(next.ok()) << next.error().message();
}

TEST(ImageReaderProcess, ACrashBecomesTheFilesErrorAndTheNextFileReads) {
    useTestReader();
    Result<ImageReply> crashed = askImageReader(ImageReaderOp::kCrashForTest, metadataExr());
    ASSERT_FALSE(crashed.ok());
    EXPECT_EQ(crashed.error().kind, ErrorKind::kInput);
    EXPECT_EQ(crashed.error().file, metadataExr());
    // Under AddressSanitizer the segmentation fault ends in its report and an abort.
    EXPECT_EQ(crashed.error().problem.rfind("the image reader crashed on this file (", 0), 0u)
        << crashed.error().problem;
    Result<LoadedImage> next = readImageThroughOiio(metadataExr());
    ASSERT_TRUE(next.ok()) << next.error().message();
    EXPECT_EQ(next->image.width(), 37);
}

TEST(ImageReaderProcess, ACrashWhileFreeingTheImageIsThatFilesError) {
    useTestReader();
    // Where a codec damaged the heap, the reader often dies freeing that file's images: the
    // file is blamed (tried twice, in two readers), not the next one.
    ASSERT_TRUE(readImageThroughOiio(metadataExr()).ok());
    Result<ImageReply> crashed =
        askImageReader(ImageReaderOp::kCrashOnReleaseForTest, metadataExr());
    ASSERT_FALSE(crashed.ok());
    EXPECT_EQ(crashed.error().problem.rfind("the image reader crashed on this file (", 0), 0u)
        << crashed.error().problem;
    Result<LoadedImage> next = readImageThroughOiio(metadataExr());
    ASSERT_TRUE(next.ok()) << next.error().message();
}

TEST(ImageReaderProcess, AReaderThatCannotStartIsAMissingFeature) {
    // A reader that exits at once (a library missing), then one of another build (a wrong
    // hello): exit code 5 with the reason, never a damaged-file error.
    const std::string other = scratch() / "other-build-reader";
    std::ofstream(other) << "#!/bin/sh\nprintf 'notmeso!' >&0\nsleep 5\n";
    std::filesystem::permissions(other, std::filesystem::perms::owner_all);
    const struct {
        const char* program;
        const char* why;
    } cases[] = {{"/bin/false", "could not start (exit status 1)"},
                 {nullptr, "belongs to another meso build"}};
    useTestReader();
    ASSERT_TRUE(readImageThroughOiio(metadataExr()).ok()); // a test reader runs
    for (const auto& c : cases) {
        ::setenv("MESO_IMAGE_READER", c.program ? c.program : other.c_str(), 1);
        // The running reader ends (a crash), and the file is tried in a fresh one.
        Result<ImageReply> reply = askImageReader(ImageReaderOp::kCrashForTest, metadataExr());
        Result<LoadedImage> next = readImageThroughOiio(metadataExr());
        ::unsetenv("MESO_IMAGE_READER");
        ASSERT_FALSE(next.ok());
        EXPECT_EQ(next.error().kind, ErrorKind::kMissingFeature);
        EXPECT_NE(next.error().problem.find(c.why), std::string::npos) << next.error().problem;
    }
    Result<LoadedImage> read = readImageThroughOiio(metadataExr());
    ASSERT_TRUE(read.ok()) << read.error().message();
}

TEST(ImageReaderProcess, AHangIsKilledAndTheNextFileReads) {
    useTestReader();
    Result<ImageReply> hung = askImageReader(ImageReaderOp::kHangForTest, metadataExr(), 0.5);
    ASSERT_FALSE(hung.ok());
    EXPECT_EQ(hung.error().problem, "the image reader did not finish in 0.5 s on this file");
    Result<LoadedImage> next = readImageThroughOiio(metadataExr());
    ASSERT_TRUE(next.ok()) << next.error().message();
    EXPECT_EQ(next->image.height(), 21);
}

TEST(ImageReaderProcess, ThreadsReadAtOnceEachWhole) {
    const Result<LoadedImage> expected = readInThisProcess(metadataExr());
    ASSERT_TRUE(expected.ok());
    std::vector<int> same(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < 5; ++i) {
                const Result<LoadedImage> read = readImageThroughOiio(metadataExr());
                same[size_t(t)] += read.ok() && sameValues(read->image, expected->image);
            }
        });
    for (std::thread& thread : threads) thread.join();
    EXPECT_EQ(same, std::vector<int>(4, 5));
}

TEST(ImageReaderProcess, AForkedProcessStartsItsOwnReader) {
    // The parent's reader is running; a forked child (a worker pool) and the parent read at the
    // same time, each getting its own image whole.
    ASSERT_TRUE(readImageThroughOiio(metadataExr()).ok());
    const Result<LoadedImage> expected = readInThisProcess(metadataExr());
    ASSERT_TRUE(expected.ok());
    std::fflush(nullptr);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        bool same = true;
        for (int i = 0; i < 20; ++i) {
            const Result<LoadedImage> read = readImageThroughOiio(metadataExr());
            same = same && read.ok() && sameValues(read->image, expected->image);
        }
        ::_exit(same ? 0 : 1);
    }
    int same = 0;
    for (int i = 0; i < 20; ++i) {
        const Result<LoadedImage> read = readImageThroughOiio(metadataExr());
        same += read.ok() && sameValues(read->image, expected->image);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    EXPECT_EQ(same, 20);
}

TEST(ImageStream, ReplyHeaderRoundTripsAndRefusesDamage) {
    ImageReply reply;
    reply.info.format = "tiff";
    reply.info.bitsPerChannel = 16;
    reply.info.colorSpaceTag = "sRGB";
    reply.info.metadata = {{"a", "1"}, {"b", ""}};
    reply.images.emplace_back(5, 3, 4);
    reply.images.emplace_back(2, 1, 4);
    const std::vector<char> bytes = encodeImageReplyHeader(reply);
    Result<ImageReply> back = decodeImageReplyHeader(bytes, "x.tif");
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->info.format, "tiff");
    EXPECT_EQ(back->info.bitsPerChannel, 16);
    EXPECT_EQ(back->info.metadata, reply.info.metadata);
    ASSERT_EQ(back->images.size(), 2u);
    EXPECT_EQ(back->images[1].width(), 2);
    EXPECT_EQ(back->images[1].channels(), 4);
    for (size_t cut = 0; cut < bytes.size(); ++cut) {
        const Result<ImageReply> damaged =
            decodeImageReplyHeader(std::span<const char>(bytes).first(cut), "x.tif");
        ASSERT_FALSE(damaged.ok()) << cut;
        EXPECT_EQ(damaged.error().problem, "the image reader handed back a damaged reply");
    }
    ImageReply failed;
    failed.error = inputError("y.exr", "cannot read image", "scan line 4");
    Result<ImageReply> error = decodeImageReplyHeader(encodeImageReplyHeader(failed), "y.exr");
    ASSERT_TRUE(error.ok() && error->error);
    EXPECT_EQ(error->error->message(), failed.error->message());
}

} // namespace meso
