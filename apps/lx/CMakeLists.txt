# The lx tool: every subcommand lives in lx_cli so that tests can run it
# in-process; main.cpp only forwards argv.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_srcs EXCLUDE REGEX "(_test|main)\\.cpp$")
# The map viewer's files and Leaflet, built into lx (web_assets.h). Leaflet
# comes from npm (tools/web, installed by make deps); without it the viewer
# is left out and lx map says why.
set(web_dir ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(leaflet_dir ${PROJECT_SOURCE_DIR}/tools/web/node_modules/leaflet/dist)
set(web_files)
set(web_deps ${PROJECT_SOURCE_DIR}/cmake/embed.cmake)
if(EXISTS ${leaflet_dir}/leaflet.js AND EXISTS ${web_dir}/index.html)
  file(GLOB leaflet_images ${leaflet_dir}/images/*.png)
  foreach(f index.html lxmap.js lxmap.css)
    list(APPEND web_files "${f}|${web_dir}/${f}")
    list(APPEND web_deps ${web_dir}/${f})
  endforeach()
  foreach(f leaflet.js leaflet.css)
    list(APPEND web_files "leaflet/${f}|${leaflet_dir}/${f}")
    list(APPEND web_deps ${leaflet_dir}/${f})
  endforeach()
  foreach(f ${leaflet_images})
    get_filename_component(n ${f} NAME)
    list(APPEND web_files "leaflet/images/${n}|${f}")
    list(APPEND web_deps ${f})
  endforeach()
else()
  message(WARNING "Leaflet is not in tools/web/node_modules (run make deps): lx map will write no index.html")
endif()
string(REPLACE ";" "\n" web_list "${web_files}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/web_assets.txt.new "${web_list}\n")
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/web_assets.txt.new ${CMAKE_CURRENT_BINARY_DIR}/web_assets.txt ONLY_IF_DIFFERENT)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp" "-DLIST=${CMAKE_CURRENT_BINARY_DIR}/web_assets.txt"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${web_deps} ${CMAKE_CURRENT_BINARY_DIR}/web_assets.txt
  COMMENT "Embedding the map viewer and Leaflet")
list(APPEND cli_srcs ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)

add_custom_target(lx_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/lx_git_version.h
          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/lx_git_version.h
  COMMENT "lx --version: git describe")

# lx view's panels: Debian's libimgui-dev, whose archive holds the GLFW and OpenGL 3 backends (the latter
# loads GL itself); GLFW comes through lx_raster.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(lx_cli STATIC ${cli_srcs})
add_dependencies(lx_cli lx_git_version)
target_include_directories(lx_cli PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps)
target_include_directories(lx_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(lx_cli PRIVATE LX_VERSION="${PROJECT_VERSION}")
target_link_libraries(lx_cli PUBLIC lx_engine lx_raster lx_trace lx_gltf lx_map lx_tes3 lx_sample lx_vfs lx_formats lx_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PkgConfig::IMGUI ${CMAKE_DL_LIBS})

# CLI11 and nlohmann_json dominate the compile time of every command file.
target_precompile_headers(lx_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)

add_executable(lx main.cpp)
target_link_libraries(lx PRIVATE lx_cli)

file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(cli_tests)
  add_executable(lx_cli_tests ${cli_tests})
  target_link_libraries(lx_cli_tests PRIVATE lx_cli GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(lx_cli_tests PRIVATE LX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LX_VERSION_FOR_TEST="${PROJECT_VERSION}")
  target_precompile_headers(lx_cli_tests PRIVATE <gtest/gtest.h> <CLI/CLI.hpp> <nlohmann/json.hpp>)
  gtest_discover_tests(lx_cli_tests DISCOVERY_TIMEOUT 60)
endif()
if(cli_tests)
  # map_cli_test.cpp kills a real lx process in the middle of a tile.
  add_dependencies(lx_cli_tests lx)
  target_compile_definitions(lx_cli_tests PRIVATE LX_BINARY="$<TARGET_FILE:lx>")
endif()
