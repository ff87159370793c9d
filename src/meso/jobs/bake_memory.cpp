#include <meso/jobs/bake_memory.h>

#include <meso/bake/ray_scene.h>
#include <meso/core/system_memory.h>

#include <fmt/format.h>

#include <algorithm>

namespace meso {

namespace {

// Measured (docs/PERFORMANCE.md): the process before any mesh (libraries, TBB's and Embree's
// threads), and Embree's robust BVH with its build's primitive references per triangle.
constexpr double kProcessBytes = 64.0 * 1024 * 1024;
// Every stage's sum is raised by this share: the model leaves out small arrays (the low's
// surface, per-thread scratch, the allocator's slack), and an OBJ's counts are sampled.
constexpr double kMargin = 1.08;
// Embree's BVH during its build (with its primitive references) and after, per layout
// (ray_scene.h): measured 98.7 / 62.8 (fast) and 39.8 / 37.3 (compact) on 1M triangles.
constexpr double kFastBuildBytesPerTriangle = 100.0, kFastBytesPerTriangle = 64.0;
constexpr double kCompactBuildBytesPerTriangle = 42.0, kCompactBytesPerTriangle = 38.0;

double meshBytes(const MeshSize& m) {
    double perVertex = 12 + 12; // positions, normals (computed where the file has none)
    if (m.uvs) perVertex += 8;
    if (m.colors) perVertex += 16;
    return perVertex * double(m.vertices) + 12.0 * double(m.triangles);
}

// What the scene keeps of the high: positions, normals, indices.
double sceneMeshBytes(const MeshSize& m) {
    return 24.0 * double(m.vertices) + 12.0 * double(m.triangles);
}

double loadBytes(const MeshSize& m, const std::string& ext) {
    const double v = double(m.vertices), t = double(m.triangles);
    if (ext == ".obj") {
        // The parsed chunks (file positions, UVs and normals, 12-byte corners, face sizes)
        // beside the mapped file, which goes before the welding; then the chunks beside the
        // welding's tables (gathered positions, chains, sources) and the index array.
        const double chunks = (12 + (m.uvs ? 8 : 0) + (m.normals ? 12 : 0)) * v + 40 * t;
        return std::max(double(m.fileBytes) + chunks, chunks + 32 * v + 12 * t);
    }
    double bytes = double(m.fileBytes) + meshBytes(m);
    if (ext != ".ply" && ext != ".glb" && ext != ".gltf" && ext != ".stl")
        bytes += meshBytes(m); // Assimp's mesh comes back from the reader process as bytes,
                               // then becomes a Mesh: twice
    return bytes;
}

double mapBytes(const BakeMemoryInputs& in) {
    const double texels = double(in.width) * double(in.height);
    double bytes = 2 * texels; // coverage, and the padding's copy of it
    bool height = false;
    int mostChannels = 1;
    for (BakeMap m : in.maps) {
        bytes += 4.0 * channelCount(m) * texels;
        mostChannels = std::max(mostChannels, channelCount(m));
        height |= m == BakeMap::kHeight || m == BakeMap::kDisplacement;
    }
    if (height) bytes += 4 * texels;
    return bytes + 2.0 * mostChannels * texels; // the write's 8-bit copy, the encoder's rows
}

} // namespace

uint64_t BakeMemoryEstimate::peak() const { return std::max({load, scene, rays}); }

BakeMemoryEstimate estimateBakeMemory(const BakeMemoryInputs& in) {
    const double low = 2 * loadBytes(in.low, ".obj"); // as read, and with tangents
    const double whole = in.keepsWholeHigh ? meshBytes(in.high) : 0.0;
    const double t = double(in.high.triangles);
    const bool compact = isCompactLayout(SceneLayout::kAuto, size_t(in.high.triangles));
    const double build = compact ? kCompactBuildBytesPerTriangle : kFastBuildBytesPerTriangle;
    const double kept = compact ? kCompactBytesPerTriangle : kFastBytesPerTriangle;
    BakeMemoryEstimate e;
    e.load = uint64_t(kMargin * (kProcessBytes + low + loadBytes(in.high, in.highExtension)));
    e.scene =
        uint64_t(kMargin * (kProcessBytes + low + whole + sceneMeshBytes(in.high) + build * t));
    e.rays = uint64_t(kMargin * (kProcessBytes + low + whole + sceneMeshBytes(in.high) + kept * t +
                                 mapBytes(in)));
    return e;
}

std::string bakeMemoryAdvice(const BakeMemoryInputs& inputs, uint64_t limit) {
    std::vector<std::string> options;
    if (inputs.maps.size() > 1 || inputs.maps[0] != BakeMap::kNormal) {
        BakeMemoryInputs normal = inputs;
        normal.maps = {BakeMap::kNormal};
        normal.keepsWholeHigh = false;
        if (estimateBakeMemory(normal).peak() <= limit)
            options.push_back(fmt::format("--map normal alone ({})",
                                          formatByteSize(estimateBakeMemory(normal).peak())));
    }
    for (int size = std::max(inputs.width, inputs.height) / 2; size >= 512; size /= 2) {
        BakeMemoryInputs smaller = inputs;
        smaller.width = std::max(1, inputs.width * size / std::max(inputs.width, inputs.height));
        smaller.height = std::max(1, inputs.height * size / std::max(inputs.width, inputs.height));
        if (estimateBakeMemory(smaller).peak() <= limit) {
            options.push_back(fmt::format("--size {} ({})", size,
                                          formatByteSize(estimateBakeMemory(smaller).peak())));
            break;
        }
    }
    // The most triangles that fit: the estimate grows with them, so halve the interval.
    uint64_t lo = 0, hi = inputs.high.triangles;
    while (hi - lo > std::max<uint64_t>(1, inputs.high.triangles / 1000)) {
        const uint64_t mid = lo + (hi - lo) / 2;
        BakeMemoryInputs part = inputs;
        const double share = double(mid) / double(std::max<uint64_t>(1, inputs.high.triangles));
        part.high.triangles = mid;
        part.high.vertices = uint64_t(double(inputs.high.vertices) * share);
        part.high.fileBytes = uint64_t(double(inputs.high.fileBytes) * share);
        (estimateBakeMemory(part).peak() <= limit ? lo : hi) = mid;
    }
    if (lo > 0)
        options.push_back(
            fmt::format("a high decimated to at most {:.1f} million triangles", double(lo) / 1e6));
    std::string advice;
    for (size_t i = 0; i < options.size(); ++i)
        advice += (i == 0 ? "" : i + 1 == options.size() ? " or " : ", ") + options[i];
    return advice;
}

} // namespace meso
