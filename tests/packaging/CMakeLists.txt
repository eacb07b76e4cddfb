# --version on every executable: "NAME VERSION (git DESCRIBE)", DESCRIBE "unknown" without git.
set(version_executables dilatant-shear-cell dilatant-shear-cell-gravity dilatant-chute dilatant-hopper dilatant-box
    dilatant-analyze dilatant-demo)
if(DILATANT_BUILD_BENCH)
  list(APPEND version_executables dilatant_bench dilatant-export-bed dilatant-bench-workload dilatant_analysis_bench
       dilatant_scenario_bench)
endif()
foreach(exe ${version_executables})
  add_test(NAME version_${exe} COMMAND ${exe} --version)
  set_tests_properties(version_${exe} PROPERTIES
                       PASS_REGULAR_EXPRESSION "^${exe} ${PROJECT_VERSION} \\(git [^)]+\\)\n$")
endforeach()

# The install and the exported CMake package, used from outside the tree (a few seconds:
# the consumer's one file is compiled without optimisation).
dilatant_timeout(packaging_timeout 300)
add_test(NAME packaging_install_and_consume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(packaging_install_and_consume PROPERTIES TIMEOUT ${packaging_timeout})

# A tree without git (a release tarball): the describe is "unknown", not an error.
set(no_git ${CMAKE_CURRENT_BINARY_DIR}/no-git)
add_test(NAME version_without_git
         COMMAND bash -c "rm -rf '${no_git}' && mkdir -p '${no_git}' && \
'${CMAKE_COMMAND}' -DSOURCE_DIR='${no_git}' -DOUT='${no_git}/git_describe.cpp' \
-P '${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake' && grep -q 'return \"unknown\";' '${no_git}/git_describe.cpp'")
