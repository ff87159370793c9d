// A bake's memory, stated before it is needed: from the meshes' sizes (io/mesh/mesh_size.h) and the
// job's maps and target size, the peak resident memory of each stage of runBakeJob, so that a
// bake that cannot fit stops with one line before it reads a mesh, instead of an out-of-memory
// kill part way through.
//
// The model follows what each stage holds at its peak (bytes, V vertices and T triangles of
// the high mesh, W × H texels):
//   load:  the reader's peak: the mapped file and its arrays (binary PLY / GLB: file + mesh;
//          OBJ: the parsed chunks beside the file, then beside the welding tables).
//   scene: the high as the scene keeps it (12 V positions + 12 V normals + 12 T indices; the
//          whole mesh again where attribute maps or bake groups read it) + Embree's build (its
//          primitive references and the BVH, per layout: ray_scene.h).
//   rays:  the scene + every float map (4 · channels · W · H) + coverage and height scratch +
//          the write's 8-bit copy of one map.
// The coefficients were measured on the bench_sculpt meshes (docs/PERFORMANCE.md, "Sculpt-
// scale highs"); the estimate errs on the high side.
#pragma once

#include <meso/bake/baker.h>
#include <meso/io/mesh/mesh_size.h>

#include <cstdint>
#include <string>
#include <vector>

namespace meso {

struct BakeMemoryInputs {
    MeshSize high, low;
    std::string highExtension; // lower case with the dot (".ply"): which reader's peak applies
    int width = 1024, height = 1024;
    std::vector<BakeMap> maps{BakeMap::kNormal};
    bool keepsWholeHigh = false; // attribute maps or bake groups read the mesh beside the scene
};

struct BakeMemoryEstimate {
    uint64_t load = 0, scene = 0, rays = 0; // each stage's peak, whole process
    uint64_t peak() const;
};

BakeMemoryEstimate estimateBakeMemory(const BakeMemoryInputs& inputs);

// What would fit in `limit` bytes, as one clause for the refusal's message: normal maps alone,
// a smaller target, or the most high triangles that would fit. Empty where none would.
std::string bakeMemoryAdvice(const BakeMemoryInputs& inputs, uint64_t limit);

} // namespace meso
