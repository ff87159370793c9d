// Embree 3 scene for baking (Wald et al., "Embree: A Kernel Framework for Efficient CPU Ray
// Tracing", SIGGRAPH 2014). RTC_SCENE_FLAG_ROBUST selects the watertight triangle test
// (Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2013).
#include <meso/bake/ray_scene.h>

#include <meso/core/check.h>
#include <meso/core/parallel.h>

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace meso {

namespace {

// What the back-face filter reads: the mesh and where the scene's triangles start in it.
struct BackfaceData {
    const Mesh* mesh = nullptr;
    size_t firstTriangle = 0;
};

} // namespace

struct RayScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    bool ignoreBackfaces = false; // nearest-hit queries filter back faces (context filter)
    BackfaceData backfaces;
    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

// Rejects a candidate hit on a triangle seen from behind (RaySceneOptions::ignoreBackfaces).
// The face normal comes from the mesh itself, so the rule does not depend on Embree's own
// winding convention for Ng.
void rejectBackfaces(const RTCFilterFunctionNArguments* args) {
    const BackfaceData& data = *static_cast<const BackfaceData*>(args->geometryUserPtr);
    const Mesh& mesh = *data.mesh;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const uint32_t* c =
            &mesh.indices[3 * (data.firstTriangle + size_t(RTCHitN_primID(args->hit, args->N, i)))];
        const glm::vec3 n = glm::cross(mesh.positions[c[1]] - mesh.positions[c[0]],
                                       mesh.positions[c[2]] - mesh.positions[c[0]]);
        const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i),
                          RTCRayN_dir_y(args->ray, args->N, i),
                          RTCRayN_dir_z(args->ray, args->N, i));
        if (glm::dot(n, d) > 0) args->valid[i] = 0;
    }
}

} // namespace

RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;
RayScene::~RayScene() = default;

Result<RayScene> RayScene::build(const Mesh& high, const std::string& path,
                                 const RaySceneOptions& options) {
    Mesh copy;
    copy.positions = high.positions;
    copy.indices = high.indices;
    copy.normals = high.normals;
    return build(std::move(copy), path, options);
}

Result<RayScene> RayScene::build(Mesh&& high, const std::string& path,
                                 const RaySceneOptions& options) {
    if (high.triangleCount() == 0) return inputError(path, "the high mesh has no triangles");
    if (const size_t i = firstNonFinite(high.positions); i < high.positions.size())
        return inputError(path, "the high mesh has a NaN or infinite position",
                          "vertex " + std::to_string(i));
    if (const size_t i = firstNonFinite(high.normals); i < high.normals.size())
        return inputError(path, "the high mesh has a NaN or infinite normal",
                          "vertex " + std::to_string(i));
    if (firstIndexOutOfRange(high.indices, high.positions.size()) < high.indices.size())
        return inputError(path, "the high mesh has an index out of range");

    auto mesh = std::make_shared<Mesh>();
    mesh->positions = std::move(high.positions);
    mesh->indices = std::move(high.indices);
    mesh->normals = high.hasNormals() ? std::move(high.normals) : computeVertexNormals(*mesh);
    high = Mesh(); // what the scene does not read goes now, before the BVH's peak
    const Bounds bounds = computeBounds(*mesh);
    // Embree may read 16 bytes at the last vertex, so the positions carry one spare vertex past
    // the count given to Embree (a reader's array may have to move once for it, before the
    // BVH's peak).
    mesh->positions.push_back(glm::vec3(0.0f));
    const size_t triangles = mesh->triangleCount();
    return buildScene(std::move(mesh), 0, triangles, bounds, path, options);
}

Result<std::vector<RayScene>> RayScene::buildRanges(Mesh&& high,
                                                    const std::vector<size_t>& firstTriangles,
                                                    const std::string& path,
                                                    const RaySceneOptions& options) {
    MESO_CHECK(high.hasNormals() && !firstTriangles.empty() && firstTriangles[0] == 0 &&
                   std::is_sorted(firstTriangles.begin(), firstTriangles.end()) &&
                   firstTriangles.back() <= high.triangleCount(),
               "ranges ascend from 0 over a mesh with normals");
    if (high.triangleCount() == 0) return inputError(path, "the high mesh has no triangles");
    if (const size_t i = firstNonFinite(high.positions); i < high.positions.size())
        return inputError(path, "the high mesh has a NaN or infinite position",
                          "vertex " + std::to_string(i));
    if (const size_t i = firstNonFinite(high.normals); i < high.normals.size())
        return inputError(path, "the high mesh has a NaN or infinite normal",
                          "vertex " + std::to_string(i));
    if (firstIndexOutOfRange(high.indices, high.positions.size()) < high.indices.size())
        return inputError(path, "the high mesh has an index out of range");
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = std::move(high.positions);
    mesh->indices = std::move(high.indices);
    mesh->normals = std::move(high.normals);
    high = Mesh();
    mesh->positions.push_back(glm::vec3(0.0f)); // Embree's padding, once for every range
    std::vector<RayScene> scenes;
    for (size_t r = 0; r < firstTriangles.size(); ++r) {
        const size_t first = firstTriangles[r];
        const size_t end =
            r + 1 < firstTriangles.size() ? firstTriangles[r + 1] : mesh->triangleCount();
        if (end == first) return inputError(path, "the high mesh has no triangles");
        // The bounds of the vertices the range uses (a mesh of the range alone holds only
        // those), per fixed chunk.
        constexpr size_t kChunk = size_t(1) << 16;
        std::vector<Bounds> chunks(chunkCount(end - first, kChunk));
        parallelFor(end - first, kChunk, [&](size_t begin, size_t stop) {
            Bounds b;
            for (size_t c = 3 * (first + begin); c < 3 * (first + stop); ++c) {
                b.min = glm::min(b.min, mesh->positions[mesh->indices[c]]);
                b.max = glm::max(b.max, mesh->positions[mesh->indices[c]]);
            }
            chunks[begin / kChunk] = b;
        });
        Bounds bounds;
        for (const Bounds& b : chunks)
            bounds.min = glm::min(bounds.min, b.min), bounds.max = glm::max(bounds.max, b.max);
        Result<RayScene> scene = buildScene(mesh, first, end - first, bounds, path, options);
        if (!scene) return scene.error();
        scenes.push_back(std::move(*scene));
    }
    return scenes;
}

Result<RayScene> RayScene::buildScene(std::shared_ptr<const Mesh> mesh, size_t first, size_t count,
                                      Bounds bounds, const std::string& path,
                                      const RaySceneOptions& options) {
    RayScene scene;
    scene.mBounds = bounds;
    scene.mMesh = mesh;
    scene.mFirstTriangle = first;
    scene.mTriangleCount = count;
    scene.mImpl = std::make_unique<Impl>();
    Impl& impl = *scene.mImpl;
    impl.backfaces = BackfaceData{mesh.get(), first};
    impl.device = rtcNewDevice(nullptr);
    if (!impl.device) return inputError(path, "embree could not create a device");
    impl.scene = rtcNewScene(impl.device);
    // The back-face rule is a context filter, so that queries that need every face (thickness
    // rays leave through back faces) can leave it out.
    impl.ignoreBackfaces = options.ignoreBackfaces;
    int flags = RTC_SCENE_FLAG_ROBUST;
    if (options.ignoreBackfaces) flags |= RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION;
    if (isCompactLayout(options.layout, count)) flags |= RTC_SCENE_FLAG_COMPACT;
    rtcSetSceneFlags(impl.scene, RTCSceneFlags(flags));
    rtcSetSceneBuildQuality(impl.scene, RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry geometry = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Shared buffers: Embree reads the mesh's own arrays (the positions end with the spare
    // vertex Embree may read past the last one); a range is an offset into the index rows.
    const size_t vertexCount = mesh->positions.size() - 1;
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               mesh->positions.data(), 0, sizeof(glm::vec3), vertexCount);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh->indices.data(), 3 * sizeof(uint32_t) * first,
                               3 * sizeof(uint32_t), count);
    rtcSetGeometryUserData(geometry, &impl.backfaces);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl.scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(impl.scene);
    if (rtcGetDeviceError(impl.device) != RTC_ERROR_NONE)
        return inputError(path, "embree could not build the ray tracing scene");
    return scene;
}

void* RayScene::nativeScene() const { return mImpl->scene; }

namespace {

void toEmbree(const BakeRay& ray, RTCRay& out) {
    out.org_x = ray.origin.x, out.org_y = ray.origin.y, out.org_z = ray.origin.z;
    out.dir_x = ray.direction.x, out.dir_y = ray.direction.y, out.dir_z = ray.direction.z;
    out.tnear = ray.tNear;
    out.tfar = ray.tFar;
    out.time = 0;
    out.mask = 0xFFFFFFFFu;
    out.id = 0;
    out.flags = 0;
}

} // namespace

BakeHit RayScene::intersect(const BakeRay& ray) const {
    return intersectWith(ray, mImpl->ignoreBackfaces);
}

BakeHit RayScene::intersectEveryFace(const BakeRay& ray) const { return intersectWith(ray, false); }

BakeHit RayScene::intersectWith(const BakeRay& ray, bool ignoreBackfaces) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    if (ignoreBackfaces) context.filter = rejectBackfaces;
    RTCRayHit rayHit;
    toEmbree(ray, rayHit.ray);
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(mImpl->scene, &context, &rayHit);
    BakeHit hit;
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.hit = true;
    hit.t = rayHit.ray.tfar;
    hit.triangle = rayHit.hit.primID;
    hit.barycentric = glm::vec3(1.0f - rayHit.hit.u - rayHit.hit.v, rayHit.hit.u, rayHit.hit.v);
    return hit;
}

void RayScene::intersect16(const BakeRay* rays, BakeHit* hits, int count) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    if (mImpl->ignoreBackfaces) context.filter = rejectBackfaces;
    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
        const BakeRay& ray = rays[i < count ? i : 0];
        valid[i] = i < count ? -1 : 0;
        packet.ray.org_x[i] = ray.origin.x, packet.ray.org_y[i] = ray.origin.y;
        packet.ray.org_z[i] = ray.origin.z;
        packet.ray.dir_x[i] = ray.direction.x, packet.ray.dir_y[i] = ray.direction.y;
        packet.ray.dir_z[i] = ray.direction.z;
        packet.ray.tnear[i] = ray.tNear;
        packet.ray.tfar[i] = ray.tFar;
        packet.ray.time[i] = 0;
        packet.ray.mask[i] = 0xFFFFFFFFu;
        packet.ray.id[i] = unsigned(i);
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, mImpl->scene, &context, &packet);
    for (int i = 0; i < count; ++i) {
        BakeHit& hit = hits[i];
        hit = BakeHit();
        if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        hit.hit = true;
        hit.t = packet.ray.tfar[i];
        hit.triangle = packet.hit.primID[i];
        hit.barycentric =
            glm::vec3(1.0f - packet.hit.u[i] - packet.hit.v[i], packet.hit.u[i], packet.hit.v[i]);
    }
}

// RayPacket16 is traced as an RTCRayHit16 in place.
static_assert(sizeof(RayPacket16) == sizeof(RTCRayHit16) && alignof(RayPacket16) >= 64);
static_assert(offsetof(RayPacket16, tFar) == offsetof(RTCRayHit16, ray.tfar));
static_assert(offsetof(RayPacket16, flags) == offsetof(RTCRayHit16, ray.flags));
static_assert(offsetof(RayPacket16, normalX) == offsetof(RTCRayHit16, hit.Ng_x));
static_assert(offsetof(RayPacket16, u) == offsetof(RTCRayHit16, hit.u));
static_assert(offsetof(RayPacket16, triangle) == offsetof(RTCRayHit16, hit.primID));
static_assert(offsetof(RayPacket16, geometry) == offsetof(RTCRayHit16, hit.geomID));
static_assert(offsetof(RayPacket16, instance) == offsetof(RTCRayHit16, hit.instID));
static_assert(RayPacket16::kNoHit == RTC_INVALID_GEOMETRY_ID);

void RayScene::intersect16(RayPacket16& packet, const int32_t valid[16]) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    if (mImpl->ignoreBackfaces) context.filter = rejectBackfaces;
    for (int i = 0; i < 16; ++i) {
        packet.time[i] = 0;
        packet.mask[i] = 0xFFFFFFFFu;
        packet.id[i] = unsigned(i);
        packet.flags[i] = 0;
        packet.geometry[i] = RTC_INVALID_GEOMETRY_ID;
        packet.instance[i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, mImpl->scene, &context, reinterpret_cast<RTCRayHit16*>(&packet));
}

bool RayScene::occluded(const BakeRay& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    toEmbree(ray, r);
    rtcOccluded1(mImpl->scene, &context, &r);
    return r.tfar < 0; // Embree sets tfar to -inf on a hit
}

glm::vec3 RayScene::shadingNormal(const BakeHit& hit) const {
    const glm::vec3 n = interpolatedNormal(hit);
    const float length = glm::length(n);
    return length > 0 ? n / length : faceNormal(hit.triangle);
}

glm::vec3 RayScene::faceNormal(uint32_t triangle) const {
    const Mesh& m = *mMesh;
    const uint32_t* i = cornerIndices(triangle);
    const glm::vec3 n =
        glm::cross(m.positions[i[1]] - m.positions[i[0]], m.positions[i[2]] - m.positions[i[0]]);
    const float length = glm::length(n);
    return length > 0 ? n / length : glm::vec3(0, 0, 1);
}

glm::vec3 RayScene::hitPosition(const BakeHit& hit) const {
    const Mesh& m = *mMesh;
    const uint32_t* i = cornerIndices(hit.triangle);
    return hit.barycentric.x * m.positions[i[0]] + hit.barycentric.y * m.positions[i[1]] +
           hit.barycentric.z * m.positions[i[2]];
}

} // namespace meso
