# Install rules: headers, the library, the oracle (when built), CMake package
# config (find_package(clipkit)) and a pkg-config file.
include(CMakePackageConfigHelpers)

install(DIRECTORY include/clipkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_clipkit_targets clipkit)
if(TARGET clipkit_testing)
  list(APPEND _clipkit_targets clipkit_testing)
  set_target_properties(clipkit_testing PROPERTIES EXPORT_NAME testing)  # clipkit::testing
endif()
if(TARGET clipkit_oracle)
  list(APPEND _clipkit_targets clipkit_oracle)
  set_target_properties(clipkit_oracle PROPERTIES EXPORT_NAME oracle)  # clipkit::oracle
  install(DIRECTORY oracle/include/clipkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
if(TARGET clipkit_c)
  list(APPEND _clipkit_targets clipkit_c)
  set_target_properties(clipkit_c PROPERTIES EXPORT_NAME c)  # clipkit::c
endif()
install(TARGETS ${_clipkit_targets} EXPORT clipkitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT clipkitTargets NAMESPACE clipkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clipkit)
configure_package_config_file(cmake/clipkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/clipkitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clipkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/clipkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/clipkitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/clipkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clipkit)
# The static library's io/image objects need libpng.
set(CLIPKIT_PC_PNG "")
if(CLIPKIT_WITH_IO)
  set(CLIPKIT_PC_PNG " libpng")
endif()
# The .pc file finds the prefix relative to itself, so `cmake --install --prefix` works.
file(RELATIVE_PATH CLIPKIT_PC_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(cmake/clipkit.pc.in ${CMAKE_CURRENT_BINARY_DIR}/clipkit.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/clipkit.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(TARGET clipkit_c)
  configure_file(cmake/clipkit-c.pc.in ${CMAKE_CURRENT_BINARY_DIR}/clipkit-c.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/clipkit-c.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
