include(GoogleTest)
add_executable(dilatant_io_tests frame_roundtrip_test.cpp frame_errors_test.cpp h5py_compat_test.cpp viewer_datasets_test.cpp
  frame_space_test.cpp)
target_link_libraries(dilatant_io_tests PRIVATE dilatant_io GTest::gtest_main dilatant_warnings)
if(TARGET hdf5::hdf5)
  target_link_libraries(dilatant_io_tests PRIVATE hdf5::hdf5)
else()
  target_include_directories(dilatant_io_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dilatant_io_tests PRIVATE ${HDF5_C_LIBRARIES})
endif()
# viewer_datasets_test reads io's private header viewer_datasets.hpp.
target_include_directories(dilatant_io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/io)  # the private headers
gtest_discover_tests(dilatant_io_tests DISCOVERY_TIMEOUT ${discovery_timeout})
