# The OpenGL 3.3 rasterizer: EGL (headless) and GLFW (windowed) contexts,
# functions through libepoxy. It sees the scene layer only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 REQUIRED)
lx_layer(lx_raster ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_scene PkgConfig::EPOXY PkgConfig::EGL glfw
  TEST_DEPS lx_image)
