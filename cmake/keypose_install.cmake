# What `cmake --install` puts in the prefix: the libraries of keypose_add_library() with their
# headers, the `keypose` tool, its Assimp plugin (lib/keypose/), and the CMake package (keyposeConfig.cmake, its version file and
# the exported targets keypose::core, keypose::readers, ...), so that a project can say
#   find_package(keypose 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE keypose::readers)
# tests/package_consumer/ is such a project, built against an install by a CTest.
include(CMakePackageConfigHelpers)

get_property(keypose_libraries GLOBAL PROPERTY KEYPOSE_LIBRARIES)
set(keypose_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/keypose)

install(TARGETS ${keypose_libraries} keypose
  EXPORT keypose-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The Assimp plugin, where keypose::readers looks for it (src/readers/assimp_loader.cpp).
install(TARGETS keypose_assimp LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/keypose)
install(EXPORT keypose-targets
  NAMESPACE keypose::
  FILE keyposeTargets.cmake
  DESTINATION ${keypose_cmake_dir})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/keyposeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/keyposeConfig.cmake
  INSTALL_DESTINATION ${keypose_cmake_dir})
# 0.x: a new minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/keyposeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/keyposeConfig.cmake ${PROJECT_BINARY_DIR}/keyposeConfigVersion.cmake
  DESTINATION ${keypose_cmake_dir})
