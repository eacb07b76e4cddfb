# Benchmarks (issue 2): Google Benchmark suite, the LIGGGHTS comparison tools.
# The settled 7400-particle bed and the workloads' steady states are cached here on first use
# (override: $DILATANT_BENCH_CACHE for the bed, $DILATANT_BENCH_CACHE_DIR for the workloads).
set(DILATANT_BENCH_CACHE_DIR ${CMAKE_BINARY_DIR}/bench-cache)

add_library(dilatant_bench_support STATIC bench_support.cpp workloads.cpp)
target_include_directories(dilatant_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dilatant_bench_support PUBLIC dilatant_scenarios dilatant_scenario_runner dilatant_version
                      PRIVATE dilatant_warnings)
target_compile_definitions(dilatant_bench_support PRIVATE DILATANT_BENCH_CACHE_DIR="${DILATANT_BENCH_CACHE_DIR}")

add_executable(dilatant_bench bench_main.cpp)
target_link_libraries(dilatant_bench PRIVATE dilatant_bench_support benchmark::benchmark dilatant_warnings)

add_executable(dilatant-export-bed export_bed.cpp)
target_link_libraries(dilatant-export-bed PRIVATE dilatant_bench_support CLI11::CLI11 dilatant_warnings)

# The real workloads' cached states (bench/workloads.hpp): prepare ahead, export for LIGGGHTS.
add_executable(dilatant-bench-workload workload_tool.cpp)
target_link_libraries(dilatant-bench-workload PRIVATE dilatant_bench_support CLI11::CLI11 dilatant_warnings)

# A cache line's round trip between two CPUs (compare_workloads.sh reports it).
find_package(Threads REQUIRED)
add_executable(dilatant-core-latency core_latency.cpp)
target_link_libraries(dilatant-core-latency PRIVATE Threads::Threads dilatant_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/CMakeLists.txt)
  add_subdirectory(analysis)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/CMakeLists.txt)
  add_subdirectory(scenarios)
endif()

# One benchmark, once, under ctest: the benchmarks' bed cache is written and read back
# (a dump the reader refuses, such as the masses of 0 it once held, fails here rather
# than in a comparison run), and a pair pass runs. About 15 s when the cache is new.
if(DILATANT_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND dilatant_bench --benchmark_filter=^BM_PairKernel/hooke/simd/threads:1
                                    --benchmark_min_time=0.01)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 600)
  # The latency probe measures a line passed between two CPUs, and refuses one CPU
  # twice (both threads would spin on it, timing the scheduler instead).
  add_test(NAME core_latency_refuses_one_cpu COMMAND dilatant-core-latency 0 0)
  set_tests_properties(core_latency_refuses_one_cpu PROPERTIES WILL_FAIL TRUE)
  cmake_host_system_information(RESULT DILATANT_LOGICAL_CORES QUERY NUMBER_OF_LOGICAL_CORES)
  if(DILATANT_LOGICAL_CORES GREATER 1)
    add_test(NAME core_latency_smoke COMMAND dilatant-core-latency 0 1 1000)
    set_tests_properties(core_latency_smoke PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "ns one way")
  endif()
endif()
