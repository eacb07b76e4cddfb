# Header-only contact laws and the SIMD compatibility layer. No TBB here:
# kernels compute, the engine schedules.
add_library(dilatant_kernels INTERFACE)
target_include_directories(dilatant_kernels INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# An installed consumer compiles these headers too: same instruction set, no FMA
# contraction, or its kernels would not be this build's (cmake/SimdArch.cmake).
target_compile_options(dilatant_kernels INTERFACE $<INSTALL_INTERFACE:${DILATANT_ARCH_FLAGS};-ffp-contract=off>)
target_link_libraries(dilatant_kernels INTERFACE dilatant_common xsimd)
