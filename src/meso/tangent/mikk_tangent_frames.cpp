// MikkTSpace, written from Mikkelsen's thesis ("Simulation of Wrinkled Surfaces Revisited",
// Technical University of Denmark, 2008; eq. numbers below) and the published description of
// the reference implementation (mikktspace.h: welding, quad splitting, degenerate handling, the
// "4 rules" grouping, angle-weighted averaging). The code is meso's own; only the observable
// results are made to match the reference, which tests/reference checks corner by corner.
//
// Stages, each parallel over triangles or welded vertices where the reference's order does
// not matter, and sequential where it does:
//   1. weld vertices (position, normal, UV compared with float ==) into ids (mikk_welding.h);
//   2. split faces into triangles (quads along the shorter UV diagonal), mark triangles with
//      two equal corner positions as degenerate;
//   3. per healthy triangle: ∂P/∂s and ∂P/∂t (eq. 18, 19), their magnitudes and orientation;
//   4. edge neighbours: per undirected welded edge, the triangles in index order, paired greedily
//      with opposite winding (the reference's pairing, so non-manifold fans match too);
//   5. groups: around each welded vertex, triangles linked through edges at that vertex with the
//      same UV orientation. The only order dependency — a triangle without usable UVs takes the
//      orientation of the first group that reaches it — is kept by running the vertices whose
//      fans hold such triangles in the reference's global order; all others run in parallel;
//   6. per group the angle-weighted average of the projected, normalized ∂P/∂s and ∂P/∂t;
//   7. degenerate triangles copy frames from healthy corners with the same welded vertex.
#include <meso/tangent/mikk_tangent_frames.h>

#include <meso/core/check.h>
#include <meso/core/huge_pages.h>
#include <meso/core/parallel.h>
#include <meso/tangent/mikk_welding.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>

namespace meso {

namespace {

constexpr uint8_t kDegenerate = 1;        // two corner positions are equal
constexpr uint8_t kQuadOneDegenerate = 2; // a quad whose other triangle is degenerate
constexpr uint8_t kGroupWithAny = 4;      // no usable UV derivatives: joins any group
constexpr uint8_t kOrientPreserving = 8;  // UV area > 0

constexpr int32_t kNone = -1;

// The reference's zero tests: |x| > FLT_MIN.
inline bool notZero(float x) { return std::fabs(x) > FLT_MIN; }
inline bool notZero(const glm::vec3& v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }
inline float dot3(const glm::vec3& a, const glm::vec3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline float length3(const glm::vec3& v) { return std::sqrt(dot3(v, v)); }
inline glm::vec3 normalize3(const glm::vec3& v) { return (1.0f / length3(v)) * v; }
inline glm::vec3 normalizeIfNotZero(const glm::vec3& v) { return notZero(v) ? normalize3(v) : v; }
inline glm::vec3 projectOut(const glm::vec3& v, const glm::vec3& n) { return v - dot3(n, v) * n; }

// A triangle of a quad: which of the face's corners it uses (triangle faces need none of this:
// their corners are 3t, 3t + 1, 3t + 2).
struct Triangle {
    uint32_t slot[3]; // output corner (index into mesh.indices) of each corner
    uint32_t face;
};

// The reference's default for corners no group reaches: T = +X, not orientation preserving.
const glm::vec4 kDefaultTangent(1.0f, 0.0f, 0.0f, -1.0f);

// All per-run state: arrays indexed by triangle (t), triangle corner (3t + k), welded id (w).
struct Context {
    const TangentMeshView& mesh;
    bool quads = false;
    size_t triangleCount = 0;
    std::vector<Triangle> triangles; // only when the view has quads
    std::vector<uint8_t> flags;      // per triangle
    std::vector<int32_t> ids;        // per triangle corner: welded vertex id
    std::vector<glm::vec3> os, ot;   // per triangle: normalized ∂P/∂s, ∂P/∂t (or 0)
    std::vector<float> angles;       // per triangle corner: angle in the vertex's tangent plane
    std::vector<int32_t> neighbours; // per triangle edge k (corner k to k+1)
    std::vector<int32_t> assigned;   // per triangle corner: group id (3t + k of its start)
    std::vector<uint32_t> starBegin; // per welded id, into star
    std::vector<uint32_t> star;      // healthy triangle corners 3t + k, grouped by id, t up
    std::vector<glm::vec4> out;      // per output corner: the result
    std::vector<uint8_t> writes;     // per output corner, quads only: frames written so far
    int32_t weldedCount = 0;

    explicit Context(const TangentMeshView& m) : mesh(m) {}

    // Output corner (index into mesh.indices) of triangle corner 3t + k.
    uint32_t slot(size_t corner) const {
        return quads ? triangles[corner / 3].slot[corner % 3] : uint32_t(corner);
    }
    uint32_t face(size_t t) const { return quads ? triangles[t].face : uint32_t(t); }
    glm::vec3 position(size_t corner) const { return mesh.positions[mesh.indices[slot(corner)]]; }
    glm::vec2 uv(size_t corner) const { return mesh.uvs[mesh.indices[slot(corner)]]; }
    glm::vec3 normal(size_t corner) const { return mesh.normals[mesh.indices[slot(corner)]]; }
    bool healthy(size_t t) const { return (flags[t] & kDegenerate) == 0; }
};

// ---- 2. triangles -----------------------------------------------------------------------------

void buildTriangles(Context& c) {
    const TangentMeshView& mesh = c.mesh;
    const size_t faceCount =
        mesh.faceSizes.empty() ? mesh.indices.size() / 3 : mesh.faceSizes.size();
    if (mesh.faceSizes.empty()) {
        c.triangleCount = faceCount;
        return;
    }
    c.quads = true;
    c.triangles.reserve(faceCount * 2);
    uint32_t offset = 0;
    for (size_t f = 0; f < faceCount; ++f) {
        const uint32_t size = mesh.faceSizes[f];
        if (size == 3) {
            c.triangles.push_back({{offset, offset + 1, offset + 2}, uint32_t(f)});
        } else {
            const uint32_t i[4] = {offset, offset + 1, offset + 2, offset + 3};
            auto uvAt = [&](int k) { return mesh.uvs[mesh.indices[i[k]]]; };
            auto posAt = [&](int k) { return mesh.positions[mesh.indices[i[k]]]; };
            // Split along the shorter UV diagonal; on a tie the shorter position diagonal, and
            // 0–2 when those tie too.
            const glm::vec2 d02 = uvAt(2) - uvAt(0), d13 = uvAt(3) - uvAt(1);
            const float uv02 = d02.x * d02.x + d02.y * d02.y;
            const float uv13 = d13.x * d13.x + d13.y * d13.y;
            bool diagonal02;
            if (uv02 < uv13) {
                diagonal02 = true;
            } else if (uv13 < uv02) {
                diagonal02 = false;
            } else {
                const glm::vec3 e02 = posAt(2) - posAt(0), e13 = posAt(3) - posAt(1);
                diagonal02 = !(dot3(e13, e13) < dot3(e02, e02));
            }
            if (diagonal02) {
                c.triangles.push_back({{i[0], i[1], i[2]}, uint32_t(f)});
                c.triangles.push_back({{i[0], i[2], i[3]}, uint32_t(f)});
            } else {
                c.triangles.push_back({{i[0], i[1], i[3]}, uint32_t(f)});
                c.triangles.push_back({{i[1], i[2], i[3]}, uint32_t(f)});
            }
        }
        offset += size;
    }
    c.triangleCount = c.triangles.size();
}

void markDegenerate(Context& c, const std::vector<int32_t>& weldedIds) {
    const size_t n = c.triangleCount;
    assignHugePages(c.flags, n, uint8_t(0));
    assignHugePages(c.ids, 3 * n, 0);
    parallelFor(n, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            for (int k = 0; k < 3; ++k)
                c.ids[3 * t + k] = weldedIds[c.mesh.indices[c.slot(3 * t + k)]];
            const glm::vec3 p0 = c.position(3 * t), p1 = c.position(3 * t + 1),
                            p2 = c.position(3 * t + 2);
            if (p0 == p1 || p0 == p2 || p1 == p2) c.flags[t] |= kDegenerate;
        }
    });
    // Quads with exactly one degenerate triangle are repaired inside the quad (stage 7).
    for (size_t t = 0; t + 1 < n;) {
        if (c.face(t) == c.face(t + 1)) {
            if (c.healthy(t) != c.healthy(t + 1)) {
                c.flags[t] |= kQuadOneDegenerate;
                c.flags[t + 1] |= kQuadOneDegenerate;
            }
            t += 2;
        } else {
            ++t;
        }
    }
}

// ---- 3. per-triangle derivatives ----------------------------------------------------------------

float uvAreaTimesTwo(const Context& c, size_t t) {
    const glm::vec2 t1 = c.uv(3 * t), t2 = c.uv(3 * t + 1), t3 = c.uv(3 * t + 2);
    const float t21x = t2.x - t1.x, t21y = t2.y - t1.y, t31x = t3.x - t1.x, t31y = t3.y - t1.y;
    return t21x * t31y - t21y * t31x;
}

void computeDerivatives(Context& c) {
    const size_t n = c.triangleCount;
    assignHugePages(c.os, n, glm::vec3(0.0f));
    assignHugePages(c.ot, n, glm::vec3(0.0f));
    assignHugePages(c.angles, 3 * n, 0.0f);
    parallelFor(n, 1 << 13, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            if (!c.healthy(t)) continue;
            c.flags[t] |= kGroupWithAny; // until shown to have usable derivatives
            const glm::vec3 v1 = c.position(3 * t), v2 = c.position(3 * t + 1),
                            v3 = c.position(3 * t + 2);
            const glm::vec2 t1 = c.uv(3 * t), t2 = c.uv(3 * t + 1), t3 = c.uv(3 * t + 2);
            const float t21x = t2.x - t1.x, t21y = t2.y - t1.y;
            const float t31x = t3.x - t1.x, t31y = t3.y - t1.y;
            const glm::vec3 d1 = v2 - v1, d2 = v3 - v1;
            const float signedArea = t21x * t31y - t21y * t31x;
            // eq. 18, 19 times the UV area: ∂P/∂s and ∂P/∂t up to the factor 1 / signedArea.
            const glm::vec3 vs = t31y * d1 - t21y * d2;
            const glm::vec3 vt = -t31x * d1 + t21x * d2;
            if (signedArea > 0) c.flags[t] |= kOrientPreserving;
            if (notZero(signedArea)) {
                const float absArea = std::fabs(signedArea);
                const float lenS = length3(vs), lenT = length3(vt);
                const float sign = signedArea > 0 ? 1.0f : -1.0f;
                if (notZero(lenS)) c.os[t] = (sign / lenS) * vs;
                if (notZero(lenT)) c.ot[t] = (sign / lenT) * vt;
                if (notZero(lenS / absArea) && notZero(lenT / absArea))
                    c.flags[t] &= ~kGroupWithAny;
            }
            // The corner angles that weight the vertex averages, measured in each corner's
            // tangent plane (the welded vertex's normal is the corner's own).
            const glm::vec3 p[3] = {v1, v2, v3};
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 nk = c.normal(3 * t + k);
                const glm::vec3 e1 = normalizeIfNotZero(projectOut(p[(k + 2) % 3] - p[k], nk));
                const glm::vec3 e2 = normalizeIfNotZero(projectOut(p[(k + 1) % 3] - p[k], nk));
                const float cosine = std::clamp(dot3(e1, e2), -1.0f, 1.0f);
                c.angles[3 * t + k] = float(std::acos(double(cosine)));
            }
        }
    });
    // A healthy quad whose two triangles disagree on UV orientation takes one orientation: the
    // first triangle's if the second has no usable UVs or the first has at least its UV area.
    for (size_t t = 0; t + 1 < n;) {
        if (!c.healthy(t) || !c.healthy(t + 1) || c.face(t) != c.face(t + 1)) {
            ++t;
            continue;
        }
        const uint8_t a = c.flags[t] & kOrientPreserving, b = c.flags[t + 1] & kOrientPreserving;
        if (a != b) {
            const bool first =
                (c.flags[t + 1] & kGroupWithAny) != 0 ||
                std::fabs(uvAreaTimesTwo(c, t)) >= std::fabs(uvAreaTimesTwo(c, t + 1));
            const size_t from = first ? t : t + 1, to = first ? t + 1 : t;
            c.flags[to] =
                uint8_t((c.flags[to] & ~kOrientPreserving) | (c.flags[from] & kOrientPreserving));
        }
        t += 2;
    }
}

// ---- 4. stars and edge neighbours ---------------------------------------------------------------

// star: for every welded id, the healthy triangle corners at it, in triangle order.
void buildStars(Context& c) {
    const size_t n = c.triangleCount;
    assignHugePages(c.starBegin, size_t(c.weldedCount) + 1, 0u);
    for (size_t t = 0; t < n; ++t)
        if (c.healthy(t))
            for (int k = 0; k < 3; ++k) ++c.starBegin[size_t(c.ids[3 * t + k]) + 1];
    for (size_t w = 0; w < size_t(c.weldedCount); ++w) c.starBegin[w + 1] += c.starBegin[w];
    assignHugePages(c.star, c.starBegin.back(), 0u);
    std::vector<uint32_t> fill;
    reserveHugePages(fill, c.starBegin.size());
    fill.assign(c.starBegin.begin(), c.starBegin.end() - 1);
    for (size_t t = 0; t < n; ++t)
        if (c.healthy(t))
            for (int k = 0; k < 3; ++k)
                c.star[fill[size_t(c.ids[3 * t + k])]++] = uint32_t(3 * t + k);
}

struct EdgeEntry {
    int32_t other; // the edge's larger welded id
    uint32_t triangle;
    uint8_t edge; // edge k runs from corner k to corner k + 1
};

// The reference sorts all edges by (smaller id, larger id, triangle) and pairs each edge that
// has no neighbour yet with the first later edge of the same pair that runs the other way and
// has none either. Each undirected edge is found here from its smaller id's star.
void buildNeighbours(Context& c) {
    assignHugePages(c.neighbours, 3 * c.triangleCount, kNone);
    parallelFor(size_t(c.weldedCount), 1 << 12, [&](size_t begin, size_t end) {
        std::vector<EdgeEntry> edges;
        for (size_t w = begin; w < end; ++w) {
            edges.clear();
            for (uint32_t s = c.starBegin[w]; s < c.starBegin[w + 1]; ++s) {
                const uint32_t corner = c.star[s];
                const uint32_t t = corner / 3, k = corner % 3;
                const int32_t next = c.ids[3 * t + (k + 1) % 3], prev = c.ids[3 * t + (k + 2) % 3];
                if (next > int32_t(w)) edges.push_back({next, t, uint8_t(k)});
                if (prev > int32_t(w)) edges.push_back({prev, t, uint8_t((k + 2) % 3)});
            }
            std::sort(edges.begin(), edges.end(), [](const EdgeEntry& a, const EdgeEntry& b) {
                return a.other != b.other ? a.other < b.other : a.triangle < b.triangle;
            });
            for (size_t i = 0; i < edges.size(); ++i) {
                const EdgeEntry& a = edges[i];
                int32_t& na = c.neighbours[3 * a.triangle + a.edge];
                if (na != kNone) continue;
                const int32_t fromA = c.ids[3 * a.triangle + a.edge];
                for (size_t j = i + 1; j < edges.size() && edges[j].other == a.other; ++j) {
                    const EdgeEntry& b = edges[j];
                    int32_t& nb = c.neighbours[3 * b.triangle + b.edge];
                    // Opposite winding: b runs from a's end to a's start.
                    if (nb == kNone && c.ids[3 * b.triangle + (b.edge + 1) % 3] == fromA) {
                        na = int32_t(b.triangle);
                        nb = int32_t(a.triangle);
                        break;
                    }
                }
            }
        }
    });
}

// ---- 5. groups ----------------------------------------------------------------------------------

inline int cornerAt(const Context& c, uint32_t t, int32_t w) {
    const int32_t* id = &c.ids[3 * t];
    return id[0] == w ? 0 : id[1] == w ? 1 : 2;
}

// Grows the group that starts at triangle corner `start` (welded id w) over edge neighbours
// sharing w: the reference's recursive assignment, in an order-independent form (the set a
// group reaches does not depend on the visiting order).
void growGroup(Context& c, uint32_t start, std::vector<uint32_t>& stack) {
    const uint32_t t0 = start / 3;
    const int32_t w = c.ids[start];
    const int32_t group = int32_t(start);
    const bool orient = (c.flags[t0] & kOrientPreserving) != 0;
    c.assigned[start] = group;
    stack.clear();
    auto pushNeighbours = [&](uint32_t t, int k) {
        const int32_t left = c.neighbours[3 * t + k], right = c.neighbours[3 * t + (k + 2) % 3];
        if (right != kNone) stack.push_back(uint32_t(right));
        if (left != kNone) stack.push_back(uint32_t(left));
    };
    pushNeighbours(t0, int(start % 3));
    while (!stack.empty()) {
        const uint32_t t = stack.back();
        stack.pop_back();
        const int k = cornerAt(c, t, w);
        int32_t& slot = c.assigned[3 * t + k];
        if (slot != kNone) continue; // this group's already, or another group's
        if ((c.flags[t] & kGroupWithAny) != 0 && c.assigned[3 * t] == kNone &&
            c.assigned[3 * t + 1] == kNone && c.assigned[3 * t + 2] == kNone) {
            // The first group to reach a triangle without usable UVs gives it its orientation.
            c.flags[t] =
                uint8_t((c.flags[t] & ~kOrientPreserving) | (orient ? kOrientPreserving : 0));
        }
        if (((c.flags[t] & kOrientPreserving) != 0) != orient) continue;
        slot = group;
        pushNeighbours(t, k);
    }
}

void buildGroups(Context& c) {
    const size_t n = c.triangleCount;
    assignHugePages(c.assigned, 3 * n, kNone);
    // Welded ids whose fan holds a triangle without usable UVs run in the reference's order.
    std::vector<uint8_t> ordered(size_t(c.weldedCount), 0);
    bool anyOrdered = false;
    for (size_t t = 0; t < n; ++t)
        if (c.healthy(t) && (c.flags[t] & kGroupWithAny) != 0) {
            for (int k = 0; k < 3; ++k) ordered[size_t(c.ids[3 * t + k])] = 1;
            anyOrdered = true;
        }
    parallelFor(size_t(c.weldedCount), 1 << 12, [&](size_t begin, size_t end) {
        std::vector<uint32_t> stack;
        for (size_t w = begin; w < end; ++w) {
            if (ordered[w]) continue;
            for (uint32_t s = c.starBegin[w]; s < c.starBegin[w + 1]; ++s)
                if (c.assigned[c.star[s]] == kNone) growGroup(c, c.star[s], stack);
        }
    });
    if (!anyOrdered) return;
    std::vector<uint32_t> stack;
    for (size_t t = 0; t < n; ++t) {
        if (!c.healthy(t) || (c.flags[t] & kGroupWithAny) != 0) continue;
        for (int k = 0; k < 3; ++k)
            if (ordered[size_t(c.ids[3 * t + k])] && c.assigned[3 * t + k] == kNone)
                growGroup(c, uint32_t(3 * t + k), stack);
    }
}

// ---- 6. frames per group ------------------------------------------------------------------------

struct Member {
    uint32_t corner; // 3t + k
    glm::vec3 s, t;  // the triangle's derivatives projected into the vertex's tangent plane
};

// The angle-weighted average over `members` (ascending triangle order) of the projected
// derivatives of the triangles with usable UVs.
// Only the tangent direction is kept: the reference's magnitudes and bitangent average do not
// reach its per-corner output (tangent xyz and sign).
glm::vec3 evaluateSpace(const Context& c, const Member* const* members, size_t count) {
    glm::vec3 sum(0.0f);
    for (size_t i = 0; i < count; ++i) {
        const Member& m = *members[i];
        if ((c.flags[m.corner / 3] & kGroupWithAny) != 0) continue;
        sum = sum + c.angles[m.corner] * m.s;
    }
    return normalizeIfNotZero(sum);
}

void writeSpace(Context& c, uint32_t corner, const glm::vec3& tangent, bool orient) {
    const uint32_t slot = c.slot(corner);
    glm::vec4& out = c.out[slot];
    // A quad's diagonal corner is written by both its triangles: the two frames are averaged
    // (and a frame averaged with itself stays bit for bit the same, as in the reference).
    if (c.quads && c.writes[slot]++ == 1) {
        const glm::vec3 previous(out);
        out = glm::vec4(previous == tangent ? tangent : normalizeIfNotZero(previous + tangent),
                        orient ? 1.0f : -1.0f);
        return;
    }
    out = glm::vec4(tangent, orient ? 1.0f : -1.0f);
}

// The reference splits a group into subgroups of triangles whose projected derivatives lie
// within an angular threshold of each other; with its default of 180° only (numerically)
// opposite directions split. Triangles of one quad, and triangles without usable UVs, always
// join.
void evaluateGroup(Context& c, std::vector<Member>& members, std::vector<const Member*>& list,
                   std::vector<std::vector<const Member*>>& subgroups,
                   std::vector<glm::vec3>& subgroupSpaces) {
    const float thresholdCos = float(std::cos(double(180.0f * float(M_PI) / 180.0f)));
    const uint32_t t0 = members[0].corner / 3;
    const bool orient = (c.flags[t0] & kOrientPreserving) != 0;
    auto joins = [&](const Member& a, const Member& b) {
        const uint32_t ta = a.corner / 3, tb = b.corner / 3;
        if (((c.flags[ta] | c.flags[tb]) & kGroupWithAny) != 0) return true;
        if (c.face(ta) == c.face(tb)) return true;
        return dot3(a.s, b.s) > thresholdCos && dot3(a.t, b.t) > thresholdCos;
    };
    // Fast exact test that every pair joins: all directions within ~89.4° of the first
    // member's keeps every pairwise angle clear of 180° by far more than rounding.
    bool allJoin = true;
    for (const Member& m : members)
        if (!(dot3(m.s, members[0].s) > 0.01f && dot3(m.t, members[0].t) > 0.01f)) {
            allJoin = false;
            break;
        }
    if (allJoin) {
        list.clear();
        for (const Member& m : members) list.push_back(&m);
        const glm::vec3 space = evaluateSpace(c, list.data(), list.size());
        for (const Member& m : members) writeSpace(c, m.corner, space, orient);
        return;
    }
    subgroups.clear();
    subgroupSpaces.clear();
    for (const Member& f : members) {
        list.clear();
        for (const Member& m : members)
            if (joins(f, m)) list.push_back(&m);
        size_t found = 0;
        while (found < subgroups.size() && subgroups[found] != list) ++found;
        if (found == subgroups.size()) {
            subgroups.push_back(list);
            subgroupSpaces.push_back(evaluateSpace(c, list.data(), list.size()));
        }
        writeSpace(c, f.corner, subgroupSpaces[found], orient);
    }
}

void evaluateFrames(Context& c) {
    parallelFor(size_t(c.weldedCount), 1 << 11, [&](size_t begin, size_t end) {
        std::vector<int32_t> groupIds;
        std::vector<Member> members;
        std::vector<const Member*> list;
        std::vector<std::vector<const Member*>> subgroups;
        std::vector<glm::vec3> subgroupSpaces;
        for (size_t w = begin; w < end; ++w) {
            const uint32_t first = c.starBegin[w], last = c.starBegin[w + 1];
            if (first == last) continue;
            groupIds.clear();
            for (uint32_t s = first; s < last; ++s) {
                const int32_t g = c.assigned[c.star[s]];
                if (g != kNone && std::find(groupIds.begin(), groupIds.end(), g) == groupIds.end())
                    groupIds.push_back(g);
            }
            const glm::vec3 n = c.normal(c.star[first]);
            for (const int32_t g : groupIds) {
                members.clear();
                for (uint32_t s = first; s < last; ++s) {
                    const uint32_t corner = c.star[s];
                    if (c.assigned[corner] != g) continue;
                    const uint32_t t = corner / 3;
                    members.push_back({corner, normalizeIfNotZero(projectOut(c.os[t], n)),
                                       normalizeIfNotZero(projectOut(c.ot[t], n))});
                }
                evaluateGroup(c, members, list, subgroups, subgroupSpaces);
            }
        }
    });
}

// ---- 7. degenerate triangles --------------------------------------------------------------------

void repairDegenerate(Context& c) {
    const size_t n = c.triangleCount;
    for (size_t t = 0; t < n; ++t) {
        if (c.healthy(t) || (c.flags[t] & kQuadOneDegenerate) != 0) continue;
        for (int k = 0; k < 3; ++k) {
            const size_t w = size_t(c.ids[3 * t + k]);
            if (c.starBegin[w] == c.starBegin[w + 1]) continue; // no healthy corner: default
            const uint32_t source = c.star[c.starBegin[w]];
            c.out[c.slot(3 * t + k)] = c.out[c.slot(source)];
        }
    }
    // A quad with one degenerate triangle: its fourth corner copies the healthy triangle's
    // corner at the same position.
    if (!c.quads) return;
    uint32_t faceStart = 0;
    std::vector<uint32_t> starts;
    {
        starts.resize(c.mesh.faceSizes.size());
        for (size_t f = 0; f < starts.size(); ++f) {
            starts[f] = faceStart;
            faceStart += c.mesh.faceSizes[f];
        }
    }
    for (size_t t = 0; t < n; ++t) {
        if (!c.healthy(t) || (c.flags[t] & kQuadOneDegenerate) == 0) continue;
        const uint32_t base = starts[c.triangles[t].face];
        int used = 0;
        for (int k = 0; k < 3; ++k) used |= 1 << (c.triangles[t].slot[k] - base);
        const uint32_t missing = (used & 2) == 0   ? 1
                                 : (used & 4) == 0 ? 2
                                 : (used & 8) == 0 ? 3
                                                   : 0;
        const glm::vec3 target = c.mesh.positions[c.mesh.indices[base + missing]];
        for (int k = 0; k < 3; ++k) {
            const uint32_t slot = c.triangles[t].slot[k];
            if (c.mesh.positions[c.mesh.indices[slot]] == target) {
                c.out[base + missing] = c.out[slot];
                break;
            }
        }
    }
}

} // namespace

std::vector<glm::vec4> mikkTSpaceTangents(const TangentMeshView& mesh) {
    MESO_CHECK(!mesh.uvs.empty() && mesh.normals.size() == mesh.positions.size() &&
                   mesh.uvs.size() == mesh.positions.size(),
               "MikkTSpace needs one normal and one UV per vertex");
    Context c(mesh);
    const std::vector<int32_t> weldedIds = weldMikkVertices(mesh, c.weldedCount);
    buildTriangles(c);
    markDegenerate(c, weldedIds);
    computeDerivatives(c);
    buildStars(c);
    buildNeighbours(c);
    buildGroups(c);
    assignHugePages(c.out, mesh.indices.size(), kDefaultTangent);
    if (c.quads) assignHugePages(c.writes, mesh.indices.size(), uint8_t(0));
    evaluateFrames(c);
    repairDegenerate(c);
    return std::move(c.out);
}

} // namespace meso
