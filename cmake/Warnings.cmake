# One interface target that carries the project's warning flags.
add_library(dilatant_warnings INTERFACE)
target_compile_options(dilatant_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wconversion -Wno-sign-conversion
  -Wnull-dereference -Wdouble-promotion -Wformat=2)
# GCC 12's own AVX-512 intrinsic headers trip -W(maybe-)uninitialized on gathers
# (_mm512_undefined_pd, GCC bug 105593, fixed in GCC 13): silence just those there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(dilatant_warnings INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized)
endif()
