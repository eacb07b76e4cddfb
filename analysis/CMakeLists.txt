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
  src/fit_status.cpp
  src/analysis_config.cpp
  src/analyze_file.cpp
  src/liggghts_dump_source.cpp
  src/analyze.cpp
  src/write_outputs.cpp
  src/profile_h5.cpp
  src/reference_fits.cpp)
target_include_directories(dilatant_analysis PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dilatant_analysis PUBLIC dilatant_io Eigen3::Eigen TBB::tbb
                                         PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json dilatant_warnings)
if(TARGET hdf5::hdf5)
  target_link_libraries(dilatant_analysis PRIVATE hdf5::hdf5)
else()
  target_include_directories(dilatant_analysis SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dilatant_analysis PRIVATE ${HDF5_C_LIBRARIES})
endif()

# The command line's options, apart from main() for the fuzz target (fuzz/).
add_library(dilatant_analyze_options STATIC app/analyze_options.cpp)
target_include_directories(dilatant_analyze_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(dilatant_analyze_options PUBLIC dilatant_analysis CLI11::CLI11 PRIVATE dilatant_warnings)

add_executable(dilatant-analyze app/dilatant_analyze.cpp)
target_link_libraries(dilatant-analyze PRIVATE dilatant_analyze_options dilatant_version dilatant_warnings)
# The plot script is found relative to the executable, in ../share/dilatant/ (the
# install prefix's, or the build tree's copy made here), unless --plot-script says otherwise.
configure_file(plot_profiles.py ${PROJECT_BINARY_DIR}/share/dilatant/plot_profiles.py COPYONLY)
configure_file(python/dilatant_frames.py ${PROJECT_BINARY_DIR}/share/dilatant/python/dilatant_frames.py COPYONLY)
