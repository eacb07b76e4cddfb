add_library(dilatant_scenarios STATIC
  lammps_dump.cpp
  packing.cpp
  sheared_bed.cpp)
target_include_directories(dilatant_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dilatant_scenarios PUBLIC dilatant_engine PRIVATE dilatant_warnings)

add_executable(dilatant-demo demo_main.cpp)
target_link_libraries(dilatant-demo PRIVATE dilatant_scenarios CLI11::CLI11 dilatant_warnings)
