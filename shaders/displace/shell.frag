#version 450 core
// Marches inside the prism in texture space from the entry point on its boundary: a linear
// search through the layer from the entry depth, then a binary search (relief), testing after
// each step whether the ray has left the prism (its uv outside the triangle's uvs). A ray that
// leaves before it hits is discarded, so the silhouette is the height field's own.
// Rays that rise inside the prism (entering a side face going up) are discarded: they can only
// meet surface points higher than their entry, which the neighbouring prism or the cap covers
// except in the last prism before a silhouette.
#include "displace/lib/surface.glsl"

in vec3 gPositionObject;
in vec3 gLayer;
flat in mat3 gObjectToLayer;
flat in vec2 gUv0;
flat in vec2 gUv1;
flat in vec2 gUv2;
flat in vec3 gFaceNormal;

bool insideTriangle(vec2 uv) {
    vec2 a = gUv1 - gUv0, b = gUv2 - gUv0, p = uv - gUv0;
    float det = a.x * b.y - a.y * b.x;
    float s = (p.x * b.y - p.y * b.x) / det, t = (a.x * p.y - a.y * p.x) / det;
    const float eps = 1e-4;
    return s >= -eps && t >= -eps && s + t <= 1.0 + eps;
}

void main() {
    vec3 dirObject = normalize(gPositionObject - eyeObject());
    vec3 d = gObjectToLayer * dirObject; // uv and depth per unit length
    if (d.z <= 1e-6) discard;
    vec2 size = layerSize();
    LayerRay ray;
    // The ray at depth z: entry + (z - entryDepth) · slope; shifted so rayAt() applies.
    ray.slope = vec2(d.x, -d.y) * size / d.z;
    ray.entry = gLayer.xy - gLayer.z * ray.slope;
    ray.cosTheta = clamp(dot(-dirObject, gFaceNormal), 0.0, 1.0);
    LayerGradients g = LayerGradients(vec2(0.0), vec2(0.0)); // base level, as the marches

    int steps = adaptiveStepCount(ray.cosTheta, minSteps(), maxSteps());
    float entryDepth = clamp(gLayer.z, 0.0, 1.0);
    float layer = (1.0 - entryDepth) / float(steps);
    float above = entryDepth, below = entryDepth;
    bool found = entryDepth >= layerDepth(gLayer.xy, g);
    for (int i = 1; i <= steps && !found; ++i) {
        float depth = i == steps ? 1.0 : entryDepth + float(i) * layer;
        vec2 p = rayAt(ray, depth);
        if (!insideTriangle(texelToUv(p))) discard;
        above = below;
        below = depth;
        found = depth >= layerDepth(p, g);
    }
    if (!found) discard;
    for (int i = 0; i < binarySteps() && below > above; ++i) {
        float middle = 0.5 * (above + below);
        if (middle >= layerDepth(rayAt(ray, middle), g)) below = middle;
        else above = middle;
    }
    float depth = 0.5 * (above + below);
    vec3 hit = vec3(rayAt(ray, depth), depth);
    vec3 pointObject = gPositionObject + dirObject * ((depth - gLayer.z) / d.z);
    vec3 l = normalize(frame.lightObject.xyz - pointObject);
    vec3 lightLayer = gObjectToLayer * (-l);
    vec2 towardLightSlope = -vec2(lightLayer.x, -lightLayer.y) * size / max(lightLayer.z, 1e-6);
    mat3 toObject = inverse(gObjectToLayer);
    float meshUnitsPerTexel =
        0.5 * (length(toObject[0]) / size.x + length(toObject[1]) / size.y);
    shadeSurfacePoint(hit, pointObject, toObject[0], toObject[1], gFaceNormal,
                      heightScale() / meshUnitsPerTexel, lightLayer.z > 0.0, towardLightSlope, g);
    gl_FragDepth = correctDepth() ? windowDepth(pointObject) : gl_FragCoord.z;
}
