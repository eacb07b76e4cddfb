# SIMD instruction set, chosen at configure time (GROMACS's GMX_SIMD idea).
#   native  : whatever the build machine has (default; for local runs)
#   avx512  : x86-64-v4 (AVX-512F/DQ/VL/BW)
#   avx2    : x86-64-v3 (AVX2 + FMA)
#   scalar  : baseline x86-64; xsimd then uses SSE2 batches of 2 doubles
set(DILATANT_SIMD "native" CACHE STRING "SIMD instruction set: native, avx512, avx2 or scalar")
set_property(CACHE DILATANT_SIMD PROPERTY STRINGS native avx512 avx2 scalar)

if(DILATANT_SIMD STREQUAL "native")
  set(DILATANT_ARCH_FLAGS -march=native)
elseif(DILATANT_SIMD STREQUAL "avx512")
  set(DILATANT_ARCH_FLAGS -march=x86-64-v4)
elseif(DILATANT_SIMD STREQUAL "avx2")
  set(DILATANT_ARCH_FLAGS -march=x86-64-v3)
elseif(DILATANT_SIMD STREQUAL "scalar")
  set(DILATANT_ARCH_FLAGS -march=x86-64)
else()
  message(FATAL_ERROR "DILATANT_SIMD='${DILATANT_SIMD}' is not one of native, avx512, avx2, scalar")
endif()

# Bitwise agreement between the scalar reference and the SIMD kernels, and between
# builds, needs the compiler not to fuse a*b+c into FMA on its own.
add_compile_options(${DILATANT_ARCH_FLAGS} -ffp-contract=off)
message(STATUS "dilatant SIMD: ${DILATANT_SIMD} (${DILATANT_ARCH_FLAGS})")
