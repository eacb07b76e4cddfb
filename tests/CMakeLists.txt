include(GoogleTest)
add_executable(engine_tests
  engine/test_smoke.cpp
  engine/test_head_on.cpp
  engine/test_oblique.cpp
  engine/test_resting.cpp
  engine/test_errors.cpp
  engine/test_simd_scalar.cpp
  engine/test_conservation.cpp
  engine/test_determinism.cpp)
target_link_libraries(engine_tests PRIVATE dilatant_engine GTest::gtest_main dilatant_warnings)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)
