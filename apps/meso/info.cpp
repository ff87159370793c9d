// meso info FILE: a readable summary of a mesh or an image (--json: one JSON object).
#include "command.h"

#include <meso/jobs/bake_memory.h>
#include <meso/core/system_memory.h>
#include <meso/core/text.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/io/mesh/mesh_size.h>
#include <meso/io/image/normal_map_file.h>
#include <meso/maps/normal_map_detect.h>
#include <meso/mesh/uv_stats.h>
#include <meso/tangent/tangent_agreement.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>

namespace meso::cli {

namespace {

struct InfoOptions {
    std::string path;
    bool json = false;
};

nlohmann::json describeMesh(const Mesh& mesh) {
    nlohmann::json j;
    j["kind"] = "mesh";
    j["vertices"] = mesh.vertexCount();
    j["triangles"] = mesh.triangleCount();
    const Bounds b = computeBounds(mesh);
    j["bounds"] = {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}};
    j["normals"] = mesh.hasNormals();
    j["tangents"] = mesh.hasTangents();
    j["uv_sets"] = mesh.uvSets.size();
    j["zero_area_triangles"] = countZeroAreaTriangles(mesh);
    nlohmann::json sets = nlohmann::json::array();
    for (int s = 0; s < int(mesh.uvSets.size()); ++s) {
        const UvStats stats = computeUvStats(mesh, s);
        sets.push_back({{"covered", stats.coveredShare},
                        {"overlapped", stats.overlappedShare},
                        {"outside_unit_square", stats.outsideShare},
                        {"zero_uv_area_triangles", stats.zeroUvAreaTriangles}});
    }
    j["uv"] = sets;
    // Parts, materials and colour sets only where the file has them, so that the object of a
    // plain mesh stays as it was.
    const auto trianglesPer = [&](const std::vector<uint32_t>& ids, size_t names) {
        std::vector<size_t> counts(names, 0);
        for (const uint32_t id : ids) ++counts[id];
        return counts;
    };
    if (mesh.hasParts()) {
        const std::vector<size_t> counts = trianglesPer(mesh.trianglePart, mesh.partNames.size());
        nlohmann::json parts = nlohmann::json::array();
        for (size_t p = 0; p < mesh.partNames.size(); ++p)
            parts.push_back({{"name", mesh.partNames[p]}, {"triangles", counts[p]}});
        j["parts"] = parts;
    }
    if (mesh.hasMaterials()) {
        const std::vector<size_t> counts =
            trianglesPer(mesh.triangleMaterial, mesh.materials.size());
        nlohmann::json materials = nlohmann::json::array();
        for (size_t m = 0; m < mesh.materials.size(); ++m) {
            const MeshMaterial& material = mesh.materials[m];
            const glm::vec4& f = material.baseColorFactor;
            const glm::vec3& e = material.emissiveFactor;
            nlohmann::json entry = {{"name", material.name},
                                    {"triangles", counts[m]},
                                    {"base_color_factor", {f.x, f.y, f.z, f.w}},
                                    {"base_color_texture", material.baseColorTexture.path},
                                    {"metallic_factor", material.metallicFactor},
                                    {"roughness_factor", material.roughnessFactor},
                                    {"emissive_factor", {e.x, e.y, e.z}}};
            // The other textures, where the material names them.
            for (const auto& [key, texture] :
                 {std::pair{"metallic_roughness_texture", &material.metallicRoughnessTexture},
                  {"metallic_texture", &material.metallicTexture},
                  {"roughness_texture", &material.roughnessTexture},
                  {"emissive_texture", &material.emissiveTexture},
                  {"opacity_texture", &material.opacityTexture},
                  {"occlusion_texture", &material.occlusionTexture},
                  {"normal_texture", &material.normalTexture}})
                if (!texture->empty()) entry[key] = texture->path;
            materials.push_back(std::move(entry));
        }
        j["materials"] = materials;
    }
    if (!mesh.colorSets.empty()) {
        nlohmann::json colorSets = nlohmann::json::array();
        for (const auto& set : mesh.colorSets) {
            glm::vec4 lo(1e30f), hi(-1e30f);
            for (const glm::vec4& c : set) lo = glm::min(lo, c), hi = glm::max(hi, c);
            colorSets.push_back(
                {{"min", {lo.x, lo.y, lo.z, lo.w}}, {"max", {hi.x, hi.y, hi.z, hi.w}}});
        }
        j["color_sets"] = colorSets;
    }
    if (mesh.hasTangents() && mesh.hasNormals() && mesh.hasUvs()) {
        // Whether the file's tangents are MikkTSpace's for its own normals and first UV set.
        const Result<TangentAgreement> a = agreementWithMikkTSpace(mesh, 0);
        if (a) {
            constexpr double kAgreeRadians = 1e-4;
            j["tangent_agreement"] = {
                {"method", "mikktspace"},
                {"corners", a->compared + a->zeroLength},
                {"max_angle_rad", a->maxAngleRadians},
                {"max_angle_deg", a->maxAngleRadians * 180.0 / 3.14159265358979323846},
                {"sign_mismatches", a->signMismatches},
                {"zero_length", a->zeroLength},
                {"agrees", a->maxAngleRadians <= kAgreeRadians && a->signMismatches == 0 &&
                               a->zeroLength == 0}};
        }
    }
    return j;
}

// What `meso bake` would need with this file as its high mesh (over a small low), from its
// header alone (jobs/bake_memory.h): normal maps at 2048² and 4096², and normal + AO at 4096².
nlohmann::json bakeMemoryOf(const MeshSize& size, const std::string& path) {
    BakeMemoryInputs in;
    in.high = size;
    in.highExtension = lowerExtension(path);
    in.low.vertices = 4096, in.low.triangles = 8192, in.low.fileBytes = 1 << 20;
    nlohmann::json j;
    j["triangles_estimated"] = size.triangles;
    j["exact_counts"] = size.exact;
    const auto peak = [&](int side, std::vector<BakeMap> maps) {
        in.width = in.height = side;
        in.maps = std::move(maps);
        return estimateBakeMemory(in).peak();
    };
    j["normal_2048"] = peak(2048, {BakeMap::kNormal});
    j["normal_4096"] = peak(4096, {BakeMap::kNormal});
    j["normal_ao_4096"] = peak(4096, {BakeMap::kNormal, BakeMap::kAmbientOcclusion});
    if (const std::optional<MemoryLimit> limit = availableMemory())
        j["available"] = {{"bytes", limit->bytes}, {"source", limit->source}};
    return j;
}

void printBakeMemory(const nlohmann::json& m) {
    const auto size = [&](const char* key) { return formatByteSize(m[key].get<uint64_t>()); };
    std::printf("  bake memory as the high (estimated from the %s): normal 2048² %s, normal "
                "4096² %s, normal + ao 4096² %s",
                m["exact_counts"].get<bool>() ? "header" : "file size", size("normal_2048").c_str(),
                size("normal_4096").c_str(), size("normal_ao_4096").c_str());
    if (m.contains("available"))
        std::printf("; %s available (%s)",
                    formatByteSize(m["available"]["bytes"].get<uint64_t>()).c_str(),
                    m["available"]["source"].get<std::string>().c_str());
    std::printf("\n");
}

void printMesh(const std::string& path, const nlohmann::json& j) {
    std::printf("%s: mesh\n", path.c_str());
    std::printf("  vertices   %zu\n", j["vertices"].get<size_t>());
    std::printf("  triangles  %zu (%zu with zero area)\n", j["triangles"].get<size_t>(),
                j["zero_area_triangles"].get<size_t>());
    const auto& mn = j["bounds"]["min"];
    const auto& mx = j["bounds"]["max"];
    std::printf("  bounds     [%g, %g, %g] .. [%g, %g, %g]\n", mn[0].get<double>(),
                mn[1].get<double>(), mn[2].get<double>(), mx[0].get<double>(), mx[1].get<double>(),
                mx[2].get<double>());
    std::printf("  normals    %s\n", j["normals"].get<bool>() ? "yes" : "no (will be computed)");
    std::printf("  tangents   %s\n", j["tangents"].get<bool>() ? "yes" : "no");
    if (j.contains("tangent_agreement")) {
        const auto& a = j["tangent_agreement"];
        std::printf("    vs MikkTSpace (UV set 0): %s, max angle %.3g rad (%.3g deg), %zu of %zu "
                    "corners with the other sign\n",
                    a["agrees"].get<bool>() ? "agrees" : "differs",
                    a["max_angle_rad"].get<double>(), a["max_angle_deg"].get<double>(),
                    a["sign_mismatches"].get<size_t>(), a["corners"].get<size_t>());
    }
    std::printf("  UV sets    %zu\n", j["uv_sets"].get<size_t>());
    for (size_t s = 0; s < j["uv"].size(); ++s) {
        const auto& u = j["uv"][s];
        std::printf("    set %zu: %.1f%% of the UV square covered, %.1f%% overlapped, "
                    "%.1f%% of UV area outside [0,1], %zu triangles with zero UV area\n",
                    s, 100 * u["covered"].get<double>(), 100 * u["overlapped"].get<double>(),
                    100 * u["outside_unit_square"].get<double>(),
                    u["zero_uv_area_triangles"].get<size_t>());
    }
    if (j.contains("parts")) {
        std::printf("  parts      %zu\n", j["parts"].size());
        for (const auto& p : j["parts"])
            std::printf("    %s: %zu triangles\n", p["name"].get<std::string>().c_str(),
                        p["triangles"].get<size_t>());
    }
    if (j.contains("materials")) {
        std::printf("  materials  %zu\n", j["materials"].size());
        for (const auto& m : j["materials"]) {
            const auto& f = m["base_color_factor"];
            std::printf("    %s: %zu triangles, base colour (%.3g, %.3g, %.3g, %.3g)%s%s\n",
                        m["name"].get<std::string>().c_str(), m["triangles"].get<size_t>(),
                        f[0].get<double>(), f[1].get<double>(), f[2].get<double>(),
                        f[3].get<double>(), m["base_color_texture"] == "" ? "" : " × ",
                        m["base_color_texture"].get<std::string>().c_str());
        }
    }
    if (j.contains("color_sets")) {
        std::printf("  colour sets %zu\n", j["color_sets"].size());
        for (size_t s = 0; s < j["color_sets"].size(); ++s) {
            const auto& c = j["color_sets"][s];
            std::printf(
                "    set %zu: RGBA %.3g .. %.3g, %.3g .. %.3g, %.3g .. %.3g, %.3g .. %.3g\n", s,
                c["min"][0].get<double>(), c["max"][0].get<double>(), c["min"][1].get<double>(),
                c["max"][1].get<double>(), c["min"][2].get<double>(), c["max"][2].get<double>(),
                c["min"][3].get<double>(), c["max"][3].get<double>());
        }
    }
}

nlohmann::json describeImage(const LoadedImage& loaded) {
    const Image& image = loaded.image;
    nlohmann::json j;
    j["kind"] = "image";
    j["format"] = loaded.info.format;
    j["width"] = image.width();
    j["height"] = image.height();
    j["channels"] = image.channels();
    j["bits_per_channel"] = loaded.info.bitsPerChannel;
    j["float"] = loaded.info.isFloat;
    j["color_space"] = loaded.info.colorSpaceTag.empty() ? "unstated" : loaded.info.colorSpaceTag;
    if (!loaded.info.blockFormat.empty()) {
        j["block_format"] = loaded.info.blockFormat;
        if (!loaded.info.supercompression.empty())
            j["supercompression"] = loaded.info.supercompression;
        j["mip_levels"] = loaded.info.mipLevels;
    }
    nlohmann::json ranges = nlohmann::json::array();
    for (int c = 0; c < image.channels(); ++c) {
        float lo = 1e30f, hi = -1e30f;
        for (size_t i = 0; i < image.pixelCount(); ++i) {
            const float v = image.data()[i * size_t(image.channels()) + size_t(c)];
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
        ranges.push_back({lo, hi});
    }
    j["range"] = ranges;
    const NormalMapGuess guess = guessNormalMap(image);
    // A map meso wrote states its kind in its metadata; that wins over the guess.
    const std::optional<NormalMapKind> stated = statedNormalMapKind(loaded);
    j["normal_map"] = {{"kind", toString(stated ? *stated : guess.kind)},
                       {"kind_stated", stated.has_value()},
                       {"unit_share", guess.unitShare},
                       {"content_share", guess.contentShare},
                       {"green", toString(guess.green)},
                       {"green_confidence", guess.greenConfidence}};
    j["metadata"] = loaded.info.metadata;
    return j;
}

void printImage(const std::string& path, const nlohmann::json& j) {
    std::printf("%s: image (%s)\n", path.c_str(), j["format"].get<std::string>().c_str());
    std::printf("  size        %d x %d, %d channels\n", j["width"].get<int>(),
                j["height"].get<int>(), j["channels"].get<int>());
    std::printf("  bit depth   %d%s\n", j["bits_per_channel"].get<int>(),
                j["float"].get<bool>() ? " (float)" : "");
    std::printf("  colour space %s\n", j["color_space"].get<std::string>().c_str());
    if (j.contains("block_format"))
        std::printf(
            "  blocks      %s%s, %d mip level%s (level 0 described below)\n",
            j["block_format"].get<std::string>().c_str(),
            j.contains("supercompression")
                ? (", " + j["supercompression"].get<std::string>() + " supercompressed").c_str()
                : "",
            j["mip_levels"].get<int>(), j["mip_levels"].get<int>() == 1 ? "" : "s");
    static const char* kNames[] = {"R", "G", "B", "A"};
    for (size_t c = 0; c < j["range"].size(); ++c)
        std::printf("  %s range     %.4f .. %.4f\n", kNames[c], j["range"][c][0].get<double>(),
                    j["range"][c][1].get<double>());
    const auto& nm = j["normal_map"];
    std::printf("  looks like  %s (%.1f%% unit vectors)", nm["kind"].get<std::string>().c_str(),
                100 * nm["unit_share"].get<double>());
    if (nm["green"] != "unknown")
        std::printf(", green %s (confidence %.2f)", nm["green"].get<std::string>().c_str(),
                    nm["green_confidence"].get<double>());
    std::printf("\n");
    for (const auto& [key, value] : j["metadata"].items())
        std::printf("  meso:%s = %s\n", key.c_str(), value.get<std::string>().c_str());
}

int runInfo(const InfoOptions& options) {
    if (isReadableMeshExtension(options.path)) {
        // A header that cannot be read gives no estimate; the reader names the problem.
        const Result<MeshSize> size = peekMeshSize(options.path);
        Result<Mesh> mesh = readMesh(options.path);
        if (!mesh) return reportError(mesh.error());
        nlohmann::json j = describeMesh(*mesh);
        j["file"] = options.path;
        if (size) j["bake_memory"] = bakeMemoryOf(*size, options.path);
        if (options.json)
            std::printf("%s\n", j.dump().c_str());
        else {
            printMesh(options.path, j);
            if (size) printBakeMemory(j["bake_memory"]);
        }
        return 0;
    }
    Result<LoadedImage> image = readImage(options.path);
    if (!image) return reportError(image.error());
    nlohmann::json j = describeImage(*image);
    j["file"] = options.path;
    if (options.json)
        std::printf("%s\n", j.dump().c_str());
    else
        printImage(options.path, j);
    return 0;
}

} // namespace

RunCommand addInfoCommand(CLI::App& parent, const GlobalOptions&) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* sub = parent.add_subcommand("info", "summary of a mesh or an image");
    sub->add_option("file", options->path, "mesh (.obj .ply .fbx .gltf .glb .stl) or image")
        ->required();
    sub->add_flag("--json", options->json, "print one JSON object");
    return [options] { return runInfo(*options); };
}

} // namespace meso::cli
