// Inverse-displacement marches, step for step the CPU reference in
// src/meso/displace/height_march.cpp (see its header for the papers):
// parallax with offset limiting (Kaneko 2001, Welsh 2004), steep (McGuire 2005), parallax
// occlusion (Tatarchuk 2006), relief (Policarpo et al. 2005) and the exact maximum-mipmap march
// (Tevs, Ihrke & Seidel 2008). Each returns the hit as vec3(texel.xy, depth).

#ifndef MESO_DISPLACE_MARCH_GLSL
#define MESO_DISPLACE_MARCH_GLSL

#include "displace/lib/layer.glsl"

vec3 marchParallax(LayerRay ray, LayerGradients g) {
    float depth = layerDepth(ray.entry, g);
    // Offset limiting: slope · depth · cos θ never exceeds the layer depth sideways.
    return vec3(ray.entry + depth * ray.cosTheta * ray.slope, depth);
}

// The linear search: x = depth before, y = surface before, z = depth after, w = surface after.
vec4 linearSearch(LayerRay ray, int steps, LayerGradients g) {
    float layer = 1.0 / float(steps);
    float depth = 0.0;
    float surface = layerDepth(ray.entry, g);
    vec2 before = vec2(depth, surface);
    for (int i = 1; i <= steps && depth < surface; ++i) {
        before = vec2(depth, surface);
        depth = i == steps ? 1.0 : float(i) * layer;
        surface = layerDepth(rayAt(ray, depth), g);
    }
    return vec4(before, depth, surface);
}

vec3 marchSteep(LayerRay ray, int steps, LayerGradients g) {
    vec4 s = linearSearch(ray, steps, g);
    return vec3(rayAt(ray, s.z), s.z);
}

vec3 marchPom(LayerRay ray, int steps, LayerGradients g) {
    vec4 s = linearSearch(ray, steps, g);
    if (s.z == s.x) return vec3(rayAt(ray, s.z), s.z);
    float before = s.y - s.x; // > 0, above the surface
    float after = s.w - s.z;  // <= 0, at or below it
    float weight = after / (after - before);
    float depth = s.x * weight + s.z * (1.0 - weight);
    return vec3(rayAt(ray, depth), depth);
}

vec3 marchRelief(LayerRay ray, int steps, int binarySteps, LayerGradients g) {
    vec4 s = linearSearch(ray, steps, g);
    float above = s.x, below = s.z;
    if (above == below) return vec3(rayAt(ray, below), below);
    for (int i = 0; i < binarySteps; ++i) {
        float middle = 0.5 * (above + below);
        if (middle >= layerDepth(rayAt(ray, middle), g)) below = middle;
        else above = middle;
    }
    float depth = 0.5 * (above + below);
    return vec3(rayAt(ray, depth), depth);
}

// The four corner heights of cell (i, j) (texel centres (i, j) .. (i + 1, j + 1)), in the
// order h00, h10, h01, h11, with one textureGather at the corner they share. Gather returns
// (i0, j1), (i1, j1), (i1, j0), (i0, j0) in GL's t-up texel order, and t-up row j1 is our row j.
vec4 cellCorners(ivec2 cell) {
    MESO_COUNT_FETCH();
    vec4 g = textureGather(uHeightMap, texelToUv(vec2(cell) + 1.0), 0);
    return vec4(g.x, g.y, g.w, g.z);
}

// First depth in [d0, d1] where the ray meets the bilinear patch, or -1 (see intersectCell in
// height_march.cpp: g(d) = d - 1 + h(d) is quadratic along the ray).
float intersectCell(LayerRay ray, ivec2 cell, vec4 h, float d0, float d1) {
    float A = h.x, B = h.y - h.x, C = h.z - h.x, E = h.w - h.y - h.z + h.x;
    float a = ray.entry.x - (float(cell.x) + 0.5), b = ray.entry.y - (float(cell.y) + 0.5);
    float sx = ray.slope.x, sy = ray.slope.y;
    float q2 = E * sx * sy;
    float q1 = 1.0 + B * sx + C * sy + E * (a * sy + b * sx);
    float q0 = -1.0 + A + B * a + C * b + E * a * b;
    if ((q2 * d0 + q1) * d0 + q0 >= 0.0) return d0;
    float best = -1.0;
    if (abs(q2) < 1e-8) {
        if (q1 != 0.0) {
            float r = -q0 / q1;
            if (r > d0 && r <= d1 + 1e-6) best = r;
        }
    } else {
        float disc = q1 * q1 - 4.0 * q2 * q0;
        if (disc >= 0.0) {
            float q = -0.5 * (q1 + (q1 >= 0.0 ? sqrt(disc) : -sqrt(disc)));
            float r0 = q != 0.0 ? q0 / q : -1.0, r1 = q / q2;
            if (r0 > d0 && r0 <= d1 + 1e-6) best = r0;
            if (r1 > d0 && r1 <= d1 + 1e-6 && (best < 0.0 || r1 < best)) best = r1;
        }
    }
    return best < 0.0 ? -1.0 : min(best, d1);
}

float exitDepth(float position, float slope, float lo, float hi, float depth) {
    if (slope > 0.0) return depth + (hi - position) / slope;
    if (slope < 0.0) return depth + (lo - position) / slope;
    return 1e30;
}

int cellIndex(float c, float slope) {
    return int(floor(c + (slope > 0.0 ? 1e-3 : slope < 0.0 ? -1e-3 : 0.0)));
}

// The exact hierarchical march over uMaxMip (repeat wrapping, any size; level k of the texture
// holds, at texel (i, j) in image rows, the max over the cells of node (i, j): 2^k × 2^k cells,
// fewer at the far edges of a non-power-of-two map, where a node is clipped to the map).
// Starts at the level whose nodes span a quarter of the ray's sideways travel (any start is
// exact); a ray that reaches below a node's maximum descends two levels at once; at level 0
// one gather gives the cell's maximum and its patch; after passing a node it climbs one level
// only if it left the parent node.
ivec2 tileLow(ivec2 cell, ivec2 size) { return ivec2(floor(vec2(cell) / vec2(size))) * size; }

ivec2 nodeLow(ivec2 cell, int level, ivec2 size) {
    ivec2 tile = tileLow(cell, size);
    return tile + (((cell - tile) >> level) << level);
}

vec3 marchMaxMip(LayerRay ray, int maxIterations) {
    ivec2 size = textureSize(uHeightMap, 0);
    int top = textureQueryLevels(uMaxMip) - 1;
    float travel = max(abs(ray.slope.x), abs(ray.slope.y));
    int level = min(top, int(ceil(log2(0.25 * travel + 1.0))));
    float depth = 0.0;
    for (int iteration = 0; iteration < maxIterations && depth < 1.0; ++iteration) {
        vec2 c = rayAt(ray, depth) - 0.5;
        ivec2 cell = ivec2(cellIndex(c.x, ray.slope.x), cellIndex(c.y, ray.slope.y));
        ivec2 tile = tileLow(cell, size);
        vec2 lo = vec2(nodeLow(cell, level, size));
        vec2 hi = min(lo + float(1 << level), vec2(tile + size));
        float exitD = min(min(exitDepth(c.x, ray.slope.x, lo.x, hi.x, depth),
                              exitDepth(c.y, ray.slope.y, lo.y, hi.y, depth)),
                          1.0);
        if (level == 0) {
            vec4 corners = cellCorners(cell);
            float nodeTop = 1.0 - max(max(corners.x, corners.y), max(corners.z, corners.w));
            if (nodeTop < exitD) {
                float hit = intersectCell(ray, cell, corners, max(depth, nodeTop), exitD);
                if (hit >= 0.0) return vec3(rayAt(ray, hit), hit);
            }
        } else {
            MESO_COUNT_FETCH();
            // (textureSize with a per-pixel level is not used: llvmpipe returned wrong sizes
            // for it, and the march went wrong.)
            float nodeTop = 1.0 - texelFetch(uMaxMip, (cell - tile) >> level, level).r;
            if (nodeTop < exitD) {
                depth = max(depth, nodeTop);
                level = max(0, level - 2); // two levels down at once (height_march.cpp says why)
                continue;
            }
        }
        // A step past the boundary that float rounding cannot undo (a ray already below the
        // surface there is caught at the next cell's entry, so nothing is skipped over).
        float next = max(exitD, depth) + 1e-5;
        if (level < top) {
            vec2 cn = rayAt(ray, next) - 0.5;
            ivec2 nextCell = ivec2(cellIndex(cn.x, ray.slope.x), cellIndex(cn.y, ray.slope.y));
            if (nodeLow(nextCell, level + 1, size) != nodeLow(cell, level + 1, size)) ++level;
        }
        depth = next;
    }
    depth = min(depth, 1.0);
    return vec3(rayAt(ray, depth), depth);
}

#endif
