# Google Benchmark timings of the analysis stage (docs/analysis.md records the results).
add_executable(dilatant_analysis_bench coarse_grain_bench.cpp synthetic_granular_frame.cpp)
target_link_libraries(dilatant_analysis_bench PRIVATE dilatant_analysis dilatant_version benchmark::benchmark dilatant_warnings)
