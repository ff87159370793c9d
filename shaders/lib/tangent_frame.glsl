// The tangent frame as MikkTSpace decodes it (Mikkelsen 2008; src/meso/tangent/frame.h is the
// CPU twin): N and T are the interpolated vertex normal and tangent, *not* renormalized, the
// bitangent is rebuilt per pixel as B = w * cross(N, T), and a tangent-space normal n maps to
// normalize(n.x T + n.y B + n.z N).
vec3 tangentToSurface(vec3 n, vec3 normal, vec3 tangent, float sign) {
    const vec3 bitangent = sign * cross(normal, tangent);
    return normalize(n.x * tangent + n.y * bitangent + n.z * normal);
}
