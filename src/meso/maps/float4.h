// Four floats in one SSE register, for the block encoders' inner loops: a 4×4 block is four of
// them. GCC does not vectorize those loops by itself (their float sums would need reassociation,
// and sqrt sets errno), so the lanes are spelled out. SSE2 is part of x86-64; other targets get
// the same arithmetic one lane at a time, so both give identical bits (every operation here is
// IEEE-exact per lane, and sums are taken in one fixed order).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace meso::simd {

#if defined(__SSE2__)

struct Float4 {
    __m128 v;
    Float4() = default;
    explicit Float4(__m128 value) : v(value) {}
    Float4(float value) : v(_mm_set1_ps(value)) {}
    static Float4 load(const float* p) { return Float4(_mm_loadu_ps(p)); }
    void store(float* p) const { _mm_storeu_ps(p, v); }
};

inline Float4 operator+(Float4 a, Float4 b) { return Float4(_mm_add_ps(a.v, b.v)); }
inline Float4 operator-(Float4 a, Float4 b) { return Float4(_mm_sub_ps(a.v, b.v)); }
inline Float4 operator*(Float4 a, Float4 b) { return Float4(_mm_mul_ps(a.v, b.v)); }
inline Float4 operator/(Float4 a, Float4 b) { return Float4(_mm_div_ps(a.v, b.v)); }
inline Float4 min(Float4 a, Float4 b) { return Float4(_mm_min_ps(a.v, b.v)); }
inline Float4 max(Float4 a, Float4 b) { return Float4(_mm_max_ps(a.v, b.v)); }
inline Float4 sqrt(Float4 a) { return Float4(_mm_sqrt_ps(a.v)); }
// Towards zero: floor for the non-negative values the encoders pass.
inline Float4 truncate(Float4 a) { return Float4(_mm_cvtepi32_ps(_mm_cvttps_epi32(a.v))); }
// Lanes where a > b take `yes`, the others `no`.
inline Float4 selectGreater(Float4 a, Float4 b, Float4 yes, Float4 no) {
    const __m128 mask = _mm_cmpgt_ps(a.v, b.v);
    return Float4(_mm_or_ps(_mm_and_ps(mask, yes.v), _mm_andnot_ps(mask, no.v)));
}
// True if a > b in any lane.
inline bool anyGreater(Float4 a, Float4 b) { return _mm_movemask_ps(_mm_cmpgt_ps(a.v, b.v)) != 0; }

#else

struct Float4 {
    float v[4];
    Float4() = default;
    Float4(float value) : v{value, value, value, value} {}
    static Float4 load(const float* p) {
        Float4 r;
        std::copy(p, p + 4, r.v);
        return r;
    }
    void store(float* p) const { std::copy(v, v + 4, p); }
};

template <typename F>
Float4 lanes(Float4 a, Float4 b, F f) {
    Float4 r;
    for (int i = 0; i < 4; ++i) r.v[i] = f(a.v[i], b.v[i]);
    return r;
}
inline Float4 operator+(Float4 a, Float4 b) {
    return lanes(a, b, [](float x, float y) { return x + y; });
}
inline Float4 operator-(Float4 a, Float4 b) {
    return lanes(a, b, [](float x, float y) { return x - y; });
}
inline Float4 operator*(Float4 a, Float4 b) {
    return lanes(a, b, [](float x, float y) { return x * y; });
}
inline Float4 operator/(Float4 a, Float4 b) {
    return lanes(a, b, [](float x, float y) { return x / y; });
}
// As minps / maxps: the second operand when either is NaN.
inline Float4 min(Float4 a, Float4 b) {
    return lanes(a, b, [](float x, float y) { return x < y ? x : y; });
}
inline Float4 max(Float4 a, Float4 b) {
    return lanes(a, b, [](float x, float y) { return x > y ? x : y; });
}
inline Float4 sqrt(Float4 a) {
    return lanes(a, a, [](float x, float) { return std::sqrt(x); });
}
inline Float4 truncate(Float4 a) {
    return lanes(a, a, [](float x, float) { return float(int32_t(x)); });
}
inline Float4 selectGreater(Float4 a, Float4 b, Float4 yes, Float4 no) {
    Float4 r;
    for (int i = 0; i < 4; ++i) r.v[i] = a.v[i] > b.v[i] ? yes.v[i] : no.v[i];
    return r;
}
inline bool anyGreater(Float4 a, Float4 b) {
    return a.v[0] > b.v[0] || a.v[1] > b.v[1] || a.v[2] > b.v[2] || a.v[3] > b.v[3];
}

#endif

inline Float4 clamp(Float4 a, Float4 lo, Float4 hi) { return min(max(a, lo), hi); }

// The lanes' sum, in one fixed order: ((l0 + l1) + (l2 + l3)).
inline float sum(Float4 a) {
    float l[4];
    a.store(l);
    return (l[0] + l[1]) + (l[2] + l[3]);
}
inline float minLane(Float4 a) {
    float l[4];
    a.store(l);
    return std::min(std::min(l[0], l[1]), std::min(l[2], l[3]));
}
inline float maxLane(Float4 a) {
    float l[4];
    a.store(l);
    return std::max(std::max(l[0], l[1]), std::max(l[2], l[3]));
}

} // namespace meso::simd
