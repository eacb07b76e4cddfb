#pragma once
// Three-component vector over a scalar or a SIMD batch; just enough algebra for
// contact laws. Vec3d is the engine's, the scenarios' and the configuration's
// vector, here so that a header needing a vector includes no particle store.
namespace dilatant {

template <class T>
struct Vec3 {
  T x, y, z;
};

template <class T> inline Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
// Negation as T(-1) * x: an exact sign flip, also of zeros (xsimd 8.1's unary minus
// on AVX-512 computes 0 - x, which does not flip +0).
template <class T> inline Vec3<T> operator-(const Vec3<T>& a) { return {T(-1.0) * a.x, T(-1.0) * a.y, T(-1.0) * a.z}; }
template <class T> inline Vec3<T> operator*(const T& s, const Vec3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> inline T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

using Vec3d = Vec3<double>;

}  // namespace dilatant
