# Frame file I/O (docs/frame-format.md): plain structs, HDF5 writer and reader.
add_library(dilatant_io STATIC
  hdf5_access.cpp
  metadata_io.cpp
  frame_index.cpp
  viewer_datasets.cpp
  space_reservation.cpp
  write_failure.cpp
  frame_rebuild.cpp
  xdmf_sidecar.cpp
  frame_writer.cpp
  frame_reader.cpp)
# Public headers in dilatant/io/; the private ones beside the sources.
target_include_directories(dilatant_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(TARGET hdf5::hdf5)
  target_link_libraries(dilatant_io PRIVATE hdf5::hdf5)
else()
  target_include_directories(dilatant_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dilatant_io PRIVATE ${HDF5_C_LIBRARIES})
endif()
target_link_libraries(dilatant_io PUBLIC dilatant_common PRIVATE dilatant_warnings)
