// The vertex stage shared by the per-pixel techniques that work in world space: position,
// normal and tangent to world space (model = identity in meso's scenes, but the matrices are
// applied anyway), handedness and UV passed on unnormalized, as MikkTSpace requires.
#include "lib/common.glsl"
#include "lib/attributes.glsl"

out vec3 vPositionWorld;
out vec3 vNormalWorld;  // interpolated, not renormalized
out vec3 vTangentWorld; // interpolated, not renormalized
out float vSign;        // handedness w
out vec2 vUv;

void main() {
    const vec4 positionWorld = frame.model * vec4(aPosition, 1.0);
    vPositionWorld = positionWorld.xyz;
    vNormalWorld = mat3(frame.normalModel) * aNormal;
    vTangentWorld = mat3(frame.model) * aTangent.xyz;
    vSign = aTangent.w < 0.0 ? -1.0 : 1.0;
    vUv = aUv;
    gl_Position = frame.projection * frame.view * positionWorld;
}
