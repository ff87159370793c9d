// BC1 and BC3 encoding (DXT1 / DXT5 colour; the block layout is in bc1_bc3.cpp). A colour block
// is two RGB565 endpoints and a 2-bit index per texel; the error minimized is the plain sum of
// squared RGB differences in 8-bit code units against the palette as meso decodes it (exact
// thirds and halves of the bit-replicated endpoints).
//
// The search is an ordering ("cluster") fit, the idea of S. Brown's squish library (2006; also
// I. Castaño, "High Quality DXT Compression using CUDA", NVIDIA, 2007), in a formulation of its
// own that makes the exhaustive part cheap:
//   1. The texels are sorted by their projection t on the principal axis (power iteration on
//      their covariance). A split of that order into runs given palette weights 1, 2/3, 1/3, 0
//      (three colours: 1, 1/2, 0) has least-squares endpoints whose error, for texels taken
//      about their mean, is Σ|x|² − n |P_i + P_j + P_k|² / (9 det): P the prefix sums of the
//      sorted texels at the run boundaries i ≤ j ≤ k, det the determinant of the 2×2 normal
//      equations, which depends on i, j, k alone (a table). Along the axis P is one number (the
//      prefix sums of t), so each of the 969 splits of 16 texels (153 for three colours) is
//      ranked by |√(n / 9 det) · (P_i + P_j + P_k)|: an add and a multiply.
//   2. Rounding endpoints to 565 moves the error by as much as good splits differ, so that score
//      only makes a shortlist: the best two splits of each k (of each j for three colours), of
//      those the kShortlist4 (kShortlist3) best, and for four colours the split a range fit
//      starts from (the texels nearest four entries spread evenly over their extent), are
//      quantized exactly. Per channel the error of endpoints (A, B) for a split's weights is a
//      quadratic in A and B; its minimum lies between two codes of each, and the pair of least
//      error among those four is taken (not the rounded values). The split of least quantized
//      error wins. Splits of equal score (two clusters fit exactly by many) rank by how well
//      their normal equations are conditioned, the one needing the least extrapolation first.
//   3. Every texel then takes its nearest palette entry; for four colours the endpoints are
//      refitted and requantized to those indices once more, kept if the error falls.
//   4. Blocks that spread by little (kSingleSpread) also try the endpoint pair whose palette entry
//      lands nearest each channel's mean (tables of every 5- and 6-bit pair, built once): exact
//      for blocks of one colour.
// Opaque blocks use four colours (c0 > c1); BC1's also try three (c0 ≤ c1: c0, c1, their half and
// transparent black at index 3, never used by an opaque texel) where their best split, before
// rounding, leaves less error than the four-colour result, and keep the lower error. BC1
// blocks with cut-out texels (alpha < 0.5) use the three-colour mode, those texels sorted last,
// out of every sum, and given index 3. BC3's colour block always decodes four colours; its alpha
// is a BC4 block (bc4_bc5.cpp).
//
// Sixteen blocks are fitted at once, one per lane of every loop (structure of arrays), so that
// the compiler runs each step as vector code built per vector width (core/simd_clones.h). Lanes
// never mix: a block's bytes depend on its own texels alone, whichever blocks share its group, and
// the arithmetic is the same IEEE float operations in the same order for every width (no fused
// multiply-adds), so the bytes are the same on every machine and at any thread count.
#include <meso/maps/block_compression.h>

#include <meso/core/simd_clones.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

namespace meso {

namespace {

constexpr int kLanes = 16;

// A loop over the lanes that GCC leaves scalar by itself, vectorized as written where the build
// honours `omp simd` (CMake sets -fopenmp-simd and MESO_OPENMP_SIMD for this file): no lane
// reads another's values, and each lane's arithmetic is the same either way.
#if defined(MESO_OPENMP_SIMD)
#define MESO_LANES _Pragma("omp simd")
#else
#define MESO_LANES
#endif

// Splits quantized exactly per mode (step 2). On the grey bricks texture of bench/bc1_bc3.cpp, 6
// and 3 give 31.2087 dB, as quantizing the 16 highest-scoring splits of all does; 4 and 2,
// 31.2075 dB; keeping one split per k rather than two, 31.2069 dB at any shortlist size up to 8.
// Four colours with 4 put 8 rather than 5 grey-noise blocks of the unit tests 10% above the range
// fit; three colours need 3 to give back every block they can hold exactly.
constexpr int kShortlist4 = 6, kShortlist3 = 3;
// Blocks whose texels spread by at most this (Σ|x − mean|², code units) also try the single-
// colour tables (step 4): an RMS of 2 codes over 16 texels.
constexpr float kSingleSpread = 16 * 4;

inline int expand5(int v) { return (v << 3) | (v >> 2); }
inline int expand6(int v) { return (v << 2) | (v >> 4); }
inline int expandBits(int v, int bits) { return bits == 5 ? expand5(v) : expand6(v); }

// The largest code of `bits` bits whose bit-replicated value is at most v (0 ≤ v ≤ 255): v's
// share of the range, then one step either way where bit replication disagrees.
[[gnu::always_inline]] inline int floorCode(float v, int bits) {
    const int top = (1 << bits) - 1;
    int q = std::min(int(v * float(top) / 255.0f), top);
    q -= int(expandBits(q, bits) > v);
    q += int(q < top && expandBits(q + 1, bits) <= v);
    return q;
}

// Best 5- or 6-bit pair (a, b) whose entry (2 A + B) / 3 (four colours) or (A + B) / 2 (three)
// is nearest each 8-bit value: single-colour blocks.
struct SingleTable {
    uint8_t a[256], b[256];
};

SingleTable makeSingleTable(int bits, bool four) {
    SingleTable table{};
    const int top = (1 << bits) - 1;
    for (int v = 0; v < 256; ++v) {
        float best = 1e30f;
        for (int a = 0; a <= top; ++a) {
            // The entry rises with b: the best b is one of the two around the exact one.
            const float ea = float(expandBits(a, bits));
            const float exact =
                std::clamp(four ? 3.0f * float(v) - 2 * ea : 2.0f * float(v) - ea, 0.0f, 255.0f);
            const int low = floorCode(exact, bits);
            for (int b = low; b <= std::min(low + 1, top); ++b) {
                const float eb = float(expandBits(b, bits));
                const float entry = four ? (2 * ea + eb) / 3 : (ea + eb) / 2;
                // Prefer a pair spanning little: the same error from neighbouring values.
                const float e = std::abs(entry - float(v)) + 1e-4f * std::abs(ea - eb);
                if (e < best) best = e, table.a[v] = uint8_t(a), table.b[v] = uint8_t(b);
            }
        }
    }
    return table;
}

// Splits of n sorted texels into runs, and the square root of the gain n / (9 det) (four
// colours) or n / (4 det) (three) of each: the error a split's least-squares endpoints remove is
// gain × |Q|², Q the sum of the centred prefix sums at its run boundaries (gain 0 where every
// texel has one weight, det = 0), so |√gain · Q| ranks the splits as that error does. Pairs i ≤ j
// are j-major (pair(i, j) = j (j + 1) / 2 + i), so the pairs with j ≤ m are the first (m + 1)(m +
// 2) / 2.
struct Tables {
    uint8_t pairI[153], pairJ[153];
    // Four colours over 16 texels: triples i ≤ j ≤ k, k-major with the pairs (i, j ≤ k) inner;
    // runs [0, i) weight 1, [i, j) 2/3, [j, k) 1/3, [k, 16) 0.
    float gain4[969];
    // Three colours over n = 0 .. 16 texels: the pairs (i, j ≤ n), zero past them; runs [0, i)
    // weight 1, [i, j) 1/2, [j, n) 0.
    float gain3[17][153];
    // Splits whose scores are equal to 2⁻¹² (the packed scores' precision) are told apart by
    // how well their normal equations are conditioned: of two that fit the line equally well,
    // the one with the larger det puts its texels nearer the endpoints and extrapolates less (two
    // clusters fit exactly by any two runs, but best by the end runs, which need no endpoint past
    // the texels). tie = 2047 − rank by det, largest first; split4 / pair3 undo it.
    int32_t tie4[969], tie3[17][153];
    int32_t split4[969];    // i | j << 8 | k << 16 of each rank
    int32_t pair3[17][153]; // i | j << 8 | j << 16 of each rank, per n
    // The comparators of Batcher's odd-even merge sort of 16 keys.
    int comparators = 0;
    uint8_t compare[64][2];
    SingleTable single[2][2]; // [six bits][four colours]
};

Tables makeTables() {
    Tables s{};
    int p = 0;
    for (int j = 0; j <= 16; ++j)
        for (int i = 0; i <= j; ++i) s.pairI[p] = uint8_t(i), s.pairJ[p] = uint8_t(j), ++p;
    const auto gain = [](double aa, double ab, double bb, double n, double q) {
        const double det = aa * bb - ab * ab;
        return det > 1e-9 ? float(std::sqrt(n / (q * det))) : 0.0f;
    };
    const auto det = [](double aa, double ab, double bb) { return aa * bb - ab * ab; };
    // Ranks by det, largest first (ties in table order).
    const auto rank = [](const std::vector<double>& dets, int32_t* tie, auto&& undo) {
        std::vector<int> order(dets.size());
        for (size_t t = 0; t < order.size(); ++t) order[t] = int(t);
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return dets[size_t(a)] > dets[size_t(b)]; });
        for (size_t r = 0; r < order.size(); ++r) {
            tie[order[r]] = 2047 - int(r);
            undo(int(r), order[r]);
        }
    };
    std::vector<double> dets4;
    int at = 0;
    uint8_t splits[969][3];
    for (int k = 0; k <= 16; ++k)
        for (int q = 0; q < (k + 1) * (k + 2) / 2; ++q, ++at) {
            const double i = s.pairI[q], j = s.pairJ[q];
            const double aa = (5 * i + 3 * j + k) / 9, ab = 2 * (k - i) / 9,
                         bb = (144 - 5 * k - 3 * j - i) / 9;
            s.gain4[at] = gain(aa, ab, bb, 16, 9);
            dets4.push_back(det(aa, ab, bb));
            splits[at][0] = s.pairI[q], splits[at][1] = s.pairJ[q], splits[at][2] = uint8_t(k);
        }
    rank(dets4, s.tie4, [&](int r, int t) {
        s.split4[r] = splits[t][0] | splits[t][1] << 8 | splits[t][2] << 16;
    });
    for (int n = 0; n <= 16; ++n) {
        std::vector<double> dets3;
        for (int q = 0; q < 153; ++q) {
            const double i = s.pairI[q], j = s.pairJ[q];
            const double aa = (3 * i + j) / 4, ab = (j - i) / 4, bb = (4.0 * n - 3 * j - i) / 4;
            const bool inside = q < (n + 1) * (n + 2) / 2;
            s.gain3[n][q] = inside ? gain(aa, ab, bb, n, 4) : 0.0f;
            dets3.push_back(inside ? det(aa, ab, bb) : -1.0);
        }
        rank(dets3, s.tie3[n], [&](int r, int q) {
            s.pair3[n][r] = s.pairI[q] | s.pairJ[q] << 8 | s.pairJ[q] << 16;
        });
    }
    for (int size = 1; size < 16; size <<= 1)
        for (int k = size; k >= 1; k >>= 1)
            for (int j = k % size; j <= 15 - k; j += 2 * k)
                for (int i = 0; i <= std::min(k - 1, 15 - j - k); ++i)
                    if ((i + j) / (2 * size) == (i + j + k) / (2 * size)) {
                        s.compare[s.comparators][0] = uint8_t(i + j);
                        s.compare[s.comparators][1] = uint8_t(i + j + k);
                        ++s.comparators;
                    }
    for (int six = 0; six < 2; ++six)
        for (int four = 0; four < 2; ++four)
            s.single[six][four] = makeSingleTable(six ? 6 : 5, four != 0);
    return s;
}

const Tables& tables() {
    static const Tables t = makeTables();
    return t;
}

// One value per lane.
struct alignas(64) Lanes {
    float v[kLanes];
};
struct alignas(64) IntLanes {
    int32_t v[kLanes];
};

// Up to 16 blocks, one per lane, in code units 0..255; `weight` is 1 for the texels the colour
// fit covers and 0 for cut-out ones (BC1, alpha < 0.5).
struct ColourBlocks {
    Lanes x[3][16];
    Lanes weight[16];
};

// Each lane's fit: the 565 codes of endpoints 0 and 1, each texel's palette step counted from
// endpoint 1 (0 .. 3 for four colours, 0 .. 2 for three), the mode.
struct ColourFits {
    IntLanes code[2][3];
    IntLanes step[16];
    IntLanes four; // 1: four colours
};

// The working state of a group of blocks.
struct Group {
    const ColourBlocks* in;
    Lanes count;              // texels in the fit
    Lanes mean[3], spread[3]; // per channel: mean, Σ(x − mean)² over the fitted texels
    Lanes sorted[3][16]; // x − mean of the fitted texels in axis order (cut-out ones last, 0)
    Lanes key[16];       // the sorted texels' projections on the axis (cut-out ones last)
    Lanes along[17];     // prefix sums of `key`
    Lanes prefix[3][17]; // prefix sums of `sorted` per channel
};

// The normal equations of a fit for fixed weights w of endpoint 0, about the texels' mean:
// Σw², Σw(1 − w), Σ(1 − w)² and, per channel, Σw x' (Σ(1 − w) x' is its negative: Σx' = 0).
struct Sums {
    Lanes aa, ab, bb, ax[3];
};

// One candidate per lane: codes and the error (1e30 where there is none).
struct Candidate {
    IntLanes code[2][3];
    Lanes error;
};

// Step 2's quantization for each lane: 565 endpoints of least error for the sums' weights, and
// that error (1e30 where all texels have one weight: no line to fit). Per channel the error of
// endpoints (A, B), A' = A − mean, B' = B − mean, is A'² Σw² + 2A'B' Σw(1 − w) + B'² Σ(1 − w)² −
// 2(A' − B') Σwx' + Σx'²; its minimum over real A, B (clamped to 0..255, the other endpoint
// refitted to the clamped one) lies between two codes of each endpoint, and the pair of least
// error among those four (the first of equal ones) is taken.
[[gnu::always_inline]] inline void quantize(const Group& g, const Sums& f, Candidate& out) {
    Lanes toA, toB, overA, overB;
    for (int l = 0; l < kLanes; ++l) {
        const float aa = f.aa.v[l], ab = f.ab.v[l], bb = f.bb.v[l];
        const float det = aa * bb - ab * ab;
        const float inverse = 1.0f / (det >= 1e-3f ? det : 1.0f);
        toA.v[l] = (bb + ab) * inverse;
        toB.v[l] = -(aa + ab) * inverse;
        overA.v[l] = 1.0f / (aa > 0 ? aa : 1.0f), overB.v[l] = 1.0f / (bb > 0 ? bb : 1.0f);
        out.error.v[l] = det >= 1e-3f ? 0.0f : 1e30f;
    }
    for (int c = 0; c < 3; ++c) {
        const int bits = c == 1 ? 6 : 5, top = (1 << bits) - 1;
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const float mean = g.mean[c].v[l], u = f.ax[c].v[l];
            const float aa = f.aa.v[l], ab = f.ab.v[l], bb = f.bb.v[l];
            const float a = mean + toA.v[l] * u, b = mean + toB.v[l] * u;
            const float aClamped = std::clamp(a, 0.0f, 255.0f),
                        bClamped = std::clamp(b, 0.0f, 255.0f);
            const float bFromA =
                std::clamp(mean - (u + ab * (aClamped - mean)) * overB.v[l], 0.0f, 255.0f);
            const float aFromB =
                std::clamp(mean + (u - ab * (bClamped - mean)) * overA.v[l], 0.0f, 255.0f);
            const bool aOut = a != aClamped, bOut = b != bClamped;
            const float aFinal = aOut ? aClamped : bOut ? aFromB : a;
            const float bFinal = aOut ? bFromA : bOut ? bClamped : b;
            const int a0 = floorCode(aFinal, bits), b0 = floorCode(bFinal, bits);
            const int a1 = std::min(a0 + 1, top), b1 = std::min(b0 + 1, top);
            const float va0 = float(expandBits(a0, bits)) - mean,
                        va1 = float(expandBits(a1, bits)) - mean;
            const float vb0 = float(expandBits(b0, bits)) - mean,
                        vb1 = float(expandBits(b1, bits)) - mean;
            const float ab2 = 2 * ab, u2 = 2 * u;
            const float e00 = va0 * (va0 * aa + vb0 * ab2 - u2) + vb0 * (vb0 * bb + u2);
            const float e01 = va0 * (va0 * aa + vb1 * ab2 - u2) + vb1 * (vb1 * bb + u2);
            const float e10 = va1 * (va1 * aa + vb0 * ab2 - u2) + vb0 * (vb0 * bb + u2);
            const float e11 = va1 * (va1 * aa + vb1 * ab2 - u2) + vb1 * (vb1 * bb + u2);
            // The least, the first of equal ones.
            const bool low01 = e01 < e00, low11 = e11 < e10;
            const float best0 = low01 ? e01 : e00, best1 = low11 ? e11 : e10;
            const bool second = best1 < best0;
            out.code[0][c].v[l] = second ? a1 : a0;
            out.code[1][c].v[l] = second ? (low11 ? b1 : b0) : (low01 ? b1 : b0);
            out.error.v[l] += (second ? best1 : best0) + g.spread[c].v[l];
        }
    }
}

// Nearest palette entry of every fitted texel (`steps` 3 or 2 per lane): its step from endpoint
// 1, and the total squared error. The entries lie evenly on the segment from endpoint 1 to
// endpoint 0, so the nearest one is the texel's projection on it rounded to the nearest step.
[[gnu::always_inline]] inline void assign(const Group& g, const IntLanes (&code)[2][3],
                                          const Lanes& steps, IntLanes (&step)[16], Lanes& error) {
    Lanes p1[3], d[3], scale, inverse;
    for (int c = 0; c < 3; ++c) {
        const int bits = c == 1 ? 6 : 5;
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            p1[c].v[l] = float(expandBits(code[1][c].v[l], bits));
            d[c].v[l] = float(expandBits(code[0][c].v[l], bits)) - p1[c].v[l];
        }
    }
    MESO_LANES for (int l = 0; l < kLanes; ++l) {
        const float length2 = d[0].v[l] * d[0].v[l] + d[1].v[l] * d[1].v[l] + d[2].v[l] * d[2].v[l];
        const float safe = length2 > 0 ? length2 : 1.0f;
        scale.v[l] = length2 > 0 ? steps.v[l] / safe : 0.0f;
        inverse.v[l] = 1.0f / steps.v[l];
        error.v[l] = 0;
    }
    const ColourBlocks& in = *g.in;
    for (int t = 0; t < 16; ++t)
        for (int l = 0; l < kLanes; ++l) {
            const float r = in.x[0][t].v[l] - p1[0].v[l], gr = in.x[1][t].v[l] - p1[1].v[l],
                        b = in.x[2][t].v[l] - p1[2].v[l];
            const float projected = (r * d[0].v[l] + gr * d[1].v[l] + b * d[2].v[l]) * scale.v[l];
            const float s = float(int(std::clamp(projected + 0.5f, 0.0f, steps.v[l] + 0.5f)));
            step[t].v[l] = int(s);
            const float f = s * inverse.v[l];
            const float er = r - f * d[0].v[l], eg = gr - f * d[1].v[l], eb = b - f * d[2].v[l];
            error.v[l] += in.weight[t].v[l] * (er * er + eg * eg + eb * eb);
        }
}

// The normal equations of fixed steps (step 3's refit).
[[gnu::always_inline]] inline void sumsOfSteps(const Group& g, const IntLanes (&step)[16],
                                               const Lanes& steps, Sums& f) {
    for (int l = 0; l < kLanes; ++l) {
        f.aa.v[l] = f.ab.v[l] = f.bb.v[l] = 0;
        for (int c = 0; c < 3; ++c) f.ax[c].v[l] = 0;
    }
    const ColourBlocks& in = *g.in;
    for (int t = 0; t < 16; ++t)
        for (int l = 0; l < kLanes; ++l) {
            const float opaque = in.weight[t].v[l];
            const float w = opaque * (float(step[t].v[l]) * (1.0f / steps.v[l])), u = opaque - w;
            f.aa.v[l] += w * w, f.ab.v[l] += w * u, f.bb.v[l] += u * u;
            for (int c = 0; c < 3; ++c) f.ax[c].v[l] += w * (in.x[c][t].v[l] - g.mean[c].v[l]);
        }
}

// Mean, spread, principal axis, the sort along it and the prefix sums (step 1's inputs).
[[gnu::always_inline]] inline void prepare(Group& g) {
    const ColourBlocks& in = *g.in;
    Lanes d[3][16];
    for (int l = 0; l < kLanes; ++l) g.count.v[l] = 0;
    for (int t = 0; t < 16; ++t)
        for (int l = 0; l < kLanes; ++l) g.count.v[l] += in.weight[t].v[l];
    for (int c = 0; c < 3; ++c) {
        Lanes sum{};
        for (int t = 0; t < 16; ++t)
            for (int l = 0; l < kLanes; ++l) sum.v[l] += in.weight[t].v[l] * in.x[c][t].v[l];
        for (int l = 0; l < kLanes; ++l) {
            g.mean[c].v[l] = sum.v[l] / std::max(g.count.v[l], 1.0f);
            g.spread[c].v[l] = 0;
        }
        for (int t = 0; t < 16; ++t)
            for (int l = 0; l < kLanes; ++l) {
                d[c][t].v[l] = in.weight[t].v[l] * (in.x[c][t].v[l] - g.mean[c].v[l]);
                g.spread[c].v[l] += d[c][t].v[l] * d[c][t].v[l];
            }
    }
    // Covariance (rr rg rb gg gb bb), then power iteration from its largest column.
    static constexpr int kPairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    Lanes m[6]{};
    for (int p = 0; p < 6; ++p)
        for (int t = 0; t < 16; ++t)
            for (int l = 0; l < kLanes; ++l)
                m[p].v[l] += d[kPairs[p][0]][t].v[l] * d[kPairs[p][1]][t].v[l];
    Lanes axis[3];
    for (int l = 0; l < kLanes; ++l) {
        const float c0[3] = {m[0].v[l], m[1].v[l], m[2].v[l]};
        const float c1[3] = {m[1].v[l], m[3].v[l], m[4].v[l]};
        const float c2[3] = {m[2].v[l], m[4].v[l], m[5].v[l]};
        const float n0 = c0[0] * c0[0] + c0[1] * c0[1] + c0[2] * c0[2];
        const float n1 = c1[0] * c1[0] + c1[1] * c1[1] + c1[2] * c1[2];
        const float n2 = c2[0] * c2[0] + c2[1] * c2[1] + c2[2] * c2[2];
        const bool one = n1 > n0, two = n2 > std::max(n0, n1);
        for (int c = 0; c < 3; ++c) axis[c].v[l] = two ? c2[c] : one ? c1[c] : c0[c];
    }
    for (int iteration = 0; iteration < 8; ++iteration)
        for (int l = 0; l < kLanes; ++l) {
            const float v0 = axis[0].v[l], v1 = axis[1].v[l], v2 = axis[2].v[l];
            const float w0 = m[0].v[l] * v0 + m[1].v[l] * v1 + m[2].v[l] * v2;
            const float w1 = m[1].v[l] * v0 + m[3].v[l] * v1 + m[4].v[l] * v2;
            const float w2 = m[2].v[l] * v0 + m[4].v[l] * v1 + m[5].v[l] * v2;
            const float length = std::sqrt(w0 * w0 + w1 * w1 + w2 * w2);
            const bool keep = length >= 1e-12f;
            const float inverse = 1.0f / (keep ? length : 1.0f);
            axis[0].v[l] = keep ? w0 * inverse : v0;
            axis[1].v[l] = keep ? w1 * inverse : v1;
            axis[2].v[l] = keep ? w2 * inverse : v2;
        }
    for (int l = 0; l < kLanes; ++l) { // no spread: the grey diagonal
        const float n =
            axis[0].v[l] * axis[0].v[l] + axis[1].v[l] * axis[1].v[l] + axis[2].v[l] * axis[2].v[l];
        if (!(n > 0.5f)) axis[0].v[l] = axis[1].v[l] = axis[2].v[l] = 0.57735f;
    }
    // Sort the texels by projection (cut-out ones last), carrying their offsets from the mean.
    Lanes key[16];
    for (int t = 0; t < 16; ++t)
        for (int l = 0; l < kLanes; ++l) {
            const float p = d[0][t].v[l] * axis[0].v[l] + d[1][t].v[l] * axis[1].v[l] +
                            d[2][t].v[l] * axis[2].v[l];
            key[t].v[l] = in.weight[t].v[l] > 0 ? p : 1e30f;
            for (int c = 0; c < 3; ++c) g.sorted[c][t].v[l] = d[c][t].v[l];
        }
    const Tables& tables = meso::tables();
    for (int n = 0; n < tables.comparators; ++n) {
        const int a = tables.compare[n][0], b = tables.compare[n][1];
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const bool swap = key[a].v[l] > key[b].v[l];
            const float ka = key[a].v[l], kb = key[b].v[l];
            key[a].v[l] = swap ? kb : ka, key[b].v[l] = swap ? ka : kb;
            for (int c = 0; c < 3; ++c) {
                const float xa = g.sorted[c][a].v[l], xb = g.sorted[c][b].v[l];
                g.sorted[c][a].v[l] = swap ? xb : xa, g.sorted[c][b].v[l] = swap ? xa : xb;
            }
        }
    }
    for (int l = 0; l < kLanes; ++l) {
        g.along[0].v[l] = 0;
        for (int c = 0; c < 3; ++c) g.prefix[c][0].v[l] = 0;
    }
    for (int t = 0; t < 16; ++t)
        for (int l = 0; l < kLanes; ++l) {
            const float p = g.sorted[0][t].v[l] * axis[0].v[l] +
                            g.sorted[1][t].v[l] * axis[1].v[l] + g.sorted[2][t].v[l] * axis[2].v[l];
            g.key[t].v[l] = p;
            g.along[t + 1].v[l] = g.along[t].v[l] + p;
            for (int c = 0; c < 3; ++c)
                g.prefix[c][t + 1].v[l] = g.prefix[c][t].v[l] + g.sorted[c][t].v[l];
        }
}

// The highest `Size` of `count` packed scores per lane, highest first: an insertion network on
// whole vectors of lanes (GCC's vector extension, whose lanes are the IntLanes' lanes).
template <int Size>
[[gnu::always_inline]] inline void shortlist(const IntLanes* scores, int count,
                                             IntLanes (&key)[kShortlist4]) {
    typedef int32_t Vector __attribute__((vector_size(sizeof(IntLanes))));
    Vector top[Size];
    for (int s = 0; s < Size; ++s) top[s] = Vector{};
    for (int n = 0; n < count; ++n) {
        Vector k;
        std::memcpy(&k, scores[n].v, sizeof k);
        for (int s = 0; s < Size; ++s) {
            const Vector higher = top[s] > k; // all ones where top[s] stays
            const Vector t = top[s];
            top[s] = (t & higher) | (k & ~higher);
            k = (k & higher) | (t & ~higher);
        }
    }
    for (int s = 0; s < Size; ++s) std::memcpy(key[s].v, &top[s], sizeof top[s]);
}

// A packed score: the bits of |root| (√gain · Q, whose square is the error removed) with the low
// 11 bits replaced by the split's tie (Tables), so that one integer maximum finds the largest
// score (to 2⁻¹² of its value) and, among equal ones, the best conditioned split. A float's
// magnitude bits order as integers.
[[gnu::always_inline]] inline int32_t packScore(float root, int32_t tie) {
    return (std::bit_cast<int32_t>(root) & 0x7FFFF800) | tie;
}

// Steps 1 and 2 for one mode: each lane's best quantized split (error 1e30 where none).
// `needed` (in: lanes that take the mode; out: lanes whose candidate counts): three colours skip
// the lanes whose best split cannot beat `bound` (the four-colour result) even before 565
// rounding, and return false where no lane is left, before the costly part.
[[gnu::always_inline]] inline bool fitSplits(const Group& g, bool four, bool mixedCounts,
                                             const Lanes& bound, IntLanes& needed,
                                             Candidate& best) {
    const Tables& tables = meso::tables();
    Lanes pairSum[153];
    for (int j = 0, q = 0; j <= 16; q += ++j)
        for (int i = 0; i <= j; ++i)
            for (int l = 0; l < kLanes; ++l)
                pairSum[q + i].v[l] = g.along[i].v[l] + g.along[j].v[l];
    IntLanes segmentBest[34]; // the best two of each segment
    for (int s = 0; s < 34; ++s)
        for (int l = 0; l < kLanes; ++l) segmentBest[s].v[l] = 0;
    if (four) { // segment k: the pairs (i, j ≤ k) plus the prefix at k
        const float* gain = tables.gain4;
        const int32_t* tie = tables.tie4;
        for (int k = 0; k <= 16; ++k) {
            const int pairs = (k + 1) * (k + 2) / 2;
            IntLanes top{}, second{};
            for (int q = 0; q < pairs; ++q) {
                const float weight = gain[q];
                const int32_t rank = tie[q];
                MESO_LANES for (int l = 0; l < kLanes; ++l) {
                    const float v = pairSum[q].v[l] + g.along[k].v[l];
                    const int32_t packed = packScore(weight * v, rank);
                    second.v[l] = std::max(second.v[l], std::min(top.v[l], packed));
                    top.v[l] = std::max(top.v[l], packed);
                }
            }
            segmentBest[2 * k] = top, segmentBest[2 * k + 1] = second;
            gain += pairs, tie += pairs;
        }
    } else if (mixedCounts) { // segment j: the pairs (i ≤ j); gains by each lane's texel count
        IntLanes count;
        for (int l = 0; l < kLanes; ++l) count.v[l] = int(g.count.v[l]);
        for (int j = 0, q0 = 0; j <= 16; q0 += ++j) {
            IntLanes top{}, second{};
            for (int i = 0; i <= j; ++i) {
                MESO_LANES for (int l = 0; l < kLanes; ++l) {
                    const float v = pairSum[q0 + i].v[l];
                    const float weight = tables.gain3[count.v[l]][q0 + i];
                    const int32_t rank = tables.tie3[count.v[l]][q0 + i];
                    const int32_t packed = packScore(weight * v, rank);
                    second.v[l] = std::max(second.v[l], std::min(top.v[l], packed));
                    top.v[l] = std::max(top.v[l], packed);
                }
            }
            segmentBest[2 * j] = top, segmentBest[2 * j + 1] = second;
        }
    } else { // the same with every lane's 16 texels
        for (int j = 0, q0 = 0; j <= 16; q0 += ++j) {
            IntLanes top{}, second{};
            for (int i = 0; i <= j; ++i) {
                const float weight = tables.gain3[16][q0 + i];
                const int32_t rank = tables.tie3[16][q0 + i];
                MESO_LANES for (int l = 0; l < kLanes; ++l) {
                    const float v = pairSum[q0 + i].v[l];
                    const int32_t packed = packScore(weight * v, rank);
                    second.v[l] = std::max(second.v[l], std::min(top.v[l], packed));
                    top.v[l] = std::max(top.v[l], packed);
                }
            }
            segmentBest[2 * j] = top, segmentBest[2 * j + 1] = second;
        }
    }
    for (int l = 0; l < kLanes; ++l) best.error.v[l] = 1e30f;
    if (!four) {
        // The least error any split leaves before rounding: the spread less the best score².
        bool any = false;
        for (int l = 0; l < kLanes; ++l) {
            int32_t top = 0;
            for (int s = 0; s < 34; s += 2) top = std::max(top, segmentBest[s].v[l]);
            // The packed root rounded up (its low 11 bits dropped): the bound stays a bound.
            const float root = std::bit_cast<float>((top & 0x7FFFF800) + 0x800);
            const float total = g.spread[0].v[l] + g.spread[1].v[l] + g.spread[2].v[l];
            needed.v[l] = needed.v[l] && (g.count.v[l] < 16 || total - root * root < bound.v[l]);
            any |= needed.v[l] != 0;
        }
        if (!any) return false;
    }
    const int size = four ? kShortlist4 : kShortlist3;
    IntLanes key[kShortlist4];
    if (four)
        shortlist<kShortlist4>(segmentBest, 34, key);
    else
        shortlist<kShortlist3>(segmentBest, 34, key);
    // Four colours also try the split of the range fit: the texels nearest each of four entries
    // spaced evenly over their extent on the axis, which the ranking misses where quantization
    // outweighs the differences between splits (texels barely spread).
    IntLanes extent[3]{};
    if (four) {
        Lanes threshold[3];
        for (int b = 0; b < 3; ++b)
            for (int l = 0; l < kLanes; ++l) {
                const float lo = g.key[0].v[l], span = g.key[15].v[l] - lo;
                threshold[b].v[l] = lo + span * (float(2 * b + 1) / 6.0f);
            }
        for (int t = 0; t < 16; ++t)
            for (int b = 0; b < 3; ++b)
                for (int l = 0; l < kLanes; ++l)
                    extent[b].v[l] += int(g.key[t].v[l] < threshold[b].v[l]);
    }
    IntLanes count;
    for (int l = 0; l < kLanes; ++l) count.v[l] = int(g.count.v[l]);
    const float* prefix = &g.prefix[0][0].v[0]; // [channel][place][lane]
    for (int s = 0; s < size + int(four); ++s) {
        // The split's boundaries (i | j << 8 | k << 16), its weights' normal equations from the
        // prefix sums.
        IntLanes split;
        Lanes valid;
        if (s == size) { // the range fit's split
            for (int l = 0; l < kLanes; ++l) {
                split.v[l] = extent[0].v[l] | extent[1].v[l] << 8 | extent[2].v[l] << 16;
                valid.v[l] = 1.0f;
            }
        } else {
            MESO_LANES for (int l = 0; l < kLanes; ++l) {
                const int32_t packed = key[s].v[l];
                const bool ranked = (packed & ~2047) != 0;
                // An empty shortlist place holds no rank: it reads split 0, and counts for none.
                const int r = ranked ? 2047 - (packed & 2047) : 0;
                valid.v[l] = ranked ? 1.0f : 0.0f;
                split.v[l] = four ? tables.split4[r] : tables.pair3[count.v[l]][r];
            }
        }
        Sums f;
        MESO_LANES for (int l = 0; l < kLanes; ++l) {
            const int i = split.v[l] & 255, j = (split.v[l] >> 8) & 255, k = split.v[l] >> 16;
            const float n = g.count.v[l];
            if (four) {
                f.aa.v[l] = float(5 * i + 3 * j + k) / 9, f.ab.v[l] = float(2 * (k - i)) / 9;
                f.bb.v[l] = (9 * n - float(5 * k + 3 * j + i)) / 9;
            } else {
                f.aa.v[l] = float(3 * i + j) / 4, f.ab.v[l] = float(j - i) / 4;
                f.bb.v[l] = (4 * n - float(3 * j + i)) / 4;
            }
        }
        for (int c = 0; c < 3; ++c) {
            const float* p = prefix + c * 17 * kLanes;
            MESO_LANES for (int l = 0; l < kLanes; ++l) {
                const int i = split.v[l] & 255, j = (split.v[l] >> 8) & 255, k = split.v[l] >> 16;
                const float pi = p[i * kLanes + l], pj = p[j * kLanes + l];
                f.ax[c].v[l] = four ? (pi + pj + p[k * kLanes + l]) / 3 : (pi + pj) / 2;
            }
        }
        Candidate c;
        quantize(g, f, c);
        for (int l = 0; l < kLanes; ++l) {
            const bool better = valid.v[l] > 0 && c.error.v[l] < best.error.v[l];
            best.error.v[l] = better ? c.error.v[l] : best.error.v[l];
            for (int e = 0; e < 2; ++e)
                for (int ch = 0; ch < 3; ++ch)
                    best.code[e][ch].v[l] = better ? c.code[e][ch].v[l] : best.code[e][ch].v[l];
        }
    }
    return true;
}

// Keeps, in each lane where `allowed` and the error is lower, the candidate and its steps.
[[gnu::always_inline]] inline void keepLower(const Candidate& c, const IntLanes (&step)[16],
                                             const IntLanes& allowed, int four, Candidate& best,
                                             ColourFits& out) {
    for (int l = 0; l < kLanes; ++l) {
        const bool better = allowed.v[l] != 0 && c.error.v[l] < best.error.v[l];
        best.error.v[l] = better ? c.error.v[l] : best.error.v[l];
        out.four.v[l] = better ? four : out.four.v[l];
        for (int e = 0; e < 2; ++e)
            for (int ch = 0; ch < 3; ++ch) {
                const int32_t v = better ? c.code[e][ch].v[l] : best.code[e][ch].v[l];
                best.code[e][ch].v[l] = v, out.code[e][ch].v[l] = v;
            }
        for (int t = 0; t < 16; ++t) out.step[t].v[l] = better ? step[t].v[l] : out.step[t].v[l];
    }
}

// Every step for a group of blocks. `three`: BC1, which may use three colours; four colours need
// all 16 texels in the fit.
MESO_SIMD_CLONES void fitColourBlocks(const ColourBlocks& in, bool three, ColourFits& out) {
    Group g;
    g.in = &in;
    prepare(g);
    IntLanes fourAllowed, threeAllowed;
    bool anyFour = false, mixedCounts = false, anySingle = false;
    for (int l = 0; l < kLanes; ++l) {
        fourAllowed.v[l] = g.count.v[l] == 16 ? 1 : 0;
        threeAllowed.v[l] = three ? 1 : 0;
        anyFour |= g.count.v[l] == 16;
        mixedCounts |= g.count.v[l] != 16;
        anySingle |= g.spread[0].v[l] + g.spread[1].v[l] + g.spread[2].v[l] <= kSingleSpread;
    }
    Candidate best{};
    out = ColourFits{};
    for (int l = 0; l < kLanes; ++l) {
        best.error.v[l] = 1e30f;
        out.four.v[l] = 1;
    }
    Lanes fourSteps, threeSteps;
    for (int l = 0; l < kLanes; ++l) fourSteps.v[l] = 3.0f, threeSteps.v[l] = 2.0f;
    IntLanes step[16];
    for (const bool four : {true, false}) {
        if (four ? !anyFour : !three) continue;
        const Lanes& steps = four ? fourSteps : threeSteps;
        Candidate c{};
        IntLanes needed = four ? fourAllowed : threeAllowed;
        if (!fitSplits(g, four, mixedCounts, best.error, needed, c)) continue;
        Lanes error;
        assign(g, c.code, steps, step, error);
        for (int l = 0; l < kLanes; ++l) c.error.v[l] = c.error.v[l] < 1e30f ? error.v[l] : 1e30f;
        // Step 3: one refit to the split's nearest-entry steps. Three colours are refitted only
        // in blocks with cut-out texels, where they are the only mode: on opaque blocks they
        // rarely win, and refitting theirs changed no figure of the bench.
        IntLanes refitted;
        for (int l = 0; l < kLanes; ++l) refitted.v[l] = four || g.count.v[l] < 16;
        if (!four && !mixedCounts) {
            keepLower(c, step, needed, 0, best, out);
            continue;
        }
        Sums f;
        sumsOfSteps(g, step, steps, f);
        Candidate refit;
        IntLanes refitStep[16];
        quantize(g, f, refit);
        assign(g, refit.code, steps, refitStep, error);
        for (int l = 0; l < kLanes; ++l) {
            const bool better =
                refitted.v[l] != 0 && refit.error.v[l] < 1e30f && error.v[l] < c.error.v[l];
            c.error.v[l] = better ? error.v[l] : c.error.v[l];
            for (int e = 0; e < 2; ++e)
                for (int ch = 0; ch < 3; ++ch)
                    c.code[e][ch].v[l] = better ? refit.code[e][ch].v[l] : c.code[e][ch].v[l];
            for (int t = 0; t < 16; ++t) step[t].v[l] = better ? refitStep[t].v[l] : step[t].v[l];
        }
        keepLower(c, step, needed, four, best, out);
    }
    // Single colours where the block barely spreads, or where no split could be fitted.
    for (int l = 0; l < kLanes; ++l) anySingle |= !(best.error.v[l] < 1e30f);
    if (anySingle) {
        const Tables& tables = meso::tables();
        for (const bool four : {true, false}) {
            if (!(four ? anyFour : three)) continue;
            Candidate c;
            IntLanes allowed;
            for (int l = 0; l < kLanes; ++l) {
                const float spread = g.spread[0].v[l] + g.spread[1].v[l] + g.spread[2].v[l];
                const bool mode = four ? fourAllowed.v[l] != 0 : threeAllowed.v[l] != 0;
                allowed.v[l] = mode && (spread <= kSingleSpread || !(best.error.v[l] < 1e30f));
                for (int ch = 0; ch < 3; ++ch) {
                    const SingleTable& table = tables.single[ch == 1][four];
                    const int v = std::clamp(int(g.mean[ch].v[l] + 0.5f), 0, 255);
                    c.code[0][ch].v[l] = table.a[v], c.code[1][ch].v[l] = table.b[v];
                }
            }
            assign(g, c.code, four ? fourSteps : threeSteps, step, c.error);
            keepLower(c, step, allowed, four, best, out);
        }
    }
}

// The block's bytes from a lane's fit: c0 > c1 for four colours (c0 ≤ c1 for three), the
// indices from the steps (cut-out texels 3).
void packColour(const ColourFits& fits, int lane, const ColourBlocks& in, uint8_t out[8]) {
    // Step from endpoint 1 → index, two bits each: four colours 1, 3, 2, 0; three 1, 2, 0.
    static constexpr uint32_t kFourIndex = 0b00'10'11'01, kThreeIndex = 0b00'10'01;
    const bool four = fits.four.v[lane] != 0;
    const uint32_t table = four ? kFourIndex : kThreeIndex;
    const auto packed = [&](int e) {
        return uint16_t(fits.code[e][0].v[lane] << 11 | fits.code[e][1].v[lane] << 5 |
                        fits.code[e][2].v[lane]);
    };
    uint16_t p0 = packed(0), p1 = packed(1);
    uint32_t bits = 0, cut = 0;
    for (int t = 0; t < 16; ++t) {
        bits |= ((table >> (2 * fits.step[t].v[lane])) & 3) << (2 * t);
        cut |= uint32_t(in.weight[t].v[lane] == 0) << (2 * t);
    }
    if (four) {
        if (p0 < p1) { // four colours need c0 > c1: swap, and the indices with them (0 ↔ 1, 2 ↔ 3)
            std::swap(p0, p1);
            bits ^= 0x55555555u;
        } else if (p0 == p1) {
            bits = 0; // one colour: every entry is it (index 3 would decode as black)
        }
    } else if (p0 > p1) { // three colours need c0 ≤ c1: 0 ↔ 1, the half (2) stays
        std::swap(p0, p1);
        bits ^= ~(bits >> 1) & 0x55555555u;
    }
    bits |= cut * 3; // cut-out texels: index 3
    out[0] = uint8_t(p0), out[1] = uint8_t(p0 >> 8);
    out[2] = uint8_t(p1), out[3] = uint8_t(p1 >> 8);
    for (int b = 0; b < 4; ++b) out[4 + b] = uint8_t(bits >> (8 * b));
}

// The encoder's lanes from the caller's (code units; weight 0 for cut-out texels).
void loadBlocks(const ColourLanes& lanes, bool cutOut, ColourBlocks& in) {
    for (int t = 0; t < 16; ++t) {
        for (int c = 0; c < 3; ++c)
            for (int l = 0; l < kLanes; ++l)
                in.x[c][t].v[l] = std::clamp(lanes.rgba[c][t][l], 0.0f, 1.0f) * 255.0f;
        for (int l = 0; l < kLanes; ++l)
            in.weight[t].v[l] = !cutOut || lanes.rgba[3][t][l] >= 0.5f ? 1.0f : 0.0f;
    }
}

// Lanes from blocks of 64 floats each; lanes past `count` repeat the last block.
void toLanes(const float* rgba, int count, ColourLanes& lanes) {
    for (int l = 0; l < kLanes; ++l) {
        const float* block = rgba + 64 * std::min(l, count - 1);
        for (int t = 0; t < 16; ++t)
            for (int c = 0; c < 4; ++c) lanes.rgba[c][t][l] = block[4 * t + c];
    }
}

} // namespace

void encodeBc1Lanes(const ColourLanes& lanes, int count, uint8_t* out) {
    MESO_CHECK(count >= 1 && count <= kBc1Bc3GroupBlocks, "encodeBc1Lanes: 1 to 16 blocks");
    ColourBlocks in;
    loadBlocks(lanes, true, in);
    ColourFits fits;
    fitColourBlocks(in, true, fits);
    for (int b = 0; b < count; ++b) {
        bool any = false;
        for (int t = 0; t < 16; ++t) any |= in.weight[t].v[b] > 0;
        if (!any) { // all transparent: three-colour mode, index 3 everywhere
            const uint8_t block[8] = {0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF};
            std::memcpy(out + 8 * b, block, 8);
            continue;
        }
        packColour(fits, b, in, out + 8 * b);
    }
}

void encodeBc3Lanes(const ColourLanes& lanes, int count, uint8_t* out) {
    MESO_CHECK(count >= 1 && count <= kBc1Bc3GroupBlocks, "encodeBc3Lanes: 1 to 16 blocks");
    static const float kOnes[16] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    for (int b = 0; b < count; ++b) {
        float alpha[16];
        for (int t = 0; t < 16; ++t) alpha[t] = lanes.rgba[3][t][b];
        encodeBc4Block(alpha, kOnes, out + 16 * b);
    }
    // BC3 colour always decodes four colours: fit that mode only.
    ColourBlocks in;
    loadBlocks(lanes, false, in);
    ColourFits fits;
    fitColourBlocks(in, false, fits);
    for (int b = 0; b < count; ++b) packColour(fits, b, in, out + 16 * b + 8);
}

void encodeBc1Block(const float rgba[64], uint8_t out[8]) {
    ColourLanes lanes;
    toLanes(rgba, 1, lanes);
    encodeBc1Lanes(lanes, 1, out);
}

void encodeBc3Block(const float rgba[64], uint8_t out[16]) {
    ColourLanes lanes;
    toLanes(rgba, 1, lanes);
    encodeBc3Lanes(lanes, 1, out);
}

#undef MESO_LANES

} // namespace meso
