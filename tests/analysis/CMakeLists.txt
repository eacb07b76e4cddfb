include(GoogleTest)
add_executable(dilatant_analysis_tests
  lucy_kernel_test.cpp
  volume_fraction_test.cpp
  strain_rate_test.cpp
  momentum_balance_test.cpp
  virial_pressure_test.cpp
  determinism_test.cpp
  fits_test.cpp
  pipeline_test.cpp
  reference_fits_test.cpp
  liggghts_input_test.cpp
  probe_layout_test.cpp
  analysis_keys_test.cpp)
target_link_libraries(dilatant_analysis_tests PRIVATE dilatant_analysis nlohmann_json::nlohmann_json GTest::gtest_main
                                               dilatant_warnings)
target_include_directories(dilatant_analysis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dilatant_analysis_tests PRIVATE DILATANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dilatant_analysis_tests DISCOVERY_TIMEOUT ${discovery_timeout})

# dilatant-analyze's options, in process.
add_executable(dilatant_analysis_options_tests options_test.cpp)
target_link_libraries(dilatant_analysis_options_tests PRIVATE dilatant_analyze_options GTest::gtest_main dilatant_warnings)
gtest_discover_tests(dilatant_analysis_options_tests DISCOVERY_TIMEOUT ${discovery_timeout})

# Runs the executable (and the plot script when matplotlib is there).
add_executable(dilatant_analysis_cli_tests cli_test.cpp)
target_link_libraries(dilatant_analysis_cli_tests PRIVATE dilatant_analysis GTest::gtest_main dilatant_warnings)
target_include_directories(dilatant_analysis_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dilatant_analysis_cli_tests PRIVATE DILATANT_ANALYZE="$<TARGET_FILE:dilatant-analyze>")
add_dependencies(dilatant_analysis_cli_tests dilatant-analyze)
gtest_discover_tests(dilatant_analysis_cli_tests DISCOVERY_TIMEOUT ${discovery_timeout})

dilatant_timeout(plot_timeout 60)
# The figures show each fit's status (skipped, exit 77, without matplotlib).
add_test(NAME analysis_plot_status
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_status_test.py
                 ${PROJECT_SOURCE_DIR}/analysis/plot_profiles.py ${CMAKE_CURRENT_BINARY_DIR}/plot_status_out)
set_tests_properties(analysis_plot_status PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${plot_timeout})
