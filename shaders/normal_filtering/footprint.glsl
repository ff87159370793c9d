// A pixel's footprint in a texture and the taps that cover it, as a GPU's 16x anisotropic
// filter takes them: up to kMaxProbes trilinear probes spaced along the footprint's major axis,
// each at the level of detail of the minor axis (or of major / probes where the footprint is
// longer than that). Every normal-filtering technique and texture-space's draw pass sample
// through these functions, so the techniques differ only in what the texels store and how it
// is shaded. The caller takes dFdx / dFdy outside any loop and passes them in.
// lodBias is the "lod-bias" parameter these techniques share: 0 is OpenGL's level selection.

const int kMaxProbes = 16;

struct Footprint {
    vec2 first;  // UV of the first probe
    vec2 step;   // UV from one probe to the next, along the major axis
    int probes;  // 1 .. kMaxProbes
    float lod;   // level of detail of every probe, biased, not clamped
};

// dx, dy: derivatives of the UV over one pixel; size: the texture's level-0 size in texels;
// lodBias: levels added to the level of detail.
Footprint footprintOf(vec2 uv, vec2 dx, vec2 dy, vec2 size, float lodBias) {
    const float lx = length(dx * size), ly = length(dy * size);
    const float longer = max(max(lx, ly), 1e-6), shorter = max(min(lx, ly), 1e-6);
    Footprint f;
    f.probes = clamp(int(ceil(longer / shorter - 1e-3)), 1, kMaxProbes);
    f.lod = log2(max(shorter, longer / float(f.probes))) + lodBias;
    f.step = (lx >= ly ? dx : dy) / float(f.probes);
    f.first = uv - 0.5 * float(f.probes - 1) * f.step;
    return f;
}

vec2 probeUv(Footprint f, int i) { return f.first + float(i) * f.step; }

// The linear filter of a value over the footprint (normals, moments, radiance).
vec4 sampleFootprint(sampler2D map, Footprint f) {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < f.probes; ++i) sum += textureLod(map, probeUv(f, i), f.lod);
    return sum / float(f.probes);
}

// The two levels a trilinear lookup at `lod` reads in a texture of `levelCount` levels, and the
// weight of the finer one.
void trilinearLevels(int levelCount, float lod, out int fine, out int coarse, out float fineWeight) {
    const float top = float(levelCount - 1);
    const float clamped = clamp(lod, 0.0, top);
    fine = int(floor(clamped));
    coarse = min(fine + 1, int(top));
    fineWeight = coarse == fine ? 1.0 : 1.0 - (clamped - float(fine));
}

// The 2 x 2 texels a bilinear lookup of `level` at `uv` reads in a texture whose level 0 is
// `size0` (repeat wrapping, the addressing of texture()), with their weights in the order
// (x0, y0), (x1, y0), (x0, y1), (x1, y1).
void bilinearTexels(ivec2 size0, int level, vec2 uv, out ivec2 texels[4], out vec4 weights) {
    // Level sizes from level 0 (GL's floor rule), not textureSize(map, level): the level
    // differs between the pixels of a quad, and a per-pixel level query is where drivers slip.
    const ivec2 size = max(size0 >> level, ivec2(1));
    const vec2 p = uv * vec2(size) - 0.5;
    const vec2 base = floor(p), t = p - base;
    const ivec2 i0 = ivec2(base);
    for (int k = 0; k < 4; ++k) {
        const ivec2 texel = i0 + ivec2(k & 1, k >> 1);
        texels[k] = ((texel % size) + size) % size;
    }
    weights = vec4((1.0 - t.x) * (1.0 - t.y), t.x * (1.0 - t.y), (1.0 - t.x) * t.y, t.x * t.y);
}
