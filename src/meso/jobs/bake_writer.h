// What a bake writes, staged until the whole bake succeeds: each map with its metadata (green
// flipped for DirectX, quantized: 8-bit data dithered, colour rounded), the packed files, and
// the low mesh as glTF with a material of the baked maps. Nothing takes its final name before
// commit(); a writer destroyed uncommitted removes what it staged.
#pragma once

#include <meso/core/atomic_file.h>
#include <meso/core/image.h>
#include <meso/core/result.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/gltf_writer.h>
#include <meso/jobs/bake_job.h>

#include <map>
#include <string>

namespace meso {

class BakeWriter {
public:
    // Images go to `result.images` as well where `run.keepImages` is set; with
    // `run.writeFiles` false nothing is written.
    BakeWriter(const BakeJob& job, const RunBakeOptions& run, BakeJobResult& result)
        : mJob(job), mRun(run), mResult(result) {}

    // One map of UDIM tile `tile` (-1: the atlas); [lo, hi] is a height map's range in mesh
    // units. Flips `image`'s green for DirectX and quantizes it in place.
    Status write(const std::string& path, BakeMap map, int tile, Image& image, float lo, float hi);
    // A packed file (bake_outputs.h): sRGB-encoded and rounded where it holds colour, else
    // linear data, dithered to 8 bits.
    Status writePacked(const std::string& path, const PackSpec& pack, int tile, Image& image);
    // The low mesh with its tangents and a material of the job's PNG maps (glTF's slots).
    Status writeGltf(const std::string& path, const Mesh& lowWithTangents, const Mesh* high);
    // Metadata per kind of map (the scales of curvature, thickness and position maps).
    void setMapMetadata(std::map<BakeMap, std::map<std::string, std::string>> metadata) {
        mMapMetadata = std::move(metadata);
    }
    // Renames every staged file into place (AtomicFileSet::commit).
    Status commit() { return mFiles.commit(); }

private:
    // The options every file of the job shares.
    ImageWriteOptions writeOptions(const std::string& path, int bits) const;
    Status stageImage(const std::string& path, Image& image, const ImageWriteOptions& write,
                      bool dither);

    const BakeJob& mJob;
    const RunBakeOptions& mRun;
    BakeJobResult& mResult;
    AtomicFileSet mFiles; // removed unless committed
    std::map<BakeMap, std::map<std::string, std::string>> mMapMetadata;
};

// The low mesh's glTF material: every file glTF has a slot for, where it is a PNG
// (validateBakeJob makes sure the normal map is). Base colour: the base-color map, or a pack of
// its R, G, B (and opacity in A: alpha as `high`'s materials blend or mask); occlusion: a file
// with ao or occlusion in R; metallic-roughness: a pack with roughness in G and metallic in B
// (glTF reads those channels of it); emission: the emissive map.
GltfMaterial bakedGltfMaterial(const BakeJob& job, const Mesh* high);

} // namespace meso
