# Scenario output path against the engine's throughput (issue 3). Built from
# bench/CMakeLists.txt with: add_subdirectory(scenarios)
add_executable(dilatant_scenario_bench output_bench.cpp)
target_link_libraries(dilatant_scenario_bench PRIVATE dilatant_bench_support dilatant_scenario_runner
                      benchmark::benchmark dilatant_warnings)
