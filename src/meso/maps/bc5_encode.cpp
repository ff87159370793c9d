// BC5 tangent-space normal blocks sixteen at a time, one per lane of every loop (structure of
// arrays), built per vector width (core/simd_clones.h). The fit is encodeBc5NormalBlock's
// (bc4_bc5.cpp), operation for operation: the same IEEE float operations in the same order per
// lane (sums of four partial sums taken ((0 + 1) + (2 + 3)), as simd::sum takes them; no fused
// multiply-adds), so every block gets the bytes the one-block encoder gives it, on every machine
// and at any thread count. Lanes never mix.
//
// Only the common path runs in lanes: both channels in eight-value mode (r0 > r1). A block whose
// channel reaches codes below 4 or above 251 (and is not fitted exactly) also tries the six-value
// mode; such blocks, rare in normal maps, are encoded again by the one-block encoder.
#include <meso/maps/block_compression.h>

#include <meso/core/check.h>
#include <meso/core/simd_clones.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace meso {

namespace {

constexpr int kLanes = kBc5GroupBlocks;

// A loop over the lanes that GCC leaves scalar by itself, vectorized as written where the build
// honours `omp simd` (CMake sets -fopenmp-simd and MESO_OPENMP_SIMD for this file).
#if defined(MESO_OPENMP_SIMD)
#define MESO_LANES _Pragma("omp simd")
#else
#define MESO_LANES
#endif

struct alignas(64) Lanes {
    float v[kLanes];
};
struct alignas(64) Mask {
    int32_t v[kLanes];
};

// minps, maxps and simd::clamp lane by lane, taking values (std::min's references to constants
// keep GCC from vectorizing the loops).
[[gnu::always_inline]] inline float minOf(float a, float b) { return a < b ? a : b; }
[[gnu::always_inline]] inline float maxOf(float a, float b) { return a > b ? a : b; }
[[gnu::always_inline]] inline float clampOf(float a, float lo, float hi) {
    return minOf(maxOf(a, lo), hi);
}

// One channel of the group: codes (0 .. 255), the angle's metric as weights, the codes' range.
struct Channel {
    Lanes code[16], weight[16];
    Lanes low, high;
};

// A channel's eight-value fit per lane: endpoints r0 > r1 (whole numbers), each texel's step
// from r1 (0 .. 7), the weighted squared error.
struct Fit {
    Lanes r0, r1, error;
    Lanes step[16];
};

// The group's inputs: both channels and each texel's source normal.
struct Group {
    Channel x, y;
    Lanes n[3][16];
};

// Codes, source normals and weights, as encodeBc5NormalBlock computes them.
[[gnu::always_inline]] inline void prepare(const Bc5Lanes& in, Group& g) {
    for (int t = 0; t < 16; ++t) {
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const float codeX = clampOf(in.xy[0][t][l], 0.0f, 1.0f) * 255.0f;
            const float codeY = clampOf(in.xy[1][t][l], 0.0f, 1.0f) * 255.0f;
            const float nx = codeX * (2.0f / 255.0f) - 1.0f, ny = codeY * (2.0f / 255.0f) - 1.0f;
            const float r2 = nx * nx + ny * ny;
            const float z = std::sqrt(maxOf(1.0f - r2, 0.0f));
            const float scale = 1.0f / std::sqrt(maxOf(r2, 1.0f));
            const float n0 = nx * scale, n1 = ny * scale, n2 = z * scale;
            const float inverseZ2 = 1.0f / maxOf(n2 * n2, 0.01f);
            g.x.code[t].v[l] = codeX, g.y.code[t].v[l] = codeY;
            g.n[0][t].v[l] = n0, g.n[1][t].v[l] = n1, g.n[2][t].v[l] = n2;
            g.x.weight[t].v[l] = (1.0f - n1 * n1) * inverseZ2;
            g.y.weight[t].v[l] = (1.0f - n0 * n0) * inverseZ2;
        }
    }
    for (Channel* c : {&g.x, &g.y}) {
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            float lo = c->code[0].v[l], hi = lo;
            for (int t = 1; t < 16; ++t)
                lo = minOf(lo, c->code[t].v[l]), hi = maxOf(hi, c->code[t].v[l]);
            c->low.v[l] = lo, c->high.v[l] = hi;
        }
    }
}

// Each texel's rounded step and the weighted squared error of the lanes' endpoints.
[[gnu::always_inline]] inline void evaluate(const Channel& c, Fit& f) {
    Lanes low, scale, size, sum[4] = {};
    MESO_LANES for (int l = 0; l < kLanes; ++l) {
        const float span = f.r0.v[l] - f.r1.v[l];
        low.v[l] = f.r1.v[l], scale.v[l] = 7.0f / span, size.v[l] = span / 7.0f;
    }
    for (int t = 0; t < 16; ++t) {
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const float v = c.code[t].v[l];
            const float scaled = clampOf((v - low.v[l]) * scale.v[l], 0.0f, 7.0f);
            const float step = float(int32_t(scaled + 0.5f));
            const float d = v - (low.v[l] + step * size.v[l]);
            sum[t & 3].v[l] = sum[t & 3].v[l] + c.weight[t].v[l] * d * d;
            f.step[t].v[l] = step;
        }
    }
    MESO_LANES for (int l = 0; l < kLanes; ++l) {
        f.error.v[l] = (sum[0].v[l] + sum[1].v[l]) + (sum[2].v[l] + sum[3].v[l]);
    }
}

// The range fit: endpoints at the codes' extremes (rounded outwards, never equal).
[[gnu::always_inline]] inline void rangeFit(const Channel& c, Fit& f) {
    MESO_LANES for (int l = 0; l < kLanes; ++l) {
        // ceil and floor of values in 0 .. 255, through truncation.
        const float hi = c.high.v[l], whole = float(int32_t(hi));
        float r0 = whole < hi ? whole + 1.0f : whole, r1 = float(int32_t(c.low.v[l]));
        if (r0 == r1) {
            if (r0 < 255.0f)
                r0 += 1.0f;
            else
                r1 -= 1.0f;
        }
        f.r0.v[l] = r0, f.r1.v[l] = r1;
    }
    evaluate(c, f);
}

// Endpoints refitted by weighted least squares to the steps of `f`, into `next`; `solved` is
// false in the lanes whose normal equations are singular (their `next` keeps f's endpoints).
[[gnu::always_inline]] inline void leastSquares(const Channel& c, const Fit& f, Fit& next,
                                                Mask& solved) {
    Lanes s[5][4] = {}; // four partial sums each of Σwt², Σwt(1 − t), Σw(1 − t)², Σwtv, Σw(1 − t)v
    for (int t = 0; t < 16; ++t) {
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const float a = f.step[t].v[l] * (1.0f / 7.0f), u = 1.0f - a;
            const float w = c.weight[t].v[l], v = c.code[t].v[l];
            s[0][t & 3].v[l] = s[0][t & 3].v[l] + w * a * a;
            s[1][t & 3].v[l] = s[1][t & 3].v[l] + w * a * u;
            s[2][t & 3].v[l] = s[2][t & 3].v[l] + w * u * u;
            s[3][t & 3].v[l] = s[3][t & 3].v[l] + w * a * v;
            s[4][t & 3].v[l] = s[4][t & 3].v[l] + w * u * v;
        }
    }
    for (int l = 0; l < kLanes; ++l) {
        double m[5];
        for (int k = 0; k < 5; ++k)
            m[k] = double((s[k][0].v[l] + s[k][1].v[l]) + (s[k][2].v[l] + s[k][3].v[l]));
        const double a = m[0], b = m[1], d = m[2], e = m[3], g = m[4];
        const double det = a * d - b * b;
        solved.v[l] = !(std::abs(det) < 1e-9 * std::max(1.0, a * d));
        if (!solved.v[l]) {
            next.r0.v[l] = f.r0.v[l], next.r1.v[l] = f.r1.v[l];
            continue;
        }
        int r0 = std::clamp(int(std::lround((d * e - b * g) / det)), 0, 255);
        int r1 = std::clamp(int(std::lround((a * g - b * e) / det)), 0, 255);
        if (r0 == r1) r0 < 255 ? ++r0 : --r1;
        if (r0 < r1) std::swap(r0, r1);
        next.r0.v[l] = float(r0), next.r1.v[l] = float(r1);
    }
}

// Copies `from` into `to` in the lanes where `take` is set.
[[gnu::always_inline]] inline void keep(const Fit& from, const Mask& take, Fit& to) {
    MESO_LANES for (int l = 0; l < kLanes; ++l) {
        const bool k = take.v[l] != 0;
        to.r0.v[l] = k ? from.r0.v[l] : to.r0.v[l];
        to.r1.v[l] = k ? from.r1.v[l] : to.r1.v[l];
        to.error.v[l] = k ? from.error.v[l] : to.error.v[l];
    }
    for (int t = 0; t < 16; ++t) {
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            to.step[t].v[l] = take.v[l] != 0 ? from.step[t].v[l] : to.step[t].v[l];
        }
    }
}

// fitBc4's eight-value search: the range fit, then up to two least-squares refits, each kept
// while it lowers the error.
[[gnu::always_inline]] inline void fitChannel(const Channel& c, Fit& best) {
    rangeFit(c, best);
    Mask active;
    for (int32_t& a : active.v) a = 1;
    for (int iteration = 0; iteration < 2; ++iteration) {
        int32_t any = 0;
        for (int l = 0; l < kLanes; ++l) {
            active.v[l] &= int32_t(best.error.v[l] > 0);
            any |= active.v[l];
        }
        if (!any) return;
        Fit next;
        Mask solved;
        leastSquares(c, best, next, solved);
        evaluate(c, next);
        for (int l = 0; l < kLanes; ++l)
            active.v[l] &= solved.v[l] & int32_t(next.error.v[l] < best.error.v[l]);
        keep(next, active, best);
    }
}

// cos of the angle between the source normal and the one rebuilt from codes (cx, cy), as
// rebuiltCosine4: z from the unit disc, x and y renormalized outside it.
[[gnu::always_inline]] inline float cosineInDisc(float cx, float cy, float n0, float n1, float n2,
                                                 float& r2) {
    const float x = cx * (2.0f / 255.0f) - 1.0f, y = cy * (2.0f / 255.0f) - 1.0f;
    r2 = x * x + y * y;
    const float z = std::sqrt(maxOf(1.0f - r2, 0.0f));
    return x * n0 + y * n1 + z * n2;
}

// chooseStepsTogether's joint choice: of the two palette entries either side of each code, the
// pair whose rebuilt normal is nearest the source; steps into `sx`, `sy`.
[[gnu::always_inline]] inline void chooseSteps(const Group& g, const Fit& fx, const Fit& fy,
                                               Lanes sx[16], Lanes sy[16]) {
    Lanes lowX, scaleX, sizeX, lowY, scaleY, sizeY;
    MESO_LANES for (int l = 0; l < kLanes; ++l) {
        const float spanX = fx.r0.v[l] - fx.r1.v[l], spanY = fy.r0.v[l] - fy.r1.v[l];
        lowX.v[l] = fx.r1.v[l], scaleX.v[l] = 7.0f / spanX, sizeX.v[l] = spanX / 7.0f;
        lowY.v[l] = fy.r1.v[l], scaleY.v[l] = 7.0f / spanY, sizeY.v[l] = spanY / 7.0f;
    }
    for (int t = 0; t < 16; ++t) {
        Lanes cosine[4], r2[4], bx, by, farthest;
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const float vx = g.x.code[t].v[l], vy = g.y.code[t].v[l];
            const float ux = clampOf((vx - lowX.v[l]) * scaleX.v[l], 0.0f, 7.0f);
            const float uy = clampOf((vy - lowY.v[l]) * scaleY.v[l], 0.0f, 7.0f);
            // The step below each code (at most 6), capped as an integer: GCC vectorizes that
            // where it leaves the float minimum of a truncation scalar.
            const float stepX = float(std::min(int32_t(ux), 6));
            const float stepY = float(std::min(int32_t(uy), 6));
            const float x0 = lowX.v[l] + stepX * sizeX.v[l], x1 = x0 + sizeX.v[l];
            const float y0 = lowY.v[l] + stepY * sizeY.v[l], y1 = y0 + sizeY.v[l];
            const float n0 = g.n[0][t].v[l], n1 = g.n[1][t].v[l], n2 = g.n[2][t].v[l];
            cosine[0].v[l] = cosineInDisc(x0, y0, n0, n1, n2, r2[0].v[l]);
            cosine[1].v[l] = cosineInDisc(x1, y0, n0, n1, n2, r2[1].v[l]);
            cosine[2].v[l] = cosineInDisc(x0, y1, n0, n1, n2, r2[2].v[l]);
            cosine[3].v[l] = cosineInDisc(x1, y1, n0, n1, n2, r2[3].v[l]);
            bx.v[l] = stepX, by.v[l] = stepY;
            farthest.v[l] = maxOf(maxOf(r2[0].v[l], r2[1].v[l]), maxOf(r2[2].v[l], r2[3].v[l]));
        }
        int32_t outside = 0;
        for (int l = 0; l < kLanes; ++l) outside |= int32_t(farthest.v[l] > 1.0f);
        // Codes outside the unit disc are rare: divide (by 1 inside it) only where some lane has
        // one, as rebuiltCosine4 does.
        if (outside) {
            for (int k = 0; k < 4; ++k) {
                MESO_LANES for (int l = 0; l < kLanes; ++l) {
                    cosine[k].v[l] = cosine[k].v[l] / std::sqrt(maxOf(r2[k].v[l], 1.0f));
                }
            }
        }
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            float best = cosine[0].v[l], stepX = bx.v[l], stepY = by.v[l];
            for (int k = 1; k < 4; ++k) {
                const float c = cosine[k].v[l];
                const bool better = c > best;
                stepX = better ? bx.v[l] + float(k & 1) : stepX;
                stepY = better ? by.v[l] + float(k >> 1) : stepY;
                best = better ? c : best;
            }
            sx[t].v[l] = stepX, sy[t].v[l] = stepY;
        }
    }
}

// Each lane's 48 index bits of a channel from its steps (r0 is index 0, r1 index 1, the entries
// between them 7 .. 2 from r1 up).
[[gnu::always_inline]] inline void indexBits(const Lanes steps[16], uint64_t bits[kLanes]) {
    for (int l = 0; l < kLanes; ++l) bits[l] = 0;
    for (int t = 0; t < 16; ++t) {
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const int32_t step = int32_t(steps[t].v[l]);
            const int32_t index = step == 7 ? 0 : step == 0 ? 1 : 8 - step;
            bits[l] |= uint64_t(index) << (3 * t);
        }
    }
}

// The group's blocks: per channel the endpoints and index bits; `sixValues` marks the lanes the
// one-block encoder redoes.
struct NormalFits {
    Lanes r0[2], r1[2];
    alignas(64) uint64_t bits[2][kLanes];
    Mask sixValues;
};

MESO_SIMD_CLONES void fitNormalBlocks(const Bc5Lanes& in, NormalFits& out) {
    Group g;
    prepare(in, g);
    Fit fx, fy;
    fitChannel(g.x, fx);
    fitChannel(g.y, fy);
    for (int l = 0; l < kLanes; ++l) {
        const auto extreme = [&](const Channel& c, const Fit& f) {
            return f.error.v[l] > 0 && (c.low.v[l] < 4.0f || c.high.v[l] > 251.0f);
        };
        out.sixValues.v[l] = extreme(g.x, fx) || extreme(g.y, fy);
    }
    Lanes sx[16], sy[16];
    chooseSteps(g, fx, fy, sx, sy);
    out.r0[0] = fx.r0, out.r1[0] = fx.r1, out.r0[1] = fy.r0, out.r1[1] = fy.r1;
    indexBits(sx, out.bits[0]);
    indexBits(sy, out.bits[1]);
}

} // namespace

void encodeBc5NormalLanes(const Bc5Lanes& lanes, int count, uint8_t* out) {
    MESO_CHECK(count >= 1 && count <= kBc5GroupBlocks, "encodeBc5NormalLanes: 1 to 16 blocks");
    NormalFits fits;
    fitNormalBlocks(lanes, fits);
    for (int b = 0; b < count; ++b) {
        uint8_t* block = out + 16 * b;
        if (fits.sixValues.v[b]) {
            float x[16], y[16];
            for (int t = 0; t < 16; ++t) x[t] = lanes.xy[0][t][b], y[t] = lanes.xy[1][t][b];
            encodeBc5NormalBlock(x, y, block);
            continue;
        }
        for (int c = 0; c < 2; ++c) {
            uint8_t* half = block + 8 * c;
            half[0] = uint8_t(fits.r0[c].v[b]);
            half[1] = uint8_t(fits.r1[c].v[b]);
            for (int k = 0; k < 6; ++k) half[2 + k] = uint8_t(fits.bits[c][b] >> (8 * k));
        }
    }
}

#undef MESO_LANES

} // namespace meso
