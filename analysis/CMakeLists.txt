# Analysis stage (issue 4): coarse graining of stored frames, profiles, fits, figures.
add_library(dilatant_analysis STATIC
  lucy_line_integral.cpp
  cell_list.cpp
  cg_frame.cpp
  coarse_grainer.cpp
  derived_fields.cpp
  probe_layout.cpp
  profile_columns.cpp
  profile_accumulator.cpp
  fit_linear_phi.cpp
  fit_mu_of_I.cpp
  fit_status.cpp
  analysis_config.cpp
  analysis_keys.cpp
  analyze_file.cpp
  liggghts_dump_source.cpp
  analyze.cpp
  write_outputs.cpp
  profile_h5.cpp
  reference_fits.cpp)
target_include_directories(dilatant_analysis PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dilatant_analysis PUBLIC dilatant_config dilatant_io Eigen3::Eigen TBB::tbb
                                         PRIVATE nlohmann_json::nlohmann_json dilatant_warnings)
if(TARGET hdf5::hdf5)
  target_link_libraries(dilatant_analysis PRIVATE hdf5::hdf5)
else()
  target_include_directories(dilatant_analysis SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dilatant_analysis PRIVATE ${HDF5_C_LIBRARIES})
endif()

# The command line's options, apart from main() for the fuzz target (fuzz/); its
# header is beside the sources (private: it is no part of the installed API).
add_library(dilatant_analyze_options STATIC analyze_options.cpp)
target_link_libraries(dilatant_analyze_options PUBLIC dilatant_analysis CLI11::CLI11 PRIVATE dilatant_warnings)

add_executable(dilatant-analyze analyze_main.cpp)
target_link_libraries(dilatant-analyze PRIVATE dilatant_analyze_options dilatant_version dilatant_warnings)
# The plot script is found relative to the executable, in ../share/dilatant/ (the
# install prefix's, or the build tree's copy made here), unless --plot-script says otherwise.
configure_file(plot_profiles.py ${PROJECT_BINARY_DIR}/share/dilatant/plot_profiles.py COPYONLY)
configure_file(python/dilatant_frames.py ${PROJECT_BINARY_DIR}/share/dilatant/python/dilatant_frames.py COPYONLY)
