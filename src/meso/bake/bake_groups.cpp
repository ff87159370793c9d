#include <meso/bake/bake_groups.h>

#include <meso/core/check.h>
#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <map>

namespace meso {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Per triangle, the base name of its part ("" for a mesh without parts).
std::vector<std::string> triangleBaseNames(const Mesh& mesh) {
    std::vector<std::string> bases;
    for (const std::string& part : mesh.partNames) bases.push_back(partBaseName(part));
    std::vector<std::string> names(mesh.triangleCount());
    if (mesh.trianglePart.size() == mesh.triangleCount())
        for (size_t t = 0; t < names.size(); ++t) names[t] = bases[mesh.trianglePart[t]];
    return names;
}

} // namespace

std::string partBaseName(std::string_view name) {
    std::string base = lower(name);
    for (std::string_view suffix : {"_high", "_low", "_hi", "_lo"})
        if (base.size() > suffix.size() && base.ends_with(suffix)) {
            base.resize(base.size() - suffix.size());
            break;
        }
    return base;
}

Result<std::vector<BakeGroup>>
matchPartsByName(const Mesh& low, const Mesh& high, const std::string& lowPath,
                 const std::string& highPath, const std::function<void(const std::string&)>& warn) {
    const std::vector<std::string> lowNames = triangleBaseNames(low);
    const std::vector<std::string> highNames = triangleBaseNames(high);
    if (!low.hasParts())
        return inputError(lowPath, "--match name needs named parts (OBJ o / g, glTF node "
                                   "names), and the low mesh has none");
    if (!high.hasParts())
        return inputError(highPath, "--match name needs named parts (OBJ o / g, glTF node "
                                    "names), and the high mesh has none");
    // Groups in the order their low parts first appear (a stable order for the same files).
    std::map<std::string, size_t> index;
    std::vector<BakeGroup> groups;
    for (size_t t = 0; t < lowNames.size(); ++t)
        if (index.emplace(lowNames[t], groups.size()).second) {
            BakeGroup g;
            g.name = lowNames[t];
            g.lowTriangles.assign(low.triangleCount(), 0);
            groups.push_back(std::move(g));
        }
    for (size_t t = 0; t < lowNames.size(); ++t) groups[index[lowNames[t]]].lowTriangles[t] = 1;
    for (size_t t = 0; t < highNames.size(); ++t)
        if (auto it = index.find(highNames[t]); it != index.end())
            groups[it->second].highTriangles.push_back(uint32_t(t));
    std::vector<std::string> unmatched;
    std::erase_if(groups, [&](const BakeGroup& g) {
        if (!g.highTriangles.empty()) return false;
        unmatched.push_back(g.name.empty() ? "(unnamed)" : g.name);
        return true;
    });
    if (groups.empty())
        return inputError(lowPath, fmt::format("--match name paired no low part with a part of "
                                               "'{}' (base names are part names without "
                                               "_low/_high/_lo/_hi, any case)",
                                               highPath));
    if (!unmatched.empty() && warn)
        warn(fmt::format("{} low part(s) have no high part of the same base name and are not "
                         "baked: {} ('{}')",
                         unmatched.size(), fmt::join(unmatched, ", "), lowPath));
    return groups;
}

Result<std::vector<BakeGroup>> explicitGroups(const Mesh& low, const Mesh& high,
                                              const std::vector<BakeGroupSpec>& specs,
                                              const std::string& lowPath,
                                              const std::string& highPath,
                                              const std::function<void(const std::string&)>& warn) {
    if (!low.hasParts())
        return inputError(lowPath, "bake groups name parts (OBJ o / g, glTF node names), and "
                                   "the low mesh has none");
    if (!high.hasParts())
        return inputError(highPath, "bake groups name parts (OBJ o / g, glTF node names), and "
                                    "the high mesh has none");
    const auto partIndex = [](const Mesh& mesh, const std::string& name) -> int {
        for (size_t p = 0; p < mesh.partNames.size(); ++p)
            if (mesh.partNames[p] == name) return int(p);
        return -1;
    };
    std::vector<int> lowGroup(low.partNames.size(), -1);
    std::vector<BakeGroup> groups;
    for (const BakeGroupSpec& spec : specs) {
        BakeGroup g;
        g.name = spec.name;
        g.extrude = spec.extrude, g.maxFront = spec.maxFront, g.maxBack = spec.maxBack;
        std::vector<uint8_t> lowParts(low.partNames.size(), 0), highParts(high.partNames.size(), 0);
        for (const std::string& name : spec.lowParts) {
            const int p = partIndex(low, name);
            if (p < 0)
                return inputError(lowPath, fmt::format("bake group '{}' names low part '{}', which "
                                                       "the low mesh does not have",
                                                       spec.name, name));
            if (lowGroup[size_t(p)] >= 0)
                return inputError(lowPath,
                                  fmt::format("low part '{}' is in two bake groups ('{}' "
                                              "and '{}')",
                                              name, groups[size_t(lowGroup[size_t(p)])].name,
                                              spec.name));
            lowGroup[size_t(p)] = int(groups.size());
            lowParts[size_t(p)] = 1;
        }
        for (const std::string& name : spec.highParts) {
            const int p = partIndex(high, name);
            if (p < 0)
                return inputError(highPath, fmt::format("bake group '{}' names high part '{}', "
                                                        "which the high mesh does not have",
                                                        spec.name, name));
            highParts[size_t(p)] = 1;
        }
        g.lowTriangles.assign(low.triangleCount(), 0);
        for (size_t t = 0; t < low.triangleCount(); ++t)
            g.lowTriangles[t] = lowParts[low.trianglePart.empty() ? 0 : low.trianglePart[t]];
        for (size_t t = 0; t < high.triangleCount(); ++t)
            if (highParts[high.trianglePart.empty() ? 0 : high.trianglePart[t]])
                g.highTriangles.push_back(uint32_t(t));
        groups.push_back(std::move(g));
    }
    std::vector<std::string> ungrouped;
    for (size_t p = 0; p < low.partNames.size(); ++p)
        if (lowGroup[p] < 0) ungrouped.push_back(low.partNames[p]);
    if (!ungrouped.empty() && warn)
        warn(fmt::format("{} low part(s) are in no bake group and are not baked: {} ('{}')",
                         ungrouped.size(), fmt::join(ungrouped, ", "), lowPath));
    return groups;
}

Result<std::vector<RayScene>> buildGroupScenes(Mesh&& high, const std::vector<BakeGroup>& groups,
                                               const std::string& highPath,
                                               const RaySceneOptions& options) {
    MESO_CHECK(!groups.empty(), "at least one group");
    // Every group shades with the whole mesh's normals, as an unmatched bake does.
    Mesh grouped;
    grouped.normals = high.hasNormals() ? std::move(high.normals) : computeVertexNormals(high);
    std::vector<size_t> firstTriangles;
    size_t triangles = 0;
    for (const BakeGroup& g : groups)
        firstTriangles.push_back(triangles), triangles += g.highTriangles.size();
    // The groups' index rows, in group order (a triangle two groups list is in both).
    reserveHugePages(grouped.indices, 3 * triangles);
    grouped.indices.resize(3 * triangles);
    for (size_t g = 0; g < groups.size(); ++g) {
        const std::vector<uint32_t>& ids = groups[g].highTriangles;
        parallelFor(ids.size(), size_t(1) << 16, [&](size_t begin, size_t end) {
            for (size_t t = begin; t < end; ++t)
                std::copy_n(&high.indices[3 * size_t(ids[t])], 3,
                            &grouped.indices[3 * (firstTriangles[g] + t)]);
        });
    }
    grouped.positions = std::move(high.positions);
    high = Mesh();
    return RayScene::buildRanges(std::move(grouped), firstTriangles, highPath, options);
}

BakeOutput bakeGroupedMaps(const Mesh& low, const CageCorners& cage,
                           const std::vector<BakeGroup>& groups,
                           const std::vector<RayScene>& scenes, const BakeOptions& options) {
    MESO_CHECK(groups.size() == scenes.size() && !groups.empty(), "one scene per group");
    // One set of maps for every group: each writes only its own low triangles' texels (an
    // earlier group keeps a texel two groups' UVs share), and the height map is normalized
    // once, over every group's hits.
    BakeOutput out = emptyBakeOutput(options);
    BakeHeights heights = emptyBakeHeights(options);
    for (size_t g = 0; g < groups.size(); ++g) {
        const BakeGroup& group = groups[g];
        BakeOptions groupOptions = options;
        groupOptions.lowTriangles = group.lowTriangles;
        groupOptions.highTriangles = group.highTriangles;
        groupOptions.group = uint32_t(g);
        if (group.maxFront >= 0) groupOptions.maxFrontMeshUnits = group.maxFront;
        if (group.maxBack >= 0) groupOptions.maxBackMeshUnits = group.maxBack;
        if (group.extrude >= 0)
            bakeMapsInto(low, extrudedCage(low, group.extrude), scenes[g], groupOptions, out,
                         heights);
        else
            bakeMapsInto(low, cage, scenes[g], groupOptions, out, heights);
    }
    normalizeBakedHeights(out, heights, options);
    return out;
}

} // namespace meso
