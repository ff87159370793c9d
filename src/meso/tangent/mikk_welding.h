// Stage 1 of the MikkTSpace generator (mikk_tangent_frames.h): vertices whose position, normal
// and UV compare equal as floats (−0 equal to +0, as ==) share one welded id, as in the
// reference's welding. Hashes in parallel, then numbers the ids in order of first vertex in one
// pass over an open-addressing table, so the ids are the same at any thread count.
#pragma once

#include <meso/tangent/tangent_space.h>

#include <cstdint>
#include <vector>

namespace meso {

// Welded id per vertex of `mesh`; `count` receives the number of distinct ids.
std::vector<int32_t> weldMikkVertices(const TangentMeshView& mesh, int32_t& count);

} // namespace meso
