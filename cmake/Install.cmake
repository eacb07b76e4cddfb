# `cmake --install`: the executables, the analysis plot script and Python reader, the
# headers, and the libraries as the CMake package `dilatant` (find_package(dilatant),
# then link dilatant::engine, dilatant::io, dilatant::analysis, ...). docs/install.md.
include(CMakePackageConfigHelpers)

set(dilatant_libraries dilatant_common dilatant_config dilatant_kernels dilatant_engine dilatant_scenarios dilatant_scenario_runner
    dilatant_io dilatant_analysis dilatant_version dilatant_warnings)
foreach(lib ${dilatant_libraries})
  string(REPLACE "dilatant_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

install(TARGETS dilatant-shear-cell dilatant-shear-cell-gravity dilatant-chute dilatant-hopper dilatant-box
                dilatant-analyze dilatant-demo
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${dilatant_libraries} EXPORT dilatantTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Public headers only: each module's dilatant/<module>/ (the headers beside the sources are private).
foreach(dir common/dilatant config/dilatant kernels/dilatant engine/dilatant scenarios/dilatant io/dilatant analysis/dilatant
            version/dilatant)
  install(DIRECTORY ${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
endforeach()

# dilatant-analyze looks for ../share/dilatant/plot_profiles.py next to its bin/.
install(PROGRAMS analysis/plot_profiles.py DESTINATION ${CMAKE_INSTALL_DATADIR}/dilatant)
install(FILES analysis/python/dilatant_frames.py DESTINATION ${CMAKE_INSTALL_DATADIR}/dilatant/python)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/dilatant)
install(EXPORT dilatantTargets NAMESPACE dilatant:: DESTINATION ${config_dir})
configure_package_config_file(cmake/dilatantConfig.cmake.in ${PROJECT_BINARY_DIR}/dilatantConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dilatantConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dilatantConfig.cmake ${PROJECT_BINARY_DIR}/dilatantConfigVersion.cmake
        DESTINATION ${config_dir})
