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

#include <meso/maps/float4.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace meso {

namespace {

using simd::Float4;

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
    int r0 = 0, r1 = 0;       // r0 > r1: eight evenly spaced values; else six plus 0 and 255
    float steps[16] = {};     // eight values: texel ≈ r1 + step (r0 − r1) / 7, step 0 .. 7
    uint8_t indices[16] = {}; // six values: palette indices
    float error = 1e30f;
    bool eightValues() const { return r0 > r1; }
};

// The index of the palette entry nearest v. In eight-value mode the entries are evenly spaced
// from r1 (step 0) to r0 (step 7), so the nearest is the rounded step: O(1) instead of a search.
inline int indexOfStep(int step) { return step == 7 ? 0 : step == 0 ? 1 : 8 - step; }

void evaluate(Bc4Candidate& c, const float values[16], const float weights[16]) {
    if (c.eightValues()) {
        const float lo = float(c.r1), span = float(c.r0 - c.r1);
        const Float4 low = lo, scale = 7.0f / span, stepSize = span / 7.0f;
        Float4 error = 0.0f;
        for (int q = 0; q < 16; q += 4) {
            const Float4 v = Float4::load(values + q);
            const Float4 step = simd::truncate(simd::clamp((v - low) * scale, 0.0f, 7.0f) + 0.5f);
            const Float4 d = v - (low + step * stepSize);
            error = error + Float4::load(weights + q) * d * d;
            step.store(c.steps + q);
        }
        c.error = simd::sum(error);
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

// Endpoints fitted to the steps of `c` (eight-value mode): value ≈ t r0 + (1 − t) r1, t = step/7.
bool leastSquaresEndpoints(const Bc4Candidate& c, const float values[16], const float weights[16],
                           int& r0, int& r1) {
    Float4 sa = 0.0f, sb = 0.0f, sd = 0.0f, se = 0.0f, sf = 0.0f; // [a b; b d] [r0 r1]ᵀ = [e f]ᵀ
    for (int q = 0; q < 16; q += 4) {
        const Float4 t = Float4::load(c.steps + q) * (1.0f / 7.0f), u = Float4(1.0f) - t;
        const Float4 w = Float4::load(weights + q), v = Float4::load(values + q);
        sa = sa + w * t * t, sb = sb + w * t * u, sd = sd + w * u * u;
        se = se + w * t * v, sf = sf + w * u * v;
    }
    const double a = simd::sum(sa), b = simd::sum(sb), d = simd::sum(sd), e = simd::sum(se),
                 f = simd::sum(sf);
    const double det = a * d - b * b;
    if (std::abs(det) < 1e-9 * std::max(1.0, a * d)) return false;
    r0 = std::clamp(int(std::lround((d * e - b * f) / det)), 0, 255);
    r1 = std::clamp(int(std::lround((a * f - b * e) / det)), 0, 255);
    if (r0 == r1) r0 < 255 ? ++r0 : --r1;
    if (r0 < r1) std::swap(r0, r1);
    return true;
}

Bc4Candidate fitBc4(const float values[16], const float weights[16]) {
    Float4 low = Float4::load(values), high = low;
    for (int q = 4; q < 16; q += 4) {
        const Float4 v = Float4::load(values + q);
        low = simd::min(low, v), high = simd::max(high, v);
    }
    const float lo = simd::minLane(low), hi = simd::maxLane(high);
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
    // Palette indices of the steps, for packing and for the joint choice below.
    if (best.eightValues())
        for (int i = 0; i < 16; ++i) best.indices[i] = uint8_t(indexOfStep(int(best.steps[i])));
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

namespace {

// cos of the angle between unit n and the normal rebuilt from codes (cx, cy), four texels at a
// time: rebuiltCosine without its branch (outside the unit disc z is 0 and the divisor
// renormalizes x, y; inside it the divisor is 1).
Float4 rebuiltCosine4(Float4 cx, Float4 cy, Float4 n0, Float4 n1, Float4 n2) {
    const Float4 x = cx * (2.0f / 255.0f) - 1.0f, y = cy * (2.0f / 255.0f) - 1.0f;
    const Float4 r2 = x * x + y * y;
    const Float4 z = simd::sqrt(simd::max(Float4(1.0f) - r2, 0.0f));
    const Float4 dot = x * n0 + y * n1 + z * n2;
    // Codes outside the unit disc are rare: skip the divisor (1 inside) when no lane has one.
    if (!simd::anyGreater(r2, 1.0f)) return dot;
    return dot / simd::sqrt(simd::max(r2, 1.0f));
}

// The joint choice of x and y steps when both channels use eight values: of the two palette
// entries either side of each code, the pair whose rebuilt normal is nearest the source.
void chooseStepsTogether(const Bc4Candidate& fx, const Bc4Candidate& fy, const float cx[16],
                         const float cy[16], const float n[3][16], uint8_t ix[16], uint8_t iy[16]) {
    const float loX = float(fx.r1), spanX = float(fx.r0 - fx.r1);
    const float loY = float(fy.r1), spanY = float(fy.r0 - fy.r1);
    const Float4 lowX = loX, scaleX = 7.0f / spanX, sizeX = spanX / 7.0f;
    const Float4 lowY = loY, scaleY = 7.0f / spanY, sizeY = spanY / 7.0f;
    for (int q = 0; q < 16; q += 4) {
        const Float4 vx = Float4::load(cx + q), vy = Float4::load(cy + q);
        const Float4 bx =
            simd::min(simd::truncate(simd::clamp((vx - lowX) * scaleX, 0.0f, 7.0f)), 6.0f);
        const Float4 by =
            simd::min(simd::truncate(simd::clamp((vy - lowY) * scaleY, 0.0f, 7.0f)), 6.0f);
        const Float4 x0 = lowX + bx * sizeX, x1 = x0 + sizeX;
        const Float4 y0 = lowY + by * sizeY, y1 = y0 + sizeY;
        const Float4 n0 = Float4::load(n[0] + q), n1 = Float4::load(n[1] + q),
                     n2 = Float4::load(n[2] + q);
        Float4 best = rebuiltCosine4(x0, y0, n0, n1, n2), stepX = bx, stepY = by;
        const auto consider = [&](Float4 x, Float4 y, Float4 sx, Float4 sy) {
            const Float4 c = rebuiltCosine4(x, y, n0, n1, n2);
            stepX = simd::selectGreater(c, best, sx, stepX);
            stepY = simd::selectGreater(c, best, sy, stepY);
            best = simd::max(c, best);
        };
        consider(x1, y0, bx + 1.0f, by);
        consider(x0, y1, bx, by + 1.0f);
        consider(x1, y1, bx + 1.0f, by + 1.0f);
        float sx[4], sy[4];
        stepX.store(sx), stepY.store(sy);
        for (int l = 0; l < 4; ++l) {
            ix[q + l] = uint8_t(indexOfStep(int(sx[l])));
            iy[q + l] = uint8_t(indexOfStep(int(sy[l])));
        }
    }
}

// The same for blocks where a channel uses six values (codes at 0 or 255), one texel at a time.
void chooseIndicesTogether(const Bc4Candidate& fx, const Bc4Candidate& fy, const float cx[16],
                           const float cy[16], const float n[3][16], uint8_t ix[16],
                           uint8_t iy[16]) {
    float px[8], py[8];
    bc4Palette(fx.r0, fx.r1, px);
    bc4Palette(fy.r0, fy.r1, py);
    for (int i = 0; i < 16; ++i) {
        int x0, x1, y0, y1;
        twoNearest(fx.r0, fx.r1, px, cx[i], x0, x1);
        twoNearest(fy.r0, fy.r1, py, cy[i], y0, y1);
        const int xs[2] = {x0, x1}, ys[2] = {y0, y1};
        const float source[3] = {n[0][i], n[1][i], n[2][i]};
        float best = -2.0f;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
                const float c = rebuiltCosine(px[xs[a]], py[ys[b]], source);
                if (c > best) best = c, ix[i] = uint8_t(xs[a]), iy[i] = uint8_t(ys[b]);
            }
    }
}

} // namespace

void encodeBc5NormalBlock(const float x[16], const float y[16], uint8_t out[16]) {
    float cx[16], cy[16], wx[16], wy[16], n[3][16];
    for (int q = 0; q < 16; q += 4) {
        const Float4 codeX = simd::clamp(Float4::load(x + q), 0.0f, 1.0f) * 255.0f;
        const Float4 codeY = simd::clamp(Float4::load(y + q), 0.0f, 1.0f) * 255.0f;
        const Float4 nx = codeX * (2.0f / 255.0f) - 1.0f, ny = codeY * (2.0f / 255.0f) - 1.0f;
        // The source normal: z rebuilt inside the unit disc, x and y renormalized outside it.
        const Float4 r2 = nx * nx + ny * ny;
        const Float4 z = simd::sqrt(simd::max(Float4(1.0f) - r2, 0.0f));
        const Float4 scale = Float4(1.0f) / simd::sqrt(simd::max(r2, 1.0f));
        const Float4 n0 = nx * scale, n1 = ny * scale, n2 = z * scale;
        // Near the equator the metric grows without bound; 0.1² caps it (z ≥ 0.1, 84°).
        const Float4 inverseZ2 = Float4(1.0f) / simd::max(n2 * n2, 0.01f);
        codeX.store(cx + q), codeY.store(cy + q);
        n0.store(n[0] + q), n1.store(n[1] + q), n2.store(n[2] + q);
        ((Float4(1.0f) - n1 * n1) * inverseZ2).store(wx + q);
        ((Float4(1.0f) - n0 * n0) * inverseZ2).store(wy + q);
    }
    const Bc4Candidate fx = fitBc4(cx, wx), fy = fitBc4(cy, wy);
    uint8_t ix[16], iy[16];
    if (fx.eightValues() && fy.eightValues())
        chooseStepsTogether(fx, fy, cx, cy, n, ix, iy);
    else
        chooseIndicesTogether(fx, fy, cx, cy, n, ix, iy);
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
