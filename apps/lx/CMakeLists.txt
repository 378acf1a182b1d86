# The lx tool: every subcommand lives in lx_cli so that tests can run it
# in-process; main.cpp only forwards argv.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_srcs EXCLUDE REGEX "(_test|main)\\.cpp$")
add_library(lx_cli STATIC ${cli_srcs})
target_include_directories(lx_cli PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps)
target_compile_definitions(lx_cli PRIVATE LX_DEFAULT_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample" LX_VERSION="${PROJECT_VERSION}")
target_link_libraries(lx_cli PUBLIC lx_raster lx_trace lx_gltf lx_tes3 lx_sample lx_vfs lx_formats lx_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)

# CLI11 and nlohmann_json dominate the compile time of every command file.
target_precompile_headers(lx_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)

add_executable(lx main.cpp)
target_link_libraries(lx PRIVATE lx_cli)

file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(cli_tests)
  add_executable(lx_cli_tests ${cli_tests})
  target_link_libraries(lx_cli_tests PRIVATE lx_cli GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(lx_cli_tests PRIVATE LX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_precompile_headers(lx_cli_tests PRIVATE <gtest/gtest.h> <CLI/CLI.hpp> <nlohmann/json.hpp>)
  gtest_discover_tests(lx_cli_tests DISCOVERY_TIMEOUT 60)
endif()
