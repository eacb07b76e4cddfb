# libFuzzer targets (clang only; scripts/fuzz.sh builds them in their own build
# directory with -fsanitize=fuzzer,address,undefined and runs each for a bounded time).
foreach(target fuzz_config fuzz_dump fuzz_data_file fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dilatant_scenario_runner)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# dilatant-analyze's options (the TOML file and the command line).
add_executable(fuzz_analysis_options fuzz_analysis_options.cpp)
target_link_libraries(fuzz_analysis_options PRIVATE dilatant_analyze_options)
target_link_options(fuzz_analysis_options PRIVATE -fsanitize=fuzzer)
