# `cmake --install BUILD [--prefix DIR]`: the program, the libraries and their public headers, a
# CMake package (find_package(segrheo) gives segrheo::segrheo, segrheo::study,
# segrheo::calibrate and segrheo::dem), the man page and the bash completion.
# tests/install/install_consumer.sh installs into a temporary prefix and builds a project
# against it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(segrheo_lib PROPERTIES EXPORT_NAME segrheo)
set_target_properties(segrheo_study PROPERTIES EXPORT_NAME study)
set_target_properties(segrheo_calibrate PROPERTIES EXPORT_NAME calibrate)
set_target_properties(segrheo_dem PROPERTIES EXPORT_NAME dem)
set_target_properties(segrheo_warnings PROPERTIES EXPORT_NAME warnings)

install(TARGETS segrheo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The static libraries' private dependencies (SUNDIALS, yaml-cpp, ...) are linked by whoever
# links them: segrheoConfig.cmake finds them.
install(TARGETS segrheo_lib segrheo_study segrheo_calibrate segrheo_dem segrheo_warnings
        EXPORT segrheoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/segrheo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT segrheoTargets NAMESPACE segrheo::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/segrheo)

get_property(SEGRHEO_WITH_OPENMP GLOBAL PROPERTY SEGRHEO_WITH_OPENMP)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/segrheoConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/segrheoConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/segrheo)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/segrheoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/segrheoConfig.cmake
              ${PROJECT_BINARY_DIR}/segrheoConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/segrheo)

install(FILES ${PROJECT_SOURCE_DIR}/docs/segrheo.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/completion/segrheo.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME segrheo)
