// The fine ("high") mesh as an Embree 3 scene for the baker's rays: robust mode (watertight
// triangle tests, so rays through shared edges and vertices never slip between triangles),
// medium build quality (the SAH builder; "high" adds spatial splits that cost more to build than
// they save on one bake), and the mesh's vertex normals kept for shading the hits. Embree reads
// the scene's own position and index arrays in place (shared buffers): the high mesh is held
// once, as positions, indices and normals.
#pragma once

#include <meso/core/result.h>
#include <meso/mesh/mesh.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace meso {

// One ray: origin, unit direction, and the accepted interval [tNear, tFar] along it (mesh
// units).
struct BakeRay {
    glm::vec3 origin;
    glm::vec3 direction;
    float tNear = 0;
    float tFar = 0;
};

struct BakeHit {
    bool hit = false;
    float t = 0;              // distance along the ray
    uint32_t triangle = 0;    // high mesh triangle
    glm::vec3 barycentric{0}; // of the triangle's corners
};

// 16 rays and their hits in Embree's RTCRayHit16 layout (checked in ray_scene.cpp): the baker
// writes its rays straight into the packet that RayScene::intersect16 traces in place.
struct alignas(64) RayPacket16 {
    static constexpr int kSize = 16;
    static constexpr uint32_t kNoHit = ~0u;
    // Ray, set by the caller (time, mask, id and flags are set by intersect16).
    float originX[16], originY[16], originZ[16], tNear[16];
    float directionX[16], directionY[16], directionZ[16], time[16];
    float tFar[16]; // on return: the hit's distance where a lane hit
    uint32_t mask[16], id[16], flags[16];
    // Hit, set by intersect16: geometric normal (unnormalized), barycentrics (u, v) of corners
    // 1 and 2, the high triangle, and kNoHit in geometry where a lane missed.
    float normalX[16], normalY[16], normalZ[16], u[16], v[16];
    uint32_t triangle[16], geometry[16], instance[16];

    bool hit(int lane) const { return geometry[lane] != kNoHit; }
    BakeHit hitOf(int lane) const {
        BakeHit h;
        if (!hit(lane)) return h;
        h.hit = true;
        h.t = tFar[lane];
        h.triangle = triangle[lane];
        h.barycentric = glm::vec3(1.0f - u[lane] - v[lane], u[lane], v[lane]);
        return h;
    }
};

// Embree's two layouts of the BVH's leaves. kFast (Embree's BVH8 of Triangle4v leaves, which
// hold their triangles' vertices) peaks at about 99 bytes a triangle during its build and keeps
// 63; kCompact (RTC_SCENE_FLAG_COMPACT: BVH4 of Triangle4i leaves, which read the vertices from
// the scene's shared positions) peaks at about 40 and keeps 37, and traces rays about 1.5×
// slower. kAuto: kFast below kCompactSceneTriangles high triangles, kCompact from there, so that
// the layout (and with it every output bit) depends on the mesh alone, never on the machine.
enum class SceneLayout { kAuto, kFast, kCompact };
constexpr size_t kCompactSceneTriangles = 4'000'000;
inline bool isCompactLayout(SceneLayout layout, size_t triangles) {
    return layout == SceneLayout::kCompact ||
           (layout == SceneLayout::kAuto && triangles >= kCompactSceneTriangles);
}

struct RaySceneOptions {
    SceneLayout layout = SceneLayout::kAuto;
    // Nearest-hit queries (intersect, intersect16) pass through high triangles whose front
    // (counter-clockwise) side faces away from the ray, i.e. dot(face normal, direction) > 0:
    // the Marmoset / Substance option for floating and overlapping detail. An Embree filter
    // function in the query's context, set only when asked, so the default costs nothing.
    // Occlusion queries and intersectEveryFace see every triangle.
    bool ignoreBackfaces = false;
};

class RayScene {
public:
    // Builds the BVH. Errors: an empty mesh, NaN/infinite positions or normals, or an Embree
    // device error; `path` names the mesh in them. Normals are computed (area-weighted) when
    // the mesh has none. This form copies the positions, indices and normals of `high`.
    static Result<RayScene> build(const Mesh& high, const std::string& path,
                                  const RaySceneOptions& options = {});
    // The same, taking the mesh itself: its positions, indices and normals become the scene's
    // without a copy, and everything else it holds (UVs, tangents, colours, parts, materials)
    // is released before the BVH is built, so that the build's peak holds the high mesh once.
    static Result<RayScene> build(Mesh&& high, const std::string& path,
                                  const RaySceneOptions& options = {});
    // One scene per range of `high`'s triangles, all reading the one mesh (bake groups: the
    // high's triangles sorted by group, each group's Embree geometry a range of the shared
    // positions and indices, so no group holds a copy of its part). Range r is triangles
    // [firstTriangles[r], firstTriangles[r + 1]), the last one to the end; firstTriangles
    // ascends from 0. Each scene's triangle ids count from its range's start, its bounds are
    // those of the vertices its range uses, and its layout follows its own triangle count, so
    // it traces, shades and measures as a scene built from a mesh of the range alone would.
    // `high` must have normals (a group shades with the whole high's). Errors as build's.
    static Result<std::vector<RayScene>> buildRanges(Mesh&& high,
                                                     const std::vector<size_t>& firstTriangles,
                                                     const std::string& path,
                                                     const RaySceneOptions& options = {});

    RayScene(RayScene&&) noexcept;
    RayScene& operator=(RayScene&&) noexcept;
    ~RayScene();

    // Nearest hit in [tNear, tFar]. Thread-safe.
    BakeHit intersect(const BakeRay& ray) const;
    // Nearest hit in [tNear, tFar] on any triangle, also with ignoreBackfaces (thickness rays,
    // which leave the mesh through its back faces). Thread-safe.
    BakeHit intersectEveryFace(const BakeRay& ray) const;
    // Nearest hits of up to 16 rays at once (an Embree packet); count <= 16. Thread-safe.
    void intersect16(const BakeRay* rays, BakeHit* hits, int count) const;
    // Nearest hits of the lanes whose `valid` entry is -1 (0: inactive), in place. The caller
    // sets origin, direction, tNear and tFar of the active lanes. Thread-safe.
    void intersect16(RayPacket16& packet, const int32_t valid[16]) const;
    // True if anything lies in [tNear, tFar] (for ambient occlusion). Thread-safe.
    bool occluded(const BakeRay& ray) const;

    // The unit shading normal at a hit (interpolated vertex normals, normalized; the face
    // normal where they cancel).
    glm::vec3 shadingNormal(const BakeHit& hit) const;
    // The interpolated vertex normal at a hit, not normalized (may be zero).
    glm::vec3 interpolatedNormal(const BakeHit& hit) const {
        const uint32_t* c = cornerIndices(hit.triangle);
        const glm::vec3* n = mMesh->normals.data();
        return hit.barycentric.x * n[c[0]] + hit.barycentric.y * n[c[1]] +
               hit.barycentric.z * n[c[2]];
    }
    // The three vertex indices of a high triangle, in corner order (into mesh().positions and
    // mesh().normals). The normals are not copied per corner (that cost 36 bytes a triangle):
    // shading prefetches the index rows, then the vertices, of a whole packet's hits.
    const uint32_t* cornerIndices(uint32_t triangle) const {
        return &mMesh->indices[3 * (mFirstTriangle + size_t(triangle))];
    }
    // The scene's triangles' index rows (3 per triangle, its ids from 0), in mesh().indices.
    std::span<const uint32_t> indexRows() const {
        return {mMesh->indices.data() + 3 * mFirstTriangle, 3 * mTriangleCount};
    }
    const glm::vec3* vertexNormals() const { return mMesh->normals.data(); }
    // The unit geometric normal of a high triangle (counter-clockwise front).
    glm::vec3 faceNormal(uint32_t triangle) const;
    glm::vec3 hitPosition(const BakeHit& hit) const;

    // The scene's positions, indices and normals (for a range scene, the mesh all ranges
    // share: its triangles are indexRows()). Its positions end with one spare vertex that no
    // triangle uses (Embree's padding): use bounds(), not computeBounds(mesh()).
    const Mesh& mesh() const { return *mMesh; }
    const Bounds& bounds() const { return mBounds; }
    // Embree's scene handle (RTCScene) for code that casts rays itself (the benchmark).
    void* nativeScene() const;

private:
    RayScene() = default;
    // The Embree scene of triangles [first, first + count) of `mesh` (checked, with normals and
    // its padding vertex).
    static Result<RayScene> buildScene(std::shared_ptr<const Mesh> mesh, size_t first, size_t count,
                                       Bounds bounds, const std::string& path,
                                       const RaySceneOptions& options);
    BakeHit intersectWith(const BakeRay& ray, bool ignoreBackfaces) const;
    struct Impl;
    std::unique_ptr<Impl> mImpl;
    std::shared_ptr<const Mesh> mMesh;
    size_t mFirstTriangle = 0, mTriangleCount = 0;
    Bounds mBounds;
};

} // namespace meso
