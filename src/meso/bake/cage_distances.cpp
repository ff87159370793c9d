// Closest points through Embree 3's point queries (rtcPointQuery, a BVH traversal that shrinks
// its search radius as closer triangles are found); the closest point of a triangle follows
// Ericson, "Real-Time Collision Detection", 2005, §5.1.5. The sample points use the R2 sequence
// (the plastic number's powers, Roberts 2018) for barycentrics and an even stride in area.
#include <meso/bake/cage_distances.h>

#include <meso/core/parallel.h>

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace meso {

namespace {

// Closest point of triangle abc to p, as barycentrics (Ericson §5.1.5).
glm::vec3 closestBarycentric(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                             const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const float v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const float w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const float denominator = 1.0f / (va + vb + vc);
    const float v = vb * denominator, w = vc * denominator;
    return {1 - v - w, v, w};
}

struct LowPart {
    const Mesh* mesh;
    std::vector<uint32_t> triangles; // the flagged triangles, in scene order
};

struct Query {
    const LowPart* part;
    glm::vec3 point;
    float best2 = std::numeric_limits<float>::max();
    uint32_t triangle = 0; // index into part->triangles
    glm::vec3 barycentric{1, 0, 0};
};

bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
    Query& q = *static_cast<Query*>(args->userPtr);
    const Mesh& m = *q.part->mesh;
    const uint32_t* i = &m.indices[3 * size_t(q.part->triangles[args->primID])];
    const glm::vec3 &a = m.positions[i[0]], &b = m.positions[i[1]], &c = m.positions[i[2]];
    const glm::vec3 w = closestBarycentric(q.point, a, b, c);
    const glm::vec3 d = q.point - (w.x * a + w.y * b + w.z * c);
    const float d2 = glm::dot(d, d);
    // Ties go to the lower triangle, so the answer does not depend on the traversal order.
    if (d2 < q.best2 || (d2 == q.best2 && args->primID < q.triangle)) {
        q.best2 = d2, q.triangle = args->primID, q.barycentric = w;
        args->query->radius = std::sqrt(d2);
        return true;
    }
    return false;
}

// The R2 sequence's i-th point, folded into the triangle.
glm::vec3 samplePoint(size_t i) {
    const double g = 1.32471795724474602596; // the plastic number
    float u = float(std::fmod(0.5 + double(i) / g, 1.0));
    float v = float(std::fmod(0.5 + double(i) / (g * g), 1.0));
    if (u + v > 1) u = 1 - u, v = 1 - v;
    return {1 - u - v, u, v};
}

// The value at quantile q of sorted values (nearest rank).
float quantileOf(const std::vector<float>& sorted, double q) {
    if (sorted.empty()) return 0;
    const size_t rank = size_t(std::ceil(q * double(sorted.size())));
    return sorted[std::min(sorted.size() - 1, rank > 0 ? rank - 1 : 0)];
}

} // namespace

CageDistances measureCageDistances(const Mesh& low, std::span<const uint8_t> lowTriangles,
                                   const Mesh& high, const CageDistanceOptions& options) {
    return measureCageDistances(low, lowTriangles, high, high.indices, options);
}

CageDistances measureCageDistances(const Mesh& low, std::span<const uint8_t> lowTriangles,
                                   const Mesh& high, std::span<const uint32_t> highRows,
                                   const CageDistanceOptions& options) {
    const size_t highTriangles = highRows.size() / 3;
    LowPart part{&low, {}};
    Bounds bounds;
    for (size_t t = 0; t < low.triangleCount(); ++t)
        if (lowTriangles.empty() || lowTriangles[t]) {
            part.triangles.push_back(uint32_t(t));
            for (int k = 0; k < 3; ++k) {
                const glm::vec3& p = low.positions[low.indices[3 * t + size_t(k)]];
                bounds.min = glm::min(bounds.min, p), bounds.max = glm::max(bounds.max, p);
            }
        }
    CageDistances result;
    const float diagonal = part.triangles.empty() ? 0.0f : glm::length(bounds.extent());
    const float margin = options.marginShare * diagonal;
    result.frontMeshUnits = result.backMeshUnits = margin;
    if (part.triangles.empty() || highTriangles == 0 || options.samples <= 0) return result;

    // The flagged low triangles as an Embree scene (a copy of their corners, 16-byte padded).
    RTCDevice device = rtcNewDevice(nullptr);
    RTCScene scene = rtcNewScene(device);
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), 3 * part.triangles.size()));
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), part.triangles.size()));
    for (size_t t = 0; t < part.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p =
                low.positions[low.indices[3 * size_t(part.triangles[t]) + size_t(k)]];
            const size_t corner = 3 * t + size_t(k);
            vertices[3 * corner] = p.x, vertices[3 * corner + 1] = p.y,
                         vertices[3 * corner + 2] = p.z;
            indices[corner] = uint32_t(corner);
        }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene);

    // Points spread evenly over the high surface's area.
    std::vector<double> cumulative(highTriangles);
    double area = 0;
    for (size_t t = 0; t < highTriangles; ++t) {
        const uint32_t* i = &highRows[3 * t];
        area += 0.5 * double(glm::length(glm::cross(high.positions[i[1]] - high.positions[i[0]],
                                                    high.positions[i[2]] - high.positions[i[0]])));
        cumulative[t] = area;
    }
    const size_t count = size_t(options.samples);
    std::vector<float> depths(count, 0.0f);
    std::vector<uint8_t> valid(count, 0);
    parallelFor(count, 256, [&](size_t begin, size_t end) {
        for (size_t s = begin; s < end; ++s) {
            const double at = (double(s) + 0.5) / double(count) * area;
            const size_t t =
                std::min<size_t>(highTriangles - 1,
                                 size_t(std::upper_bound(cumulative.begin(), cumulative.end(), at) -
                                        cumulative.begin()));
            const uint32_t* i = &highRows[3 * t];
            const glm::vec3 w = samplePoint(s);
            Query q{&part, w.x * high.positions[i[0]] + w.y * high.positions[i[1]] +
                               w.z * high.positions[i[2]]};
            if (!std::isfinite(q.point.x + q.point.y + q.point.z)) continue;
            RTCPointQuery query;
            query.x = q.point.x, query.y = q.point.y, query.z = q.point.z;
            query.time = 0;
            query.radius = std::numeric_limits<float>::infinity();
            RTCPointQueryContext context;
            rtcInitPointQueryContext(&context);
            rtcPointQuery(scene, &query, &context, closestPointCallback, &q);
            if (q.best2 == std::numeric_limits<float>::max()) continue;
            // Signed by the low's interpolated normal at the closest point (its face normal
            // where the mesh has no normals or they cancel).
            const uint32_t* c = &low.indices[3 * size_t(part.triangles[q.triangle])];
            const glm::vec3 &a = low.positions[c[0]], &b = low.positions[c[1]],
                            &d = low.positions[c[2]];
            glm::vec3 normal = glm::cross(b - a, d - a);
            if (low.hasNormals()) {
                const glm::vec3 n = q.barycentric.x * low.normals[c[0]] +
                                    q.barycentric.y * low.normals[c[1]] +
                                    q.barycentric.z * low.normals[c[2]];
                if (glm::dot(n, n) > 0) normal = n;
            }
            const glm::vec3 offset =
                q.point - (q.barycentric.x * a + q.barycentric.y * b + q.barycentric.z * d);
            const float distance = std::sqrt(q.best2);
            depths[s] = glm::dot(offset, normal) >= 0 ? distance : -distance;
            valid[s] = 1;
        }
    });
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);

    std::vector<float> sorted;
    for (size_t s = 0; s < count; ++s)
        if (valid[s]) sorted.push_back(depths[s]);
    std::sort(sorted.begin(), sorted.end());
    result.samples = sorted.size();
    if (sorted.empty()) return result;
    result.outsideQuantileMeshUnits = std::max(0.0f, quantileOf(sorted, options.quantile));
    result.insideQuantileMeshUnits = std::max(0.0f, -quantileOf(sorted, 1.0 - options.quantile));
    const float cap = options.capShare * diagonal;
    const auto reach = [&](float quantile) {
        const float r = quantile * options.marginScale + margin;
        if (r > cap) result.capped = true;
        return std::min(r, std::max(cap, margin));
    };
    result.frontMeshUnits = reach(result.outsideQuantileMeshUnits);
    result.backMeshUnits = reach(result.insideQuantileMeshUnits);
    return result;
}

} // namespace meso
