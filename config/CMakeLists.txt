# The configuration schema (docs/scenarios.md "Configuration"): typed keys with units,
# defaults and ranges, read from TOML files and --set. The scenarios and the analysis
# both declare their keys in it; it knows neither.
add_library(dilatant_config STATIC config.cpp)
target_include_directories(dilatant_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dilatant_config PUBLIC dilatant_common PRIVATE tomlplusplus::tomlplusplus dilatant_warnings)
