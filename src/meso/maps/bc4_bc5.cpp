// BC4 and BC5 blocks (Direct3D 10's BC4_UNORM / BC5_UNORM, OpenGL's RGTC1 / RGTC2): two 8-bit
// endpoints and sixteen 3-bit indices into a palette of eight values (r0 > r1: six interpolated
// between them) or six plus the exact 0 and 1 (r0 ≤ r1). Layout and palettes as the Direct3D 11
// functional specification, "BC4", states them.
//
// The encoder starts from the block's range and refits the endpoints by weighted least squares
// on the indices of the previous guess (twice at most), keeping the lowest weighted squared
// error; blocks that reach 0 or 1 also try the six-value mode with those exact extremes. For BC5
// normals the weights are the local metric of the angle: with n = (x, y, z), z = sqrt(1 − x² − y²),
// a change dx turns n by |∂n/∂x| dx = sqrt(1 − y²)/z dx, so x's errors weigh (1 − y²)/z² and y's (1
// − x²)/z² (grazing texels, small z, weigh most). The indices of x and y are then chosen together,
// from the two nearest codes of each, for the smallest angle between the rebuilt normal and the
// source.
#include <meso/maps/block_compression.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace meso {

namespace {

// The eight palette values in code units (0 .. 255), as floats (exact in float arithmetic).
void bc4Palette(int r0, int r1, float palette[8]) {
    palette[0] = float(r0);
    palette[1] = float(r1);
    if (r0 > r1) {
        for (int i = 2; i < 8; ++i) palette[i] = float((8 - i) * r0 + (i - 1) * r1) / 7.0f;
    } else {
        for (int i = 2; i < 6; ++i) palette[i] = float((6 - i) * r0 + (i - 1) * r1) / 5.0f;
        palette[6] = 0.0f;
        palette[7] = 255.0f;
    }
}

int nearestIndex(const float palette[8], float v) {
    int best = 0;
    float bestError = std::abs(v - palette[0]);
    for (int i = 1; i < 8; ++i) {
        const float e = std::abs(v - palette[i]);
        if (e < bestError) bestError = e, best = i;
    }
    return best;
}

struct Bc4Candidate {
    int r0 = 0, r1 = 0;
    uint8_t indices[16] = {};
    float error = 1e30f;
};

// The index of the palette entry nearest v. In eight-value mode the entries are evenly spaced
// from r1 (step 0) to r0 (step 7), so the nearest is the rounded step: O(1) instead of a search.
inline int indexOfStep(int step) { return step == 7 ? 0 : step == 0 ? 1 : 8 - step; }

void evaluate(Bc4Candidate& c, const float values[16], const float weights[16]) {
    if (c.r0 > c.r1) {
        // Steps along the evenly spaced palette, in a loop the compiler vectorizes.
        const float lo = float(c.r1), span = float(c.r0 - c.r1);
        const float scale = 7.0f / span, stepSize = span / 7.0f;
        float error = 0;
        int steps[16];
        for (int i = 0; i < 16; ++i) {
            const int step = int(std::clamp((values[i] - lo) * scale, 0.0f, 7.0f) + 0.5f);
            const float d = values[i] - (lo + float(step) * stepSize);
            steps[i] = step;
            error += weights[i] * d * d;
        }
        for (int i = 0; i < 16; ++i) c.indices[i] = uint8_t(indexOfStep(steps[i]));
        c.error = error;
        return;
    }
    float palette[8];
    bc4Palette(c.r0, c.r1, palette);
    float error = 0;
    for (int i = 0; i < 16; ++i) {
        const int k = nearestIndex(palette, values[i]);
        c.indices[i] = uint8_t(k);
        const float d = values[i] - palette[k];
        error += weights[i] * d * d;
    }
    c.error = error;
}

// Endpoints fitted to the indices of `c` (eight-value mode): value ≈ t r0 + (1 − t) r1.
bool leastSquaresEndpoints(const Bc4Candidate& c, const float values[16], const float weights[16],
                           int& r0, int& r1) {
    double a = 0, b = 0, d = 0, e = 0, f = 0; // [a b; b d] [r0 r1]ᵀ = [e f]ᵀ
    for (int i = 0; i < 16; ++i) {
        const int k = c.indices[i];
        const double t = k == 0 ? 1.0 : k == 1 ? 0.0 : double(8 - k) / 7.0;
        const double w = weights[i];
        a += w * t * t, b += w * t * (1 - t), d += w * (1 - t) * (1 - t);
        e += w * t * values[i], f += w * (1 - t) * values[i];
    }
    const double det = a * d - b * b;
    if (std::abs(det) < 1e-12) return false;
    r0 = std::clamp(int(std::lround((d * e - b * f) / det)), 0, 255);
    r1 = std::clamp(int(std::lround((a * f - b * e) / det)), 0, 255);
    if (r0 == r1) r0 < 255 ? ++r0 : --r1;
    if (r0 < r1) std::swap(r0, r1);
    return true;
}

Bc4Candidate fitBc4(const float values[16], const float weights[16]) {
    float lo = 255, hi = 0;
    for (int i = 0; i < 16; ++i) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
    Bc4Candidate best;
    best.r0 = std::clamp(int(std::ceil(hi)), 0, 255);
    best.r1 = std::clamp(int(std::floor(lo)), 0, 255);
    if (best.r0 == best.r1) best.r0 < 255 ? ++best.r0 : --best.r1;
    evaluate(best, values, weights);
    for (int iteration = 0; iteration < 2 && best.error > 0; ++iteration) {
        Bc4Candidate next;
        if (!leastSquaresEndpoints(best, values, weights, next.r0, next.r1)) break;
        evaluate(next, values, weights);
        if (next.error >= best.error) break;
        best = next;
    }
    // Six-value mode, for blocks that reach 0 or 1: the exact extremes plus the range between.
    if (best.error > 0 && (lo < 4.0f || hi > 251.0f)) {
        float innerLo = 255, innerHi = 0;
        for (int i = 0; i < 16; ++i)
            if (values[i] >= 4.0f && values[i] <= 251.0f)
                innerLo = std::min(innerLo, values[i]), innerHi = std::max(innerHi, values[i]);
        Bc4Candidate c;
        if (innerLo > innerHi) innerLo = innerHi = lo < 4.0f ? 0.0f : 255.0f;
        c.r0 = std::clamp(int(std::floor(innerLo)), 0, 255);
        c.r1 = std::clamp(int(std::ceil(innerHi)), 0, 255);
        evaluate(c, values, weights);
        if (c.error < best.error) best = c;
    }
    return best;
}

void packBc4(int r0, int r1, const uint8_t indices[16], uint8_t out[8]) {
    out[0] = uint8_t(r0);
    out[1] = uint8_t(r1);
    uint64_t bits = 0;
    for (int i = 0; i < 16; ++i) bits |= uint64_t(indices[i] & 7) << (3 * i);
    for (int b = 0; b < 6; ++b) out[2 + b] = uint8_t(bits >> (8 * b));
}

void unpackBc4Indices(const uint8_t block[8], uint8_t indices[16]) {
    uint64_t bits = 0;
    for (int b = 0; b < 6; ++b) bits |= uint64_t(block[2 + b]) << (8 * b);
    for (int i = 0; i < 16; ++i) indices[i] = uint8_t((bits >> (3 * i)) & 7);
}

// The two palette entries either side of v (the nearest among them).
void twoNearest(int r0, int r1, const float palette[8], float v, int& first, int& second) {
    if (r0 > r1) {
        const int below =
            std::clamp(int(std::floor((v - float(r1)) * 7.0f / float(r0 - r1))), 0, 6);
        first = indexOfStep(below), second = indexOfStep(below + 1);
        return;
    }
    first = nearestIndex(palette, v);
    second = first;
    float bestError = 1e30f;
    for (int i = 0; i < 8; ++i) {
        const float e = std::abs(v - palette[i]);
        if (i != first && e < bestError) bestError = e, second = i;
    }
}

// cos of the angle between the normal rebuilt from codes (cx, cy) in [0, 255] and unit n. Inside
// the unit disc the rebuilt vector is unit already; outside it z = 0 and x, y are renormalized.
float rebuiltCosine(float cx, float cy, const float n[3]) {
    const float x = cx * (2.0f / 255.0f) - 1.0f, y = cy * (2.0f / 255.0f) - 1.0f;
    const float r2 = x * x + y * y;
    if (r2 <= 1.0f) return x * n[0] + y * n[1] + std::sqrt(1.0f - r2) * n[2];
    return (x * n[0] + y * n[1]) / std::sqrt(r2);
}

} // namespace

void encodeBc4Block(const float values[16], const float weights[16], uint8_t out[8]) {
    float codes[16];
    for (int i = 0; i < 16; ++i) codes[i] = std::clamp(values[i], 0.0f, 1.0f) * 255.0f;
    const Bc4Candidate best = fitBc4(codes, weights);
    packBc4(best.r0, best.r1, best.indices, out);
}

void decodeBc4Block(const uint8_t block[8], float out[16]) {
    float palette[8];
    bc4Palette(block[0], block[1], palette);
    uint8_t indices[16];
    unpackBc4Indices(block, indices);
    for (int i = 0; i < 16; ++i) out[i] = palette[indices[i]] / 255.0f;
}

void encodeBc5NormalBlock(const float x[16], const float y[16], uint8_t out[16]) {
    float cx[16], cy[16], wx[16], wy[16], n[16][3];
    for (int i = 0; i < 16; ++i) {
        cx[i] = std::clamp(x[i], 0.0f, 1.0f) * 255.0f;
        cy[i] = std::clamp(y[i], 0.0f, 1.0f) * 255.0f;
        const float nx = cx[i] * (2.0f / 255.0f) - 1.0f, ny = cy[i] * (2.0f / 255.0f) - 1.0f;
        const float z = std::sqrt(std::max(0.0f, 1.0f - nx * nx - ny * ny));
        const float length = std::sqrt(nx * nx + ny * ny + z * z);
        n[i][0] = length > 0 ? nx / length : 0.0f;
        n[i][1] = length > 0 ? ny / length : 0.0f;
        n[i][2] = length > 0 ? z / length : 1.0f;
        // Near the equator the metric grows without bound; 0.1² caps it (z ≥ 0.1, 84°).
        const float z2 = std::max(n[i][2] * n[i][2], 0.01f);
        wx[i] = (1.0f - n[i][1] * n[i][1]) / z2;
        wy[i] = (1.0f - n[i][0] * n[i][0]) / z2;
    }
    const Bc4Candidate fx = fitBc4(cx, wx), fy = fitBc4(cy, wy);
    float px[8], py[8];
    bc4Palette(fx.r0, fx.r1, px);
    bc4Palette(fy.r0, fy.r1, py);
    uint8_t ix[16], iy[16];
    for (int i = 0; i < 16; ++i) {
        int x0, x1, y0, y1;
        twoNearest(fx.r0, fx.r1, px, cx[i], x0, x1);
        twoNearest(fy.r0, fy.r1, py, cy[i], y0, y1);
        const int xs[2] = {x0, x1}, ys[2] = {y0, y1};
        float best = -2.0f;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
                const float c = rebuiltCosine(px[xs[a]], py[ys[b]], n[i]);
                if (c > best) best = c, ix[i] = uint8_t(xs[a]), iy[i] = uint8_t(ys[b]);
            }
    }
    packBc4(fx.r0, fx.r1, ix, out);
    packBc4(fy.r0, fy.r1, iy, out + 8);
}

// Vertical flips of single blocks, for uploads whose first row is the image's bottom
// (block_compression.cpp): `rowOf[r]` is where texel row r goes.
void permuteBc4Rows(uint8_t block[8], const int rowOf[4]) {
    uint8_t indices[16], moved[16];
    unpackBc4Indices(block, indices);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) moved[rowOf[r] * 4 + c] = indices[r * 4 + c];
    packBc4(block[0], block[1], moved, block);
}

} // namespace meso
