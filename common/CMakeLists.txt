# The lowest layer: header-only, standard library only, includable by every module
# (the counter RNG, constants, the vector type, text numbers, the error hierarchy).
add_library(dilatant_common INTERFACE)
target_include_directories(dilatant_common INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
