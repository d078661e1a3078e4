// Pack<W>: W doubles in one AVX2 (W = 4) or AVX-512F (W = 8) register, with the operations a vector-ready law
// uses (contact_laws/lanes.hpp), each a single IEEE instruction per lane: + - * / sqrt, the six comparisons,
// select. V3P<W> is three packs: one Vec3 per lane, with Eigen's member syntax and Eigen's order of operations
// (dot = (x0 y0 + x1 y1) + x2 y2, as Eigen 3.4 reduces a Vector3d; cross as Eigen's cross), so a law's lane
// computes exactly what its scalar instantiation computes.
//
// Included only by the kernel files compiled for that instruction set (pair_kernel_avx2.cpp with -mavx2,
// pair_kernel_avx512.cpp with -mavx512f), each using only its own W: an inline function emitted there would
// carry that instruction set, so nothing else (no Eigen, no std arithmetic) is used in those files.
// Deliberately absent: FMA (the files are compiled with -ffp-contract=off), rsqrt/rcp, and a max or min whose
// operand order differs from std::max/std::min's (see smax).
#pragma once

#include <immintrin.h>

#define SOILDEM_LANE inline __attribute__((always_inline))

namespace soildem::simd {

template <int W>
struct Pack;
template <int W>
struct Mask;

#if defined(__AVX2__)
template <>
struct Mask<4> {
    __m256d m;
    SOILDEM_LANE explicit Mask(__m256d x) : m(x) {}
    SOILDEM_LANE explicit Mask(bool b) : m(_mm256_castsi256_pd(_mm256_set1_epi64x(b ? -1 : 0))) {}
    SOILDEM_LANE unsigned bits() const { return static_cast<unsigned>(_mm256_movemask_pd(m)); }
    SOILDEM_LANE friend Mask operator|(Mask a, Mask b) { return Mask(_mm256_or_pd(a.m, b.m)); }
    SOILDEM_LANE friend Mask operator&(Mask a, Mask b) { return Mask(_mm256_and_pd(a.m, b.m)); }
    SOILDEM_LANE friend Mask operator!(Mask a) { return Mask(_mm256_xor_pd(a.m, Mask(true).m)); }
};
template <>
struct Pack<4> {
    __m256d v;
    SOILDEM_LANE Pack() : v(_mm256_setzero_pd()) {}
    SOILDEM_LANE Pack(double x) : v(_mm256_set1_pd(x)) {}  // NOLINT: a scalar is the same value in every lane
    SOILDEM_LANE explicit Pack(__m256d x) : v(x) {}
    SOILDEM_LANE static Pack load(const double* p) { return Pack(_mm256_load_pd(p)); }
    SOILDEM_LANE void store(double* p) const { _mm256_store_pd(p, v); }
    SOILDEM_LANE friend Pack operator+(Pack a, Pack b) { return Pack(_mm256_add_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator-(Pack a, Pack b) { return Pack(_mm256_sub_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator*(Pack a, Pack b) { return Pack(_mm256_mul_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator/(Pack a, Pack b) { return Pack(_mm256_div_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator-(Pack a) { return Pack(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))); }  // the sign bit, as -x
    SOILDEM_LANE friend Pack sqrt(Pack a) { return Pack(_mm256_sqrt_pd(a.v)); }
    SOILDEM_LANE friend Mask<4> operator<(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)); }
    SOILDEM_LANE friend Mask<4> operator<=(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)); }
    SOILDEM_LANE friend Mask<4> operator>(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)); }
    SOILDEM_LANE friend Mask<4> operator>=(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)); }
    SOILDEM_LANE friend Mask<4> operator==(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)); }
    SOILDEM_LANE friend Mask<4> operator!=(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)); }
    /// m ? a : b in each lane.
    SOILDEM_LANE friend Pack select(Mask<4> m, Pack a, Pack b) { return Pack(_mm256_blendv_pd(b.v, a.v, m.m)); }
    /// std::max(a, b) = a < b ? b : a; maxpd(x, y) = x > y ? x : y, so the operands swap (the same for +-0, NaN).
    SOILDEM_LANE friend Pack smax(Pack a, Pack b) { return Pack(_mm256_max_pd(b.v, a.v)); }
    /// std::min(a, b) = b < a ? b : a = minpd(b, a).
    SOILDEM_LANE friend Pack smin(Pack a, Pack b) { return Pack(_mm256_min_pd(b.v, a.v)); }
};
#endif

#if defined(__AVX512F__)
template <>
struct Mask<8> {
    __mmask8 m;
    SOILDEM_LANE explicit Mask(__mmask8 x) : m(x) {}
    SOILDEM_LANE explicit Mask(bool b) : m(b ? 0xFF : 0) {}
    SOILDEM_LANE unsigned bits() const { return m; }
    SOILDEM_LANE friend Mask operator|(Mask a, Mask b) { return Mask(static_cast<__mmask8>(a.m | b.m)); }
    SOILDEM_LANE friend Mask operator&(Mask a, Mask b) { return Mask(static_cast<__mmask8>(a.m & b.m)); }
    SOILDEM_LANE friend Mask operator!(Mask a) { return Mask(static_cast<__mmask8>(~a.m)); }
};
template <>
struct Pack<8> {
    __m512d v;
    SOILDEM_LANE Pack() : v(_mm512_setzero_pd()) {}
    SOILDEM_LANE Pack(double x) : v(_mm512_set1_pd(x)) {}  // NOLINT
    SOILDEM_LANE explicit Pack(__m512d x) : v(x) {}
    SOILDEM_LANE static Pack load(const double* p) { return Pack(_mm512_load_pd(p)); }
    SOILDEM_LANE void store(double* p) const { _mm512_store_pd(p, v); }
    SOILDEM_LANE friend Pack operator+(Pack a, Pack b) { return Pack(_mm512_add_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator-(Pack a, Pack b) { return Pack(_mm512_sub_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator*(Pack a, Pack b) { return Pack(_mm512_mul_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator/(Pack a, Pack b) { return Pack(_mm512_div_pd(a.v, b.v)); }
    SOILDEM_LANE friend Pack operator-(Pack a) {  // AVX-512F has no xor_pd (that is DQ): xor the integer lanes
        return Pack(_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN))));
    }
    SOILDEM_LANE friend Pack sqrt(Pack a) { return Pack(_mm512_sqrt_pd(a.v)); }
    SOILDEM_LANE friend Mask<8> operator<(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)); }
    SOILDEM_LANE friend Mask<8> operator<=(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)); }
    SOILDEM_LANE friend Mask<8> operator>(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)); }
    SOILDEM_LANE friend Mask<8> operator>=(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)); }
    SOILDEM_LANE friend Mask<8> operator==(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)); }
    SOILDEM_LANE friend Mask<8> operator!=(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)); }
    SOILDEM_LANE friend Pack select(Mask<8> m, Pack a, Pack b) { return Pack(_mm512_mask_blend_pd(m.m, b.v, a.v)); }
    SOILDEM_LANE friend Pack smax(Pack a, Pack b) { return Pack(_mm512_max_pd(b.v, a.v)); }  // as Pack<4>'s
    SOILDEM_LANE friend Pack smin(Pack a, Pack b) { return Pack(_mm512_min_pd(b.v, a.v)); }
};
#endif

template <int W>
SOILDEM_LANE Mask<W> select(Mask<W> m, Mask<W> a, Mask<W> b) { return (m & a) | ((!m) & b); }
/// Both sides computed, each lane's kept (lanes.hpp's pick is lazy only for one contact).
template <int W, class A, class B>
SOILDEM_LANE auto pick(Mask<W> m, A&& a, B&& b) -> decltype(a()) {
    return select(m, a(), b());
}

template <int W>
SOILDEM_LANE bool all(Mask<W> m) { return m.bits() == (1u << W) - 1; }
template <int W>
SOILDEM_LANE bool any(Mask<W> m) { return m.bits() != 0; }
template <int W>
SOILDEM_LANE bool none(Mask<W> m) { return m.bits() == 0; }

/// One Vec3 per lane, with the Eigen members the laws call, in Eigen's order of operations.
template <int W>
struct V3P {
    using P = Pack<W>;
    P x, y, z;
    SOILDEM_LANE static V3P Zero() { return {P(0.0), P(0.0), P(0.0)}; }
    SOILDEM_LANE static V3P UnitZ() { return {P(0.0), P(0.0), P(1.0)}; }
    SOILDEM_LANE P dot(const V3P& o) const { return (x * o.x + y * o.y) + z * o.z; }
    SOILDEM_LANE P squaredNorm() const { return (x * x + y * y) + z * z; }
    SOILDEM_LANE P norm() const { return sqrt(squaredNorm()); }
    SOILDEM_LANE V3P cross(const V3P& r) const { return {y * r.z - z * r.y, z * r.x - x * r.z, x * r.y - y * r.x}; }
    SOILDEM_LANE friend V3P operator+(const V3P& a, const V3P& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    SOILDEM_LANE friend V3P operator-(const V3P& a, const V3P& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    SOILDEM_LANE friend V3P operator-(const V3P& a) { return {-a.x, -a.y, -a.z}; }
    SOILDEM_LANE friend V3P operator*(P s, const V3P& a) { return {s * a.x, s * a.y, s * a.z}; }
    SOILDEM_LANE friend V3P operator*(const V3P& a, P s) { return {a.x * s, a.y * s, a.z * s}; }
    SOILDEM_LANE V3P& operator+=(const V3P& o) { return *this = *this + o; }
    SOILDEM_LANE V3P& operator-=(const V3P& o) { return *this = *this - o; }
    SOILDEM_LANE friend V3P select(Mask<W> m, const V3P& a, const V3P& b) {
        return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
    }
};

}  // namespace soildem::simd

namespace soildem {
template <int W>
inline constexpr int field_rows<simd::V3P<W>> = 3;
template <int W>
struct Lanes<simd::Pack<W>> {
    using vec = simd::V3P<W>;
    using mask = simd::Mask<W>;
};
}  // namespace soildem
