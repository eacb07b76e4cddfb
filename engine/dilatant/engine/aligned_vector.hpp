#pragma once
// std::vector with 64-byte aligned storage, so every field array starts on a cache
// line and SIMD loads of the first batch are aligned.
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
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

/// The same storage, but resize() leaves new elements of a trivial type
/// uninitialised: for arrays whose every element the caller writes right after
/// sizing them (the per-slot contact state at a rebuild), where zeroing them first
/// would be a second, serial pass over the memory.
template <class T, std::size_t Alignment = 64>
struct UninitializedAllocator : AlignedAllocator<T, Alignment> {
  using value_type = T;
  UninitializedAllocator() = default;
  template <class U> UninitializedAllocator(const UninitializedAllocator<U, Alignment>&) noexcept {}
  template <class U> struct rebind { using other = UninitializedAllocator<U, Alignment>; };

  template <class U> void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;  // default-initialisation: nothing for a trivial U
  }
  template <class U, class... Args> void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace dilatant
