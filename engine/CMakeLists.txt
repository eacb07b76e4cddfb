add_library(dilatant_engine STATIC
  cell_grid.cpp
  force_task_plan.cpp
  id_index.cpp
  neighbor_list.cpp
  pair_contacts.cpp
  particle_rows.cpp
  particle_store.cpp
  task_time_log.cpp
  simulation.cpp
  triangle_mesh.cpp
  block_finisher.cpp
  integrator.cpp
  wall.cpp
  wall_contacts.cpp)
target_include_directories(dilatant_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dilatant_engine PUBLIC dilatant_common dilatant_kernels TBB::tbb PRIVATE dilatant_warnings)
target_compile_definitions(dilatant_engine PUBLIC DILATANT_VERSION="${PROJECT_VERSION}")
