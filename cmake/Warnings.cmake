# One interface target that carries the project's warning flags.
add_library(dilatant_warnings INTERFACE)
target_compile_options(dilatant_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wconversion -Wno-sign-conversion
  -Wnull-dereference -Wdouble-promotion -Wformat=2)
