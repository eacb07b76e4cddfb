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
  src/fit_mu_of_I.cpp)
target_include_directories(dilatant_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dilatant_analysis PUBLIC dilatant_io Eigen3::Eigen TBB::tbb PRIVATE dilatant_warnings)
