# Frame file I/O (docs/frame-format.md): plain structs, HDF5 writer and reader.
add_library(dilatant_io STATIC
  src/hdf5_access.cpp
  src/metadata_io.cpp
  src/frame_index.cpp
  src/viewer_datasets.cpp
  src/space_reservation.cpp
  src/xdmf_sidecar.cpp
  src/frame_writer.cpp
  src/frame_reader.cpp)
target_include_directories(dilatant_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
if(TARGET hdf5::hdf5)
  target_link_libraries(dilatant_io PRIVATE hdf5::hdf5)
else()
  target_include_directories(dilatant_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dilatant_io PRIVATE ${HDF5_C_LIBRARIES})
endif()
target_link_libraries(dilatant_io PUBLIC dilatant_common PRIVATE dilatant_warnings)
