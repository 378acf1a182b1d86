# The CPU Monte Carlo ray tracer on Embree 3 and TBB. It sees the scene layer only.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
lx_layer(lx_trace ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_scene embree TBB::tbb OpenEXR::OpenEXR
  TEST_DEPS lx_image)


# sqrt without the errno branch: the sampling code takes many square roots
# of values it has already clamped to be non-negative.
target_compile_options(lx_trace PRIVATE -fno-math-errno)
