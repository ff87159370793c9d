#include <meso/jobs/bake_writer.h>

#include <meso/core/text.h>
#include <meso/jobs/option_names.h>
#include <meso/maps/dither.h>

#include <fmt/format.h>

#include <algorithm>

namespace meso {

Status BakeWriter::write(const std::string& path, BakeMap map, int tile, Image& image, float lo,
                         float hi) {
    const bool tangentSpace = map == BakeMap::kNormal ||
                              (map == BakeMap::kBentNormal && mJob.space == MapSpace::kTangent);
    const bool directX = bakeJobGreen(mJob) == GreenConvention::kDirectX;
    if (tangentSpace && directX)
        for (size_t i = 0; i < image.pixelCount(); ++i)
            image.data()[3 * i + 1] = 1.0f - image.data()[3 * i + 1];
    if (mRun.keepImages) mResult.images.push_back({map, tile, path, image, {}});
    if (!mRun.writeFiles) return {};
    const int minimumBits = bakeMapRow(map).minimumBits;
    ImageWriteOptions write =
        writeOptions(path, minimumBits == 32 ? 32 : std::max(minimumBits, mJob.bits));
    // Colour maps are written sRGB-encoded, rounded (ids land on their palette codes).
    if (isColorMap(map)) write.space = ColorSpace::kSrgb;
    write.metadata["map"] = toString(map);
    if (tangentSpace) {
        write.metadata["green"] = directX ? "-y (DirectX)" : "+y (OpenGL)";
        write.metadata["tangent_space"] =
            "mikktspace, bitangent " + nameOf(bitangentNames(), mJob.bitangent);
    }
    if (map == BakeMap::kBentNormal) write.metadata["space"] = optionName(mJob.space);
    if (const auto it = mMapMetadata.find(map); it != mMapMetadata.end())
        for (const auto& [key, value] : it->second) write.metadata[key] = value;
    if (map == BakeMap::kHeight || map == BakeMap::kDisplacement) {
        write.metadata["height_min"] = fmt::format("{}", lo);
        write.metadata["height_max"] = fmt::format("{}", hi);
        write.metadata["units"] = map == BakeMap::kHeight ? "normalized to height_min .. "
                                                            "height_max mesh units"
                                                          : "mesh units";
    }
    return stageImage(path, image, write, !isColorMap(map));
}

Status BakeWriter::writePacked(const std::string& path, const PackSpec& pack, int tile,
                               Image& image) {
    if (mRun.keepImages) mResult.images.push_back({BakeMap::kNormal, tile, path, image, pack.name});
    if (!mRun.writeFiles) return {};
    ImageWriteOptions write = writeOptions(path, mJob.bits);
    if (pack.srgb) write.space = ColorSpace::kSrgb;
    std::string channels;
    for (const PackChannel& c : pack.channels)
        channels += (channels.empty() ? "" : ",") + toString(c);
    write.metadata["map"] = "packed";
    write.metadata["channels"] = channels;
    return stageImage(path, image, write, !pack.srgb);
}

Status BakeWriter::writeGltf(const std::string& path, const Mesh& lowWithTangents,
                             const Mesh* high) {
    // The .glb embeds the maps' bytes, read from where they wait; a .gltf names them by their
    // final names (the temporaries lie in the same folder).
    GltfWriteOptions gltf;
    gltf.material = bakedGltfMaterial(mJob, high);
    for (const std::string* texture :
         {&gltf.material.normalTexture, &gltf.material.occlusionTexture,
          &gltf.material.baseColorTexture, &gltf.material.metallicRoughnessTexture,
          &gltf.material.emissiveTexture})
        if (const std::filesystem::path staged = mFiles.stagedPath(*texture); !staged.empty())
            gltf.stagedTextures[*texture] = staged.string();
    const AtomicFile& staged = mFiles.stage(path);
    if (Status s = meso::writeGltf(staged.temporaryPath().string(), lowWithTangents, gltf); !s) {
        Error e = s.error();
        if (e.file == staged.temporaryPath().string()) e.file = path;
        return e;
    }
    return {};
}

ImageWriteOptions BakeWriter::writeOptions(const std::string& path, int bits) const {
    ImageWriteOptions write;
    write.bits = bits;
    write.blockFormat = mJob.format;
    write.bc7Quality = mJob.bc7Quality;
    write.zstdLevel = lowerExtension(path) == ".ktx2" ? mJob.zstd : 0;
    return write;
}

// Every file waits under its temporary name until all of the bake's are written.
Status BakeWriter::stageImage(const std::string& path, Image& image, const ImageWriteOptions& write,
                              bool dither) {
    if (write.bits == 8 && dither) image = ditheredTo8Bit(std::move(image), Dither::kOrdered);
    return writeImage(mFiles.stage(path).temporaryPath().string(), image, write);
}

GltfMaterial bakedGltfMaterial(const BakeJob& job, const Mesh* high) {
    GltfMaterial material;
    const auto channelIs = [](const BakeFile& f, size_t i, std::initializer_list<BakeMap> maps) {
        if (f.map) return i == 0 && std::find(maps.begin(), maps.end(), *f.map) != maps.end();
        if (i >= f.pack.channels.size()) return false;
        const PackChannel& c = f.pack.channels[i];
        return c.map && !c.inverted && std::find(maps.begin(), maps.end(), *c.map) != maps.end();
    };
    bool alpha = false;
    for (const BakeFile& f : bakeJobFiles(job)) {
        if (lowerExtension(f.path) != ".png") continue;
        if (f.map == BakeMap::kNormal) material.normalTexture = f.path;
        if (f.map == BakeMap::kEmissive)
            material.emissiveTexture = f.path, material.emissiveFactor = glm::vec3(1.0f);
        if ((f.map == BakeMap::kBaseColor ||
             (!f.map && f.pack.srgb && f.pack.channels[0].map == BakeMap::kBaseColor)) &&
            material.baseColorTexture.empty()) {
            material.baseColorTexture = f.path;
            alpha = channelIs(f, 3, {BakeMap::kOpacity});
        }
        if (material.occlusionTexture.empty() &&
            channelIs(f, 0, {BakeMap::kAmbientOcclusion, BakeMap::kOcclusion}))
            material.occlusionTexture = f.path;
        if (material.metallicRoughnessTexture.empty() && !f.map &&
            channelIs(f, 1, {BakeMap::kRoughness}) && channelIs(f, 2, {BakeMap::kMetallic})) {
            material.metallicRoughnessTexture = f.path;
            material.metallicFactor = material.roughnessFactor = 1;
        }
    }
    if (alpha && high) {
        const auto mode = [&](AlphaMode m) {
            return std::find_if(high->materials.begin(), high->materials.end(),
                                [&](const MeshMaterial& x) { return x.alphaMode == m; });
        };
        if (const auto mask = mode(AlphaMode::kMask); mask != high->materials.end())
            material.alphaMode = GltfAlphaMode::kMask, material.alphaCutoff = mask->alphaCutoff;
        else if (mode(AlphaMode::kBlend) != high->materials.end())
            material.alphaMode = GltfAlphaMode::kBlend;
    }
    return material;
}

} // namespace meso
