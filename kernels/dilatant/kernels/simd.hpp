#pragma once
// The one place that knows the xsimd 8.1 API. Kernels are templates over T, where
// T is double (the scalar reference) or Batch; the overloads below give both the
// same vocabulary so a contact law is written once.
#include <cmath>
#include <cstdint>

#include <xsimd/xsimd.hpp>

namespace dilatant::simd {

using Batch = xsimd::batch<double>;
using IndexBatch = xsimd::batch<int64_t>;
using Mask = Batch::batch_bool_type;
inline constexpr std::size_t width = Batch::size;

// ---- scalar reference -------------------------------------------------------
inline double sqrt(double x) { return std::sqrt(x); }
inline double abs(double x) { return std::fabs(x); }
inline double nearest(double x) { return std::nearbyint(x); }
inline double max(double a, double b) { return a > b ? a : b; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline double load(const double* p) { return *p; }
inline void store(double* p, double v) { *p = v; }
inline double gather(const double* base, int64_t index) { return base[index]; }
inline bool any(bool m) { return m; }

// ---- SIMD batches -----------------------------------------------------------
inline Batch sqrt(const Batch& x) { return xsimd::sqrt(x); }
inline Batch abs(const Batch& x) { return xsimd::abs(x); }
inline Batch nearest(const Batch& x) { return xsimd::nearbyint(x); }
inline Batch max(const Batch& a, const Batch& b) { return xsimd::select(a > b, a, b); }
inline Batch select(const Mask& m, const Batch& a, const Batch& b) { return xsimd::select(m, a, b); }
inline bool any(const Mask& m) { return xsimd::any(m); }

template <class T> struct Lanes;
template <> struct Lanes<double> {
  static constexpr std::size_t count = 1;
  using Index = int64_t;
  static double load(const double* p) { return *p; }
  static void store(double* p, double v) { *p = v; }
  static Index load_index(const int64_t* p) { return *p; }
  static double gather(const double* base, Index i) { return base[i]; }
  static double broadcast(double v) { return v; }
};
template <> struct Lanes<Batch> {
  static constexpr std::size_t count = width;
  using Index = IndexBatch;
  static Batch load(const double* p) { return Batch::load_unaligned(p); }
  static void store(double* p, const Batch& v) { v.store_unaligned(p); }
  static Index load_index(const int64_t* p) { return IndexBatch::load_unaligned(p); }
  static Batch gather(const double* base, const Index& i) { return Batch::gather(base, i); }
  static Batch broadcast(double v) { return Batch(v); }
};

/// Name of the instruction set the kernels were compiled for (recorded in outputs).
inline const char* arch_name() { return xsimd::default_arch::name(); }

}  // namespace dilatant::simd
