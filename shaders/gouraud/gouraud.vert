#version 450 core
// gouraud, vertex stage (Gouraud 1971): the whole lighting model per vertex in camera space;
// the rasterizer interpolates the resulting light, so a highlight that falls inside a large
// triangle, away from its vertices, is lost.
#include "lib/lighting.glsl"
#include "lib/maps.glsl"
#include "lib/attributes.glsl"

out vec3 vDiffuseLight; // ambient + light x att x max(N.L, 0), multiplied by albedo per pixel
out vec3 vSpecularLight; // light x att x specular lobe x specular colour
out vec2 vUv;

void main() {
    const vec4 positionCamera = frame.modelView * vec4(aPosition, 1.0);
    const vec3 n = normalize(mat3(frame.normalModelView) * aNormal);
    const vec3 toLight = (frame.view * frame.lightWorld).xyz - positionCamera.xyz;
    const float distance = length(toLight);
    const vec3 l = toLight / distance;
    const vec3 v = normalize(-positionCamera.xyz);
    const vec2 terms = lightingTerms(n, l, v, glossLodAt(aUv, 0.0));
    const vec3 light = frame.lightColor.rgb * lightAttenuation(distance);
    vDiffuseLight = vec3(material.ambient) + light * terms.x;
    vSpecularLight = light * terms.y * material.specular.rgb;
    vUv = aUv;
    gl_Position = frame.projection * positionCamera;
}
