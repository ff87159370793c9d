// Octahedral unit-vector encoding: the sphere is projected onto the octahedron |x|+|y|+|z| = 1
// and the lower half is folded over the upper one, giving a point of the square [-1, 1]², which
// is then quantized to two signed-normalized integers of `bits` bits each.
//
// Follows Cigolle, Donow, Evangelakos, Mara, McGuire, Meyer, "A Survey of Efficient
// Representations for Independent Unit Vectors", JCGT 3(2), 2014: §3.3 (oct projection and its
// inverse) and §4 (the "precise" encoder that tries the neighbouring codes and keeps the one
// that decodes closest to the input).
#pragma once

#include <glm/glm.hpp>

namespace meso {

// The square point in [-1, 1]² of unit vector n (n need not be exactly unit; zero maps to 0,0,
// which decodes to +Z).
glm::vec2 octProject(const glm::vec3& n);
// The unit vector of square point p (clamped to [-1, 1]²).
glm::vec3 octUnproject(glm::vec2 p);

// Integer codes of square point p: code = round(p · M) + M with M = 2^(bits−1) − 1, in
// [0, 2M], so that 0 (the +Z axis) is exact. `bits` in 2..16.
glm::ivec2 octQuantize(glm::vec2 p, int bits);
glm::vec2 octDequantize(glm::ivec2 code, int bits);

// Round-to-nearest codes of n, and the precise codes: of the four codes around n's square
// point, the one whose decoded vector makes the smallest angle with n.
glm::ivec2 octEncodeNearest(const glm::vec3& n, int bits);
glm::ivec2 octEncodePrecise(const glm::vec3& n, int bits);
// The unit vector of a code.
glm::vec3 octDecode(glm::ivec2 code, int bits);

} // namespace meso
