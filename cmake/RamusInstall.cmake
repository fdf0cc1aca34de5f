# `cmake --install build --prefix PREFIX`: the libraries' headers (include/ramus/...), the static
# libraries (SPIR-V and assets embedded in them) and a CMake package, so that
# find_package(ramus CONFIG REQUIRED) gives ramus::geometry, ramus::engine and ramus::frame
# (examples/cpp builds against it). Not in sanitizer or fuzz builds.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RAMUS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ramus)
set(ramus_installed_targets ramus_common ramus_warnings ramus_sanitizers ramus_geometry
    ramus_shaders ramus_engine ramus_passes ramus_assets_data ramus_assets ramus_frame)
foreach(t IN LISTS ramus_installed_targets)
    string(REGEX REPLACE "^ramus_" "" exported ${t})
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${exported})
endforeach()
install(TARGETS ${ramus_installed_targets} EXPORT ramusTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ramus)
foreach(dir geometry engine passes shaders assets)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ramus/${dir}
        FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT ramusTargets NAMESPACE ramus:: DESTINATION ${RAMUS_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ramusConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/ramusConfig.cmake INSTALL_DESTINATION ${RAMUS_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ramusConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ramusConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/ramusConfigVersion.cmake DESTINATION ${RAMUS_INSTALL_CMAKEDIR})
if(TARGET ramus_python)
    # The module beside the libraries; PYTHONPATH=PREFIX/lib/python3/dist-packages imports it.
    install(TARGETS ramus_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
    install(FILES ${PROJECT_SOURCE_DIR}/python/ramus.pyi
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
endif()
