# --version for every executable: the git describe is taken at each build (not only at
# configure time), by a script that rewrites the generated file only when it changes.
set(git_describe_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_describe.cpp)
add_custom_target(dilatant_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_describe_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake
  BYPRODUCTS ${git_describe_cpp}
  COMMENT "git describe for --version")

add_library(dilatant_version STATIC version.cpp ${git_describe_cpp})
add_dependencies(dilatant_version dilatant_git_describe)
target_include_directories(dilatant_version PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(dilatant_version PRIVATE DILATANT_VERSION="${PROJECT_VERSION}")
target_link_libraries(dilatant_version PRIVATE dilatant_warnings)
