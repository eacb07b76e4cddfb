# Header-only contact laws and the SIMD compatibility layer. No TBB here:
# kernels compute, the engine schedules.
add_library(dilatant_kernels INTERFACE)
target_include_directories(dilatant_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dilatant_kernels INTERFACE xsimd)
