# The CPU Monte Carlo ray tracer on Embree 3 and TBB. It sees the scene layer only.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
lx_layer(lx_trace ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_scene embree TBB::tbb OpenEXR::OpenEXR
  TEST_DEPS lx_image)

# bench/CMakeLists.txt globs trace_bench.cpp into lx_bench but links only the
# format and vfs layers; link this layer once that target exists (the top
# directory creates it after this one).
function(lx_trace_link_bench)
  if(TARGET lx_bench)
    target_link_libraries(lx_bench PRIVATE lx_trace)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL lx_trace_link_bench)

# sqrt without the errno branch: the sampling code takes many square roots
# of values it has already clamped to be non-negative.
target_compile_options(lx_trace PRIVATE -fno-math-errno)
