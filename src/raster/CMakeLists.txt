# The OpenGL 3.3 rasterizer: EGL (headless) and GLFW (windowed) contexts,
# functions through libepoxy. It sees the scene layer only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 REQUIRED)
lx_layer(lx_raster ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_scene PkgConfig::EPOXY PkgConfig::EGL glfw
  TEST_DEPS lx_image)
# raster_bench.cpp joins the one benchmark binary, which bench/ defines after
# this folder: link the rasterizer into it once the top level is done.
function(lx_raster_link_bench)
  if(TARGET lx_bench)
    target_link_libraries(lx_bench PRIVATE lx_raster)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL lx_raster_link_bench)
