// What a bake reads before it casts a ray: the low mesh with its MikkTSpace tangents and the
// UDIM tiles it uses (warning about its UVs), the cage, and the attributes and material
// textures of the high mesh that the job's maps read.
#pragma once

#include <meso/bake/bake_maps.h>
#include <meso/bake/cage.h>
#include <meso/bake/high_attributes.h>
#include <meso/core/result.h>
#include <meso/jobs/bake_job.h>
#include <meso/mesh/mesh.h>

#include <functional>
#include <string>
#include <vector>

namespace meso {

using BakeWarning = std::function<void(const std::string&)>;

// The low mesh as read and with its tangents, and the UDIM tiles it uses ({-1}: the atlas).
struct LowMeshes {
    Mesh read;    // as the file holds it
    Mesh tangent; // with MikkTSpace tangents
    std::vector<int> tiles;
};

// Reads the low mesh, checks its UVs (errors: none; with udim, none in a tile) and warns about
// what will not bake (UVs outside the square or a tile, overlaps, parts without UVs);
// `statsResolution` is the raster the UV statistics use.
Result<LowMeshes> loadLow(const BakeJob& job, int statsResolution, const BakeWarning& warn);

// The job's cage mesh, or the low mesh extruded by --extrude (else 1% of its diagonal).
Result<CageCorners> buildCage(const BakeJob& job, const Mesh& low);

// Whether a map of `maps` reads the high mesh beyond its triangles (materials, colours, parts,
// the whole mesh's bounds): the high is then kept beside its ray scene.
bool readsHighBeyondTriangles(const std::vector<BakeMap>& maps);

// Whether the bake needs HighAttributes: a map reads them, or a map of normals takes in the
// normal textures of the high mesh's materials (unless the job leaves them out).
bool needsHighAttributes(const BakeJob& job, const std::vector<BakeMap>& maps, const Mesh& high);

// The high mesh's attributes that `maps` read, with their textures; what the mesh lacks is an
// error where the map would be meaningless (vertex colours), else a warning (a missing
// texture: its factor is used).
Result<HighAttributes> loadHighAttributes(const BakeJob& job, const Mesh& high,
                                          const std::vector<BakeMap>& maps,
                                          const BakeWarning& warn);

} // namespace meso
