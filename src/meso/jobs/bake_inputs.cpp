#include <meso/jobs/bake_inputs.h>

#include <meso/bake/baker.h>
#include <meso/core/text.h>
#include <meso/io/image/image_io.h>
#include <meso/io/mesh/mesh_io.h>
#include <meso/mesh/uv_stats.h>
#include <meso/tangent/tangent_space.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meso {

namespace {

// The triangles of UDIM tile `tile`, their UVs moved into [0, 1]² (for the UV statistics).
Mesh trianglesOfTile(const Mesh& mesh, int tile) {
    Mesh part;
    part.positions = mesh.positions;
    const glm::vec2 origin = udimTileOrigin(tile);
    part.uvSets.push_back(mesh.uvSets[0]);
    for (glm::vec2& uv : part.uvSets[0]) uv -= origin;
    const std::vector<glm::vec2>& uv = mesh.uvSets[0];
    for (size_t c = 0; c + 2 < mesh.indices.size(); c += 3)
        if (udimTileOf(uv[mesh.indices[c]], uv[mesh.indices[c + 1]], uv[mesh.indices[c + 2]]) ==
            tile)
            part.indices.insert(part.indices.end(), mesh.indices.begin() + std::ptrdiff_t(c),
                                mesh.indices.begin() + std::ptrdiff_t(c + 3));
    return part;
}

bool isUnitVectorMap(BakeMap m) { return bakeMapRow(m).unitVectors; }

bool hasNormalTexture(const Mesh& high) {
    return std::any_of(high.materials.begin(), high.materials.end(),
                       [](const MeshMaterial& m) { return !m.normalTexture.empty(); });
}

// A material's texture: colour ones linear, data ones as stored. An embedded one (GLB) is
// read from its bytes in memory (readImageBytes), never through a file.
Result<LoadedImage> readMaterialTexture(const MaterialTexture& texture, ColorSpace space) {
    if (texture.bytes.empty()) return readImage(texture.path, space);
    return readImageBytes(texture.bytes, texture.path, space);
}

// The textures a material channel reads, with what they are called in messages and how they
// are decoded.
struct ChannelTexture {
    BakeMap map;
    MaterialTexture MeshMaterial::*texture;
    Image MaterialImages::*image;
    const char* what;
    ColorSpace space;
};
constexpr ChannelTexture kChannelTextures[] = {
    {BakeMap::kBaseColor, &MeshMaterial::baseColorTexture, &MaterialImages::baseColor,
     "base-colour", ColorSpace::kSrgb},
    {BakeMap::kOpacity, &MeshMaterial::baseColorTexture, &MaterialImages::baseColor, "base-colour",
     ColorSpace::kSrgb},
    {BakeMap::kOpacity, &MeshMaterial::opacityTexture, &MaterialImages::opacity, "opacity",
     ColorSpace::kLinear},
    {BakeMap::kRoughness, &MeshMaterial::metallicRoughnessTexture,
     &MaterialImages::metallicRoughness, "metallic-roughness", ColorSpace::kLinear},
    {BakeMap::kRoughness, &MeshMaterial::roughnessTexture, &MaterialImages::roughness, "roughness",
     ColorSpace::kLinear},
    {BakeMap::kMetallic, &MeshMaterial::metallicRoughnessTexture,
     &MaterialImages::metallicRoughness, "metallic-roughness", ColorSpace::kLinear},
    {BakeMap::kMetallic, &MeshMaterial::metallicTexture, &MaterialImages::metallic, "metallic",
     ColorSpace::kLinear},
    {BakeMap::kEmissive, &MeshMaterial::emissiveTexture, &MaterialImages::emissive, "emissive",
     ColorSpace::kSrgb},
    {BakeMap::kOcclusion, &MeshMaterial::occlusionTexture, &MaterialImages::occlusion, "occlusion",
     ColorSpace::kLinear},
};

} // namespace

Result<LowMeshes> loadLow(const BakeJob& job, int statsResolution, const BakeWarning& warn) {
    Result<Mesh> read = readMesh(job.low);
    if (!read) return read.error();
    if (!read->hasUvs())
        return inputError(job.low, "the low mesh has no UVs: a bake writes into its UV atlas, so "
                                   "unwrap it first (e.g. Blender's Smart UV Project) and export "
                                   "the UVs");
    LowMeshes low;
    low.tiles = {-1};
    if (job.udim) {
        const UdimTiles found = findUdimTiles(*read, 0);
        if (found.tiles.empty())
            return inputError(job.low, "no UV triangle lies in a UDIM tile (1001 to 2000: u in "
                                       "[0, 10), v in [0, 100))");
        if (found.outsideTriangles > 0)
            warn(fmt::format("{} UV triangles lie outside the UDIM tiles 1001 to 2000 (u < 0, "
                             "u >= 10 or v < 0): they are not baked ('{}')",
                             found.outsideTriangles, job.low));
        low.tiles = found.tiles;
    }
    // A part exported without UVs (its faces had none) has only zero-area UV triangles.
    if (read->hasParts() && read->trianglePart.size() == read->triangleCount()) {
        std::vector<double> uvArea(read->partNames.size(), 0.0);
        const std::vector<glm::vec2>& uv = read->uvSets[0];
        for (size_t t = 0; t < read->triangleCount(); ++t) {
            const glm::vec2 a = uv[read->indices[3 * t]], b = uv[read->indices[3 * t + 1]],
                            c = uv[read->indices[3 * t + 2]];
            const glm::vec2 e1 = b - a, e2 = c - a;
            uvArea[read->trianglePart[t]] += std::abs(double(e1.x * e2.y - e1.y * e2.x));
        }
        for (size_t p = 0; p < uvArea.size(); ++p)
            if (!(uvArea[p] > 0))
                warn(fmt::format("low part '{}' has no UVs (all its UV triangles have zero "
                                 "area): it is not baked ('{}')",
                                 read->partNames[p], job.low));
    }
    Result<Mesh> withFrames = withTangents(*read, TangentMethod::kMikkTSpace, 0, job.low);
    if (!withFrames) return withFrames.error();
    if (!job.udim) {
        const UvStats uv = computeUvStats(*read, 0, statsResolution);
        if (uv.outsideShare > 0)
            warn(fmt::format("{:.1f}% of the low mesh's UV area lies outside [0,1]²: those "
                             "texels are not baked (--udim bakes every UDIM tile) ('{}')",
                             100 * uv.outsideShare, job.low));
        if (uv.overlappedShare > 0)
            warn(fmt::format("{:.2f}% of the UV square is covered by overlapping triangles: "
                             "those texels show only the lowest-numbered triangle ('{}')",
                             100 * uv.overlappedShare, job.low));
    } else
        for (int tile : low.tiles) {
            const UvStats uv = computeUvStats(trianglesOfTile(*read, tile), 0, statsResolution);
            if (uv.overlappedShare > 0)
                warn(fmt::format("{:.2f}% of UDIM tile {} is covered by overlapping triangles: "
                                 "those texels show only the lowest-numbered triangle ('{}')",
                                 100 * uv.overlappedShare, tile, job.low));
        }
    low.read = std::move(*read);
    low.tangent = std::move(*withFrames);
    return low;
}

Result<CageCorners> buildCage(const BakeJob& job, const Mesh& low) {
    if (!job.cage.empty()) {
        Result<Mesh> cageMesh = readMesh(job.cage);
        if (!cageMesh) return cageMesh.error();
        return explicitCage(low, *cageMesh, job.cage);
    }
    const float diagonal = glm::length(computeBounds(low).extent());
    return extrudedCage(low, job.extrude >= 0 ? job.extrude : 0.01f * diagonal);
}

bool readsHighBeyondTriangles(const std::vector<BakeMap>& maps) {
    // Position maps read the whole high mesh's bounds from the attributes (a group's scene
    // holds only its part).
    return std::any_of(maps.begin(), maps.end(),
                       [](BakeMap m) { return bakeMapRow(m).highNeeds != kNeedsNothing; });
}

bool needsHighAttributes(const BakeJob& job, const std::vector<BakeMap>& maps, const Mesh& high) {
    return readsHighBeyondTriangles(maps) ||
           (!job.ignoreHighNormalTextures &&
            std::any_of(maps.begin(), maps.end(), isUnitVectorMap) && hasNormalTexture(high));
}

Result<HighAttributes> loadHighAttributes(const BakeJob& job, const Mesh& high,
                                          const std::vector<BakeMap>& maps,
                                          const BakeWarning& warn) {
    const auto wants = [&](BakeMap m) {
        return std::find(maps.begin(), maps.end(), m) != maps.end();
    };
    if (wants(BakeMap::kVertexColor) && high.colorSets.empty())
        return inputError(job.high, "--map vertex-color needs vertex colours (OBJ 'v x y z r g "
                                    "b', PLY red green blue, glTF COLOR_0), and the high mesh "
                                    "has none");
    if (wants(BakeMap::kPartId) && !high.hasParts())
        warn(fmt::format("the high mesh has no named parts: its part-id map is one colour ('{}')",
                         job.high));
    if (!high.hasMaterials())
        for (BakeMap m : maps)
            if (bakeMapRow(m).highNeeds & kNeedsMaterials)
                warn(fmt::format("the high mesh has no materials: its {} map is one {} ('{}')",
                                 toString(m), isColorMap(m) ? "colour" : "value", job.high));
    if (wants(BakeMap::kOcclusion) &&
        std::none_of(high.materials.begin(), high.materials.end(),
                     [](const MeshMaterial& m) { return !m.occlusionTexture.empty(); }))
        warn(fmt::format("no material of the high mesh has an occlusion texture: its occlusion "
                         "map is white (1); --map ao traces the occlusion ('{}')",
                         job.high));
    std::vector<MaterialImages> images(high.materials.size());
    const bool normals =
        !job.ignoreHighNormalTextures && std::any_of(maps.begin(), maps.end(), isUnitVectorMap);
    for (size_t m = 0; m < high.materials.size(); ++m) {
        const MeshMaterial& material = high.materials[m];
        // Each texture once, however many maps read it.
        const auto load = [&](const MaterialTexture& texture, Image& image, const char* what,
                              ColorSpace space) {
            if (texture.empty() || !image.empty()) return;
            if (!high.hasUvs()) {
                warn(fmt::format("material '{}' has a {} texture but the high mesh has no UVs: "
                                 "its factor is used ('{}')",
                                 material.name, what, job.high));
                return;
            }
            Result<LoadedImage> read = readMaterialTexture(texture, space);
            if (!read) {
                warn(fmt::format("cannot read the {} texture of material '{}': {}; its factor "
                                 "is used",
                                 what, material.name, read.error().message()));
                return;
            }
            image = std::move(read->image);
        };
        for (const ChannelTexture& c : kChannelTextures)
            if (wants(c.map)) load(material.*c.texture, images[m].*c.image, c.what, c.space);
        if (normals) load(material.normalTexture, images[m].normal, "normal", ColorSpace::kLinear);
    }
    HighAttributes attributes =
        makeHighAttributes(high, std::move(images), wants(BakeMap::kCurvature), normals);
    const std::string ext = lowerExtension(job.high);
    attributes.srgbVertexColors = ext != ".gltf" && ext != ".glb";
    attributes.vertexColorsTintBaseColor = !attributes.srgbVertexColors;
    return attributes;
}

} // namespace meso
