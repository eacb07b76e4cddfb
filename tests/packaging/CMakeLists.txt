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
