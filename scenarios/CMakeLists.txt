# scenarios/ holds two libraries, split by what they need (ARCHITECTURE.md):
#  dilatant_scenarios        building blocks on the engine only: packings, particle-wall
#                            beds, LAMMPS dump and data files (demo, to-liggghts, bench)
#  dilatant_scenario_runner  the Scenario interface, the runner and the study's
#                            geometries, on config/ and io/ too (the *_main.cpp programs)
add_library(dilatant_scenarios STATIC
  lammps_data.cpp
  lammps_dump.cpp
  packing.cpp
  size_distribution.cpp
  stop_request.cpp
  sheared_bed.cpp)
target_include_directories(dilatant_scenarios PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dilatant_scenarios PUBLIC dilatant_engine PRIVATE dilatant_warnings)

add_executable(dilatant-demo demo_main.cpp)
target_link_libraries(dilatant-demo PRIVATE dilatant_scenarios CLI11::CLI11 dilatant_version dilatant_warnings)

# The scenario layer: runner, run state and outputs, the study's geometries (docs/scenarios.md).
add_library(dilatant_scenario_runner STATIC
  run_parameters.cpp
  run_state.cpp
  frame_capture.cpp
  series_file.cpp
  slab_profiles.cpp
  progress.cpp
  bed_file.cpp
  runner.cpp
  cell_parameters.cpp
  floating_wall.cpp
  particle_wall_cell.cpp
  hopper.cpp
  box.cpp)
target_link_libraries(dilatant_scenario_runner
  PUBLIC dilatant_scenarios dilatant_config dilatant_io
  PRIVATE CLI11::CLI11 dilatant_version dilatant_warnings)

foreach(scenario shear_cell shear_cell_gravity chute hopper box)
  string(REPLACE "_" "-" exe "dilatant-${scenario}")
  add_executable(${exe} ${scenario}_main.cpp)
  target_link_libraries(${exe} PRIVATE dilatant_scenario_runner dilatant_warnings)
endforeach()

# A LIGGGHTS data file from any frame of frames.h5 or a dump (docs/scenarios.md).
add_executable(dilatant-to-liggghts to_liggghts_main.cpp)
target_link_libraries(dilatant-to-liggghts PRIVATE dilatant_scenarios dilatant_io CLI11::CLI11 dilatant_warnings)
