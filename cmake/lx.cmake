# lx_layer(NAME DIR DEPS...): a static library from DIR's *.cpp (tests and
# benchmarks excluded) and, when DIR has *_test.cpp files, a test executable
# NAME_tests registered with CTest. Files are globbed so that adding a file
# to a layer needs no CMake edit.
function(lx_layer name dir)
  cmake_parse_arguments(L "" "" "DEPS;TEST_DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "_(test|bench)\\.cpp$")
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  # Installed, the headers are under include/lxengine and the layer is
  # lxengine::NAME without its lx_ (cmake/install.cmake).
  set(include_dirs $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include/lxengine>)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${include_dirs})
    target_link_libraries(${name} PUBLIC ${L_DEPS})
  else()  # a layer not written yet: headers only
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${include_dirs})
    target_link_libraries(${name} INTERFACE ${L_DEPS})
  endif()
  string(REGEX REPLACE "^lx_" "" export_name ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  add_library(lxengine::${export_name} ALIAS ${name})
  set_property(GLOBAL APPEND PROPERTY LX_LAYERS ${name})
  if(tests AND NOT LX_FUZZ)  # a fuzzing build makes the fuzz targets only
    add_executable(${name}_tests ${tests})
    target_link_libraries(${name}_tests PRIVATE ${name} ${L_TEST_DEPS} nlohmann_json::nlohmann_json GTest::gtest GTest::gmock GTest::gtest_main)
    target_compile_definitions(${name}_tests PRIVATE LX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # GoogleTest and nlohmann_json are most of every test file's compile time.
    target_precompile_headers(${name}_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
    gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "LX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()
