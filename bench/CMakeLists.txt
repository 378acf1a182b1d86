# One benchmark binary; each *_bench.cpp beside its code (or here) adds to it.
file(GLOB_RECURSE bench_srcs CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*_bench.cpp ${PROJECT_SOURCE_DIR}/bench/*_bench.cpp)
if(bench_srcs)
  # Built by `make bench` only, so that `make test` does not compile it.
  add_executable(lx_bench EXCLUDE_FROM_ALL ${bench_srcs})
  target_link_libraries(lx_bench PRIVATE lx_raster lx_trace lx_gltf lx_tes3 lx_sample lx_vfs lx_formats lx_core benchmark::benchmark_main lx_squish nlohmann_json::nlohmann_json)
  # apps/ for lx/xvfb_test_util.h: view_bench.cpp runs lx view under an Xvfb as the window tests do.
  target_include_directories(lx_bench PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps)
  # Benchmarks on real files find realdata beside the checkout, as the tests do.
  target_compile_definitions(lx_bench PRIVATE LX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(bench_srcs AND TARGET lx)
  # map_bench.cpp and view_bench.cpp run the lx binary (its own process: peak memory, exit code, a window).
  add_dependencies(lx_bench lx)
  target_compile_definitions(lx_bench PRIVATE LX_BINARY="$<TARGET_FILE:lx>")
endif()
