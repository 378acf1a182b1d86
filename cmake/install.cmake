# cmake --install: lx, every layer's static library and its headers, and a
# CMake package (find_package(lxengine) gives lxengine::core, ::esm, ...,
# ::engine) and a pkg-config file (lxengine.pc) for everyone else. The
# layers are static, so their link interfaces name the Debian libraries
# they need; lxengineConfig.cmake finds those again (find_dependency).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lxengine)
set_target_properties(lx_formats PROPERTIES EXPORT_NAME formats)
set_target_properties(lx_squish PROPERTIES EXPORT_NAME squish)
add_library(lxengine::formats ALIAS lx_formats)
get_property(lx_layers GLOBAL PROPERTY LX_LAYERS)

install(TARGETS ${lx_layers} lx_formats lx_squish EXPORT lxengineTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lxengine)
install(TARGETS lx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every layer's headers, as they are included in the tree ("tes3/world.h").
# Test helpers are headers too but belong to the tests.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lxengine
  FILES_MATCHING PATTERN "*.h"
  PATTERN "*_test_util.h" EXCLUDE PATTERN "*_for_tests.h" EXCLUDE PATTERN "test_support.h" EXCLUDE)
install(EXPORT lxengineTargets NAMESPACE lxengine:: DESTINATION ${LX_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/package/lxengineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lxengineConfig.cmake INSTALL_DESTINATION ${LX_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lxengineConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lxengineConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lxengineConfigVersion.cmake
  DESTINATION ${LX_CMAKE_DIR})

# pkg-config: the layers from the top down (static libraries are linked in
# that order), then what they need.
set(lx_pc_libs)
foreach(l engine gltf map raster trace tes3 sample vfs image nif bsa esm scene core)
  string(APPEND lx_pc_libs " -llx_${l}")
endforeach()
file(RELATIVE_PATH lx_pc_up /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(${PROJECT_SOURCE_DIR}/cmake/package/lxengine.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lxengine.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lxengine.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
