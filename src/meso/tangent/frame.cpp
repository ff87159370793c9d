// The per-pixel tangent frame of Mikkelsen, "Simulation of Wrinkled Surfaces Revisited" (2008),
// section 4: the decoder uses the interpolated, unnormalized vertex normal and tangent, and
// B = sign · cross(N, T); the encoder (baker) must invert exactly that linear map.
#include <meso/tangent/frame.h>

#include <cmath>

namespace meso {

namespace {

glm::vec3 normalizedOr(const glm::vec3& v, const glm::vec3& fallback) {
    const float len2 = glm::dot(v, v);
    if (!(len2 > 0.0f) || !std::isfinite(len2)) return fallback;
    return v / std::sqrt(len2);
}

} // namespace

SurfaceFrame interpolateFrame(const glm::vec3 normals[3], const glm::vec4 tangents[3],
                              const glm::vec3& barycentric) {
    SurfaceFrame frame;
    frame.normal = glm::vec3(0.0f);
    frame.tangent = glm::vec3(0.0f);
    frame.bitangent = glm::vec3(0.0f);
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 t(tangents[i]);
        frame.normal += barycentric[i] * normals[i];
        frame.tangent += barycentric[i] * t;
        frame.bitangent +=
            barycentric[i] * (tangents[i].w < 0.0f ? -1.0f : 1.0f) * glm::cross(normals[i], t);
    }
    frame.sign = tangents[0].w < 0.0f ? -1.0f : 1.0f;
    return frame;
}

glm::vec3 frameBitangent(const SurfaceFrame& frame, BitangentMode mode) {
    if (mode == BitangentMode::kPerVertex) return frame.bitangent;
    return (frame.sign < 0.0f ? -1.0f : 1.0f) * glm::cross(frame.normal, frame.tangent);
}

glm::vec3 tangentToObject(const glm::vec3& normalTangentSpace, const SurfaceFrame& frame,
                          BitangentMode mode) {
    const glm::vec3 b = frameBitangent(frame, mode);
    const glm::vec3 v = normalTangentSpace.x * frame.tangent + normalTangentSpace.y * b +
                        normalTangentSpace.z * frame.normal;
    return normalizedOr(v, normalizedOr(frame.normal, glm::vec3(0.0f, 0.0f, 1.0f)));
}

glm::vec3 objectToTangent(const glm::vec3& normalObjectSpace, const SurfaceFrame& frame,
                          BitangentMode mode) {
    const glm::vec3 t = frame.tangent;
    const glm::vec3 b = frameBitangent(frame, mode);
    const glm::vec3 n = frame.normal;
    // Cramer's rule in double: the frames are close to orthonormal but not exactly, and the
    // baker round-trips millions of texels through this, so keep the inverse tight.
    const glm::dvec3 td(t), bd(b), nd(n), md(normalObjectSpace);
    const double det = glm::dot(td, glm::cross(bd, nd));
    const double scale = glm::length(td) * glm::length(bd) * glm::length(nd);
    if (std::abs(det) > 1e-12 * scale && scale > 0.0) {
        const glm::dvec3 x(glm::dot(md, glm::cross(bd, nd)) / det,
                           glm::dot(td, glm::cross(md, nd)) / det,
                           glm::dot(td, glm::cross(bd, md)) / det);
        return normalizedOr(glm::vec3(x), glm::vec3(0.0f, 0.0f, 1.0f));
    }
    // Singular frame: project onto the orthonormalized frame built from N and T.
    const glm::vec3 nn = normalizedOr(n, glm::vec3(0.0f, 0.0f, 1.0f));
    glm::vec3 tt = t - glm::dot(nn, t) * nn;
    tt = normalizedOr(tt, std::abs(nn.x) < 0.9f
                              ? glm::normalize(glm::cross(glm::vec3(0, 1, 0), nn))
                              : glm::normalize(glm::cross(glm::vec3(0, 0, 1), nn)));
    const glm::vec3 bb = (frame.sign < 0.0f ? -1.0f : 1.0f) * glm::cross(nn, tt);
    const glm::vec3 x(glm::dot(normalObjectSpace, tt), glm::dot(normalObjectSpace, bb),
                      glm::dot(normalObjectSpace, nn));
    return normalizedOr(x, glm::vec3(0.0f, 0.0f, 1.0f));
}

} // namespace meso
