#pragma once
// std::vector with 64-byte aligned storage, so every field array starts on a cache
// line and SIMD loads of the first batch are aligned.
#include <cstddef>
#include <new>
#include <vector>

namespace dilatant {

template <class T, std::size_t Alignment = 64>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U> AlignedAllocator(const AlignedAllocator<U, Alignment>&) noexcept {}
  template <class U> struct rebind { using other = AlignedAllocator<U, Alignment>; };

  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{Alignment}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{Alignment}); }
  bool operator==(const AlignedAllocator&) const noexcept { return true; }
  bool operator!=(const AlignedAllocator&) const noexcept { return false; }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

}  // namespace dilatant
