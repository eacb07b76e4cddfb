#pragma once
// The one place that knows the xsimd 8.1 API. Kernels are templates over T, where
// T is double (the scalar reference) or Batch; the overloads below give both the
// same vocabulary so a contact law is written once.
#include <cmath>
#include <cstdint>

#include <xsimd/xsimd.hpp>

// Kernel helpers must inline into their loop: GCC otherwise calls them with every
// batch passed through memory, which costs more than the arithmetic.
#define DILATANT_KERNEL inline __attribute__((always_inline))

// AVX2 without AVX-512 (x86-64-v3) loads gathered lanes one by one: vgatherdpd is
// microcoded on Zen 2 (about 9 cycles for 4 doubles, and it stalls the decoder meanwhile)
// and slow on Intel parts with the Gather Data Sampling microcode. Define this to 1 to
// measure the instruction again on another machine (bench/results/2026-12-16-isa-*.md).
#ifndef DILATANT_AVX2_HW_GATHER
#define DILATANT_AVX2_HW_GATHER 0
#endif

namespace dilatant::simd {

using Batch = xsimd::batch<double>;
using Mask = Batch::batch_bool_type;
inline constexpr std::size_t width = Batch::size;

// ---- scalar reference -------------------------------------------------------
inline double sqrt(double x) { return std::sqrt(x); }
inline double abs(double x) { return std::fabs(x); }
inline double nearest(double x) { return std::nearbyint(x); }
inline double max(double a, double b) { return a > b ? a : b; }
inline double min(double a, double b) { return a < b ? a : b; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline bool any(bool m) { return m; }

// ---- SIMD batches -----------------------------------------------------------
inline Batch sqrt(const Batch& x) { return xsimd::sqrt(x); }
inline Batch abs(const Batch& x) { return xsimd::abs(x); }
inline Batch nearest(const Batch& x) { return xsimd::nearbyint(x); }
inline Batch max(const Batch& a, const Batch& b) { return xsimd::select(a > b, a, b); }
inline Batch min(const Batch& a, const Batch& b) { return xsimd::select(a < b, a, b); }
inline Batch select(const Mask& m, const Batch& a, const Batch& b) { return xsimd::select(m, a, b); }
inline bool any(const Mask& m) { return xsimd::any(m); }

namespace detail {
// Lane orders for compress_store without vpcompress (AVX2): for each mask, the set
// lanes first, in order. compress4: doubles as pairs of 32-bit halves (vpermps);
// compress8: one byte per 32-bit lane.
struct Compress4Table {
  alignas(32) int32_t halves[16][8];
  constexpr Compress4Table() : halves() {
    for (unsigned m = 0; m < 16; ++m) {
      unsigned n = 0;
      for (unsigned l = 0; l < 4; ++l)
        if ((m >> l) & 1u) {
          halves[m][2 * n] = static_cast<int32_t>(2 * l);
          halves[m][2 * n + 1] = static_cast<int32_t>(2 * l + 1);
          ++n;
        }
    }
  }
};
struct Compress8Table {
  uint64_t lanes[256];
  constexpr Compress8Table() : lanes() {
    for (unsigned m = 0; m < 256; ++m) {
      unsigned n = 0;
      for (unsigned l = 0; l < 8; ++l)
        if ((m >> l) & 1u) lanes[m] |= static_cast<uint64_t>(l) << (8 * n++);
    }
  }
};
inline constexpr Compress4Table compress4_table{};
inline constexpr Compress8Table compress8_table{};
}  // namespace detail

/// Lane access for kernels: loads, stores and index gathers/scatters, with int32
/// particle and slot indices (half the bytes of int64 in the pair list).
template <class T> struct Lanes;
template <> struct Lanes<double> {
  struct SortedIndex {
    const int32_t* index;
  };
  static double load(const double* p) { return *p; }
  static void store(double* p, double v) { *p = v; }
  static double gather(const double* base, const int32_t* index) { return base[*index]; }
  static SortedIndex sorted_index(const int32_t* index) { return {index}; }
  static double gather(const double* base, const SortedIndex& s) { return base[*s.index]; }
  template <std::size_t Stride>
  DILATANT_KERNEL static void gather_rows4(const double* rows, const int32_t* index, double (&out)[4]) {
    const double* r = rows + Stride * static_cast<std::size_t>(*index);
    out[0] = r[0], out[1] = r[1], out[2] = r[2], out[3] = r[3];
  }
  static void scatter(double* base, const int32_t* index, double v) { base[*index] = v; }
  static unsigned bits(bool m) { return m ? 1u : 0u; }
  static unsigned compress_store(double* out, double v, unsigned mask) {
    *out = v;
    return mask & 1u;
  }
};
template <> struct Lanes<Batch> {
  static Batch load(const double* p) { return Batch::load_unaligned(p); }
  static void store(double* p, const Batch& v) { v.store_unaligned(p); }
  // xsimd 8.1's Batch::gather never reaches its own AVX2/AVX-512 overloads for
  // doubles (it falls back to lane-by-lane inserts), so the instructions are called
  // here: vgatherdpd on AVX-512; on AVX2 four loads and two inserts (see
  // DILATANT_AVX2_HW_GATHER above).
  static Batch gather(const double* base, const int32_t* index) {
#if defined(__AVX512F__)
    return _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)), base, 8);
#elif defined(__AVX2__) && DILATANT_AVX2_HW_GATHER
    return _mm256_i32gather_pd(base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(index)), 8);
#elif defined(__AVX__)
    const __m128d lo = _mm_loadh_pd(_mm_load_sd(base + index[0]), base + index[1]);
    const __m128d hi = _mm_loadh_pd(_mm_load_sd(base + index[2]), base + index[3]);
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1);
#else
    alignas(64) double v[width];
    for (std::size_t l = 0; l < width; ++l) v[l] = base[index[l]];
    return Batch::load_aligned(v);
#endif
  }
  /// Indices in ascending order, such as the i of consecutive slots of a row-ordered
  /// pair list. When they span fewer than `width` values (in a list with several
  /// contacts per row, nearly always), gather(base, SortedIndex) takes the lanes from
  /// one masked load and a permute instead of a gather: a gather costs one load per
  /// lane. The masked load reads only the span, so it never runs off the array's end.
  struct SortedIndex {
    const int32_t* index;
    bool window;
#if defined(__AVX512F__)
    int32_t first;
    __mmask8 span_mask;
    __m512i offset;
#endif
  };
  static SortedIndex sorted_index(const int32_t* index) {
#if defined(__AVX512F__)
    const int32_t first = index[0];
    const int32_t span = index[width - 1] - first;
    const __m256i offset = _mm256_sub_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)),
                                            _mm256_set1_epi32(first));
    return {index, span < static_cast<int32_t>(width), first, static_cast<__mmask8>((2u << (span & 7)) - 1),
            _mm512_cvtepi32_epi64(offset)};
#else
    return {index, false};
#endif
  }
  static Batch gather(const double* base, const SortedIndex& s) {
#if defined(__AVX512F__)
    if (s.window) return _mm512_permutexvar_pd(s.offset, _mm512_maskz_loadu_pd(s.span_mask, base + s.first));
#endif
    return gather(base, s.index);
  }
  /// The first four doubles of row index[l] (rows of Stride doubles, 32-byte aligned)
  /// as lane l of out[0..3]: one load per lane for four fields, then a transpose,
  /// where four gathers would load four times per lane, from four cache lines. On
  /// AVX-512 also faster than four vgatherdpd from the rows (measured on Zen 5: the
  /// hopper 142 ms by transpose, 180 ms by gathers from the arrays; gathers from the
  /// rows were slower still on the 7400 bed).
  template <std::size_t Stride>
  DILATANT_KERNEL static void gather_rows4(const double* rows, const int32_t* index, Batch (&out)[4]) {
    static_assert(Stride % 4 == 0, "rows of whole 32-byte groups");
    auto row = [&](std::size_t l) { return rows + Stride * static_cast<std::size_t>(index[l]); };
#if defined(__AVX512F__)
    // Lanes (0, 2), (1, 3), (4, 6), (5, 7) side by side, so that after the in-lane
    // unpacks each field's pairs sit in the 128-bit lanes one shuffle gathers in order.
    auto two = [&](std::size_t a, std::size_t b) {
      return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(row(a))), _mm256_load_pd(row(b)), 1);
    };
    const __m512d a0 = two(0, 2), a1 = two(1, 3), a2 = two(4, 6), a3 = two(5, 7);
    const __m512d xz01 = _mm512_unpacklo_pd(a0, a1), yw01 = _mm512_unpackhi_pd(a0, a1);  // lanes 0-3
    const __m512d xz45 = _mm512_unpacklo_pd(a2, a3), yw45 = _mm512_unpackhi_pd(a2, a3);  // lanes 4-7
    out[0] = _mm512_shuffle_f64x2(xz01, xz45, 0x88);
    out[1] = _mm512_shuffle_f64x2(yw01, yw45, 0x88);
    out[2] = _mm512_shuffle_f64x2(xz01, xz45, 0xdd);
    out[3] = _mm512_shuffle_f64x2(yw01, yw45, 0xdd);
#elif defined(__AVX__)
    const __m256d r0 = _mm256_load_pd(row(0)), r1 = _mm256_load_pd(row(1));
    const __m256d r2 = _mm256_load_pd(row(2)), r3 = _mm256_load_pd(row(3));
    const __m256d xz01 = _mm256_unpacklo_pd(r0, r1), yw01 = _mm256_unpackhi_pd(r0, r1);
    const __m256d xz23 = _mm256_unpacklo_pd(r2, r3), yw23 = _mm256_unpackhi_pd(r2, r3);
    out[0] = _mm256_permute2f128_pd(xz01, xz23, 0x20);
    out[1] = _mm256_permute2f128_pd(yw01, yw23, 0x20);
    out[2] = _mm256_permute2f128_pd(xz01, xz23, 0x31);
    out[3] = _mm256_permute2f128_pd(yw01, yw23, 0x31);
#elif defined(__SSE2__)
    static_assert(width == 2, "SSE2 batches hold two doubles");
    const __m128d xy0 = _mm_load_pd(row(0)), zw0 = _mm_load_pd(row(0) + 2);
    const __m128d xy1 = _mm_load_pd(row(1)), zw1 = _mm_load_pd(row(1) + 2);
    out[0] = _mm_unpacklo_pd(xy0, xy1), out[1] = _mm_unpackhi_pd(xy0, xy1);
    out[2] = _mm_unpacklo_pd(zw0, zw1), out[3] = _mm_unpackhi_pd(zw0, zw1);
#else
    alignas(64) double v[4][width];
    for (std::size_t l = 0; l < width; ++l)
      for (std::size_t f = 0; f < 4; ++f) v[f][l] = row(l)[f];
    for (std::size_t f = 0; f < 4; ++f) out[f] = Batch::load_aligned(v[f]);
#endif
  }
  static void scatter(double* base, const int32_t* index, const Batch& v) {
#if defined(__AVX512F__)
    _mm512_i32scatter_pd(base, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)), v, 8);
#else
    alignas(64) double tmp[width];
    v.store_aligned(tmp);
    for (std::size_t l = 0; l < width; ++l) base[index[l]] = tmp[l];
#endif
  }
  /// Appends the lanes l of v whose bit l of `mask` is set to out, in lane order, and
  /// returns their number; writes `width` entries (out needs the room).
  static unsigned compress_store(double* out, const Batch& v, unsigned mask) {
#if defined(__AVX512F__)
    _mm512_storeu_pd(out, _mm512_maskz_compress_pd(static_cast<__mmask8>(mask), v));
    return static_cast<unsigned>(__builtin_popcount(mask));
#elif defined(__AVX2__)
    const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(detail::compress4_table.halves[mask]));
    _mm256_storeu_pd(out, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), order)));
    return static_cast<unsigned>(__builtin_popcount(mask));
#else
    alignas(64) double tmp[width];
    v.store_aligned(tmp);
    unsigned n = 0;
    for (; mask; mask &= mask - 1) out[n++] = tmp[__builtin_ctz(mask)];
    return n;
#endif
  }
  /// Lane l of the mask as bit l.
  static unsigned bits(const Mask& m) {
#if defined(__AVX512F__)
    return static_cast<unsigned>(static_cast<__mmask8>(m));
#elif defined(__AVX__)
    return static_cast<unsigned>(_mm256_movemask_pd(m));
#else
    return static_cast<unsigned>(_mm_movemask_pd(m));
#endif
  }
};

/// Appends in[l] for the set bits l of `mask` (l < 8) to out, in lane order, and
/// returns their number. Reads all 8 entries of in and writes all 8 of out (the ones
/// past the count are overwritten by the next call), so out needs room for 8.
/// AVX-512: vpcompressd; AVX2: a permute from a table, with no branch per lane.
inline unsigned compress_store8(int32_t* out, const int32_t* in, unsigned mask) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(static_cast<__mmask8>(mask), v));
  return static_cast<unsigned>(__builtin_popcount(mask));
#elif defined(__AVX2__)
  const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in));
  const __m256i order =
      _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&detail::compress8_table.lanes[mask])));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_permutevar8x32_epi32(v, order));
  return static_cast<unsigned>(__builtin_popcount(mask));
#else
  unsigned n = 0;
  for (; mask; mask &= mask - 1) out[n++] = in[__builtin_ctz(mask)];
  return n;
#endif
}

/// Asks for the cache lines of rows index[0..n) ahead of their use (a hint: no
/// fault, no effect on results). The pair loops gather rows of particles j that jump
/// around the store, which the hardware prefetchers cannot follow; in a system
/// larger than the last-level cache each such gather otherwise waits for memory.
template <std::size_t Stride>
DILATANT_KERNEL void prefetch_rows(const double* rows, const int32_t* index, std::size_t n) {
  for (std::size_t l = 0; l < n; ++l) __builtin_prefetch(rows + Stride * static_cast<std::size_t>(index[l]));
}

/// Name of the instruction set the kernels were compiled for (recorded in outputs).
inline const char* arch_name() { return xsimd::default_arch::name(); }

}  // namespace dilatant::simd
