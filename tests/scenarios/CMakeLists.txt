# Scenario layer: config validation (in process) and the executables end to end.
include(GoogleTest)
set(scenario_executables dilatant-shear-cell dilatant-shear-cell-gravity dilatant-chute dilatant-hopper dilatant-box
                         dilatant-to-liggghts)
add_executable(scenario_tests config_test.cpp executables_test.cpp restart_test.cpp lammps_data_test.cpp
                              liggghts_roundtrip_test.cpp slab_profiles_test.cpp disk_full_test.cpp
                              malformed_input_test.cpp resume_safety_test.cpp bed_test.cpp
                              write_failure_test.cpp text_number_test.cpp size_distribution_test.cpp)
target_link_libraries(scenario_tests PRIVATE dilatant_scenario_runner GTest::gtest_main dilatant_warnings)
target_include_directories(scenario_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(scenario_tests ${scenario_executables} dilatant-analyze)
# Fault injection for write_failure_test (LD_PRELOAD: a failing or removed frame file).
add_library(dilatant_write_fault MODULE write_fault.c)
target_link_libraries(dilatant_write_fault PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(scenario_tests dilatant_write_fault)
target_compile_definitions(scenario_tests PRIVATE
  DILATANT_WRITE_FAULT_LIB="$<TARGET_FILE:dilatant_write_fault>"
  DILATANT_BIN_DIR="$<TARGET_FILE_DIR:dilatant-shear-cell>"
  DILATANT_ANALYZE="$<TARGET_FILE:dilatant-analyze>"
  DILATANT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
dilatant_timeout(scenario_timeout 180)
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT ${discovery_timeout} PROPERTIES TIMEOUT ${scenario_timeout})
