include(GoogleTest)
# Sanitizer builds (scripts/sanitize.sh) run several times slower: every TIMEOUT set in
# tests/ is multiplied by this factor.
set(DILATANT_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's TIMEOUT (sanitizer builds)")
if(NOT DILATANT_TEST_TIMEOUT_SCALE MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "DILATANT_TEST_TIMEOUT_SCALE='${DILATANT_TEST_TIMEOUT_SCALE}' is not a whole number >= 1")
endif()
# dilatant_timeout(VAR SECONDS): VAR = SECONDS scaled for this build.
function(dilatant_timeout var seconds)
  math(EXPR scaled "${seconds} * ${DILATANT_TEST_TIMEOUT_SCALE}")
  set(${var} ${scaled} PARENT_SCOPE)
endfunction()
dilatant_timeout(discovery_timeout 60)
add_executable(engine_tests
  engine/smoke_test.cpp
  engine/head_on_test.cpp
  engine/oblique_test.cpp
  engine/resting_test.cpp
  engine/errors_test.cpp
  engine/simd_scalar_test.cpp
  engine/conservation_test.cpp
  engine/determinism_test.cpp
  engine/moving_wall_test.cpp
  engine/neighbor_list_test.cpp
  engine/carry_histories_test.cpp
  engine/wall_list_test.cpp
  engine/kinematic_control_test.cpp
  engine/checkpoint_validation_test.cpp
  engine/id_index_test.cpp
  engine/contact_sources_test.cpp
  engine/task_time_log_test.cpp)
target_link_libraries(engine_tests PRIVATE dilatant_engine GTest::gtest_main dilatant_warnings)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT ${discovery_timeout})

# Golden runs of LIGGGHTS 3.8 (committed data, so LIGGGHTS need not be installed).
add_executable(liggghts_agreement_tests liggghts/liggghts_agreement_test.cpp)
target_link_libraries(liggghts_agreement_tests PRIVATE dilatant_scenarios GTest::gtest_main dilatant_warnings)
target_compile_definitions(liggghts_agreement_tests PRIVATE DILATANT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(liggghts_agreement_tests DISCOVERY_TIMEOUT ${discovery_timeout})

add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(scenarios)
add_subdirectory(reproduction)
add_subdirectory(python)
add_subdirectory(packaging)
