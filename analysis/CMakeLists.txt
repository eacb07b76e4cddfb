# Analysis stage (issue 4): coarse graining of stored frames, profiles, fits, figures.
add_library(dilatant_analysis STATIC
  src/lucy_line_integral.cpp
  src/cell_list.cpp
  src/cg_frame.cpp
  src/coarse_grainer.cpp
  src/derived_fields.cpp
  src/probe_layout.cpp
  src/profile_columns.cpp
  src/profile_accumulator.cpp
  src/fit_linear_phi.cpp
  src/fit_mu_of_I.cpp
  src/analysis_config.cpp
  src/analyze_file.cpp
  src/analyze.cpp
  src/write_outputs.cpp
  src/profile_h5.cpp
  src/reference_fits.cpp)
target_include_directories(dilatant_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dilatant_analysis PUBLIC dilatant_io Eigen3::Eigen TBB::tbb
                                         PRIVATE tomlplusplus::tomlplusplus dilatant_warnings)
if(TARGET hdf5::hdf5)
  target_link_libraries(dilatant_analysis PRIVATE hdf5::hdf5)
else()
  target_include_directories(dilatant_analysis SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dilatant_analysis PRIVATE ${HDF5_C_LIBRARIES})
endif()

add_executable(dilatant-analyze app/dilatant_analyze.cpp)
target_link_libraries(dilatant-analyze PRIVATE dilatant_analysis CLI11::CLI11 dilatant_version dilatant_warnings)
# The plot script is found next to the sources unless --plot-script says otherwise.
target_compile_definitions(dilatant-analyze PRIVATE
  DILATANT_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_profiles.py")
