cmake_minimum_required(VERSION 3.25)
project(lxengine VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The layers are static libraries that the Python module (a shared object)
# links in as well as the programs, so they are built position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(LX_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(LX_BENCH "Build the benchmarks" ON)
option(LX_TSAN "Build with -fsanitize=thread (make test-tsan)" OFF)
# libFuzzer targets in fuzz/ (clang only: CC=clang CXX=clang++, or the `fuzz`
# preset). Everything is built with ASan and UBSan and the fuzzer's coverage
# instrumentation; the tests, the renderers and the CLI are left out.
option(LX_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
option(LX_PYTHON "Build the Python bindings in python/ (pybind11)" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(LX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LX_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(LX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LX_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ or --preset fuzz")
  endif()
  # fuzzer-no-link: coverage instrumentation everywhere; only the fuzz
  # targets link libFuzzer itself (fuzz/CMakeLists.txt). A UBSan report
  # aborts, so the fuzzer keeps it as a crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# Debian's libsquish.pc has an empty prefix (it says -I/include), so find the
# library directly instead of through pkg-config.
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(SQUISH_LIBRARY squish REQUIRED)
add_library(lx_squish INTERFACE)
target_include_directories(lx_squish INTERFACE ${SQUISH_INCLUDE_DIR})
target_link_libraries(lx_squish INTERFACE ${SQUISH_LIBRARY})
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)

enable_testing()
include(GoogleTest)
include(cmake/lx.cmake)

add_subdirectory(src/core)
add_subdirectory(src/formats)
add_subdirectory(src/map)
add_subdirectory(src/vfs)
add_subdirectory(src/scene)
add_subdirectory(src/sample)
add_subdirectory(src/tes3)
if(LX_FUZZ)
  # The parsers' consumers only; the GPU and ray-tracing layers and the CLI
  # parse nothing the fuzzers reach.
  add_subdirectory(fuzz)
else()
  add_subdirectory(src/raster)
  add_subdirectory(src/trace)
  add_subdirectory(src/gltf)
  add_subdirectory(src/engine)
  add_subdirectory(apps/lx)
  if(LX_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
    add_subdirectory(python)
  endif()
endif()
if(LX_BENCH AND NOT LX_FUZZ)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(NOT LX_FUZZ)
  include(cmake/lx_docs.cmake)
endif()
