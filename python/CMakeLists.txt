# Python bindings: the package `lxengine`, i.e. lxengine/__init__.py and the
# extension lxengine/_lxengine*.so, laid out in ${CMAKE_CURRENT_BINARY_DIR} so
# that PYTHONPATH=<that folder> imports the build tree as it is.

# Debian's interpreter has numpy and pytest; the pyenv python3 on PATH has no
# numpy, and a module built for it would carry another ABI suffix. A value
# given with -D wins (these only fill an empty cache entry).
if(EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the bindings are built for")
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the bindings are built for")
endif()
find_package(pybind11 CONFIG REQUIRED)

set(LX_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `make install` puts the lxengine package (Debian's site folder by default)")

set(pkg_dir ${CMAKE_CURRENT_BINARY_DIR}/lxengine)

# NO_EXTRAS: no link-time optimisation (an LTO link of this size costs
# minutes of the two shared cores for nothing measurable: the work is in the
# static layers, which are not LTO objects anyway) and no strip step.
pybind11_add_module(lxengine_py NO_EXTRAS
  src/py_module.cpp
  src/py_errors.cpp
  src/py_convert.cpp
  src/py_esm.cpp
  src/py_esm_fields.cpp
  src/py_bsa.cpp
  src/py_nif.cpp
  src/py_image.cpp
  src/py_vfs.cpp
  src/py_world.cpp
  src/py_render.cpp)
set_target_properties(lxengine_py PROPERTIES
  OUTPUT_NAME _lxengine
  LIBRARY_OUTPUT_DIRECTORY ${pkg_dir})
target_link_libraries(lxengine_py PRIVATE lx_engine lx_raster lx_trace lx_tes3 lx_vfs lx_formats lx_scene lx_core
  fmt::fmt)
target_compile_definitions(lxengine_py PRIVATE LX_VERSION="${PROJECT_VERSION}")
# The layers are linked in statically; keep their symbols out of the
# module's dynamic symbol table so that another extension linking its own
# fmt, squish or stb cannot bind to ours (or ours to theirs).
target_link_options(lxengine_py PRIVATE -Wl,--exclude-libs,ALL)

# The package's Python half, beside the extension in the build tree
# (configure_file re-runs CMake when the file changes).
configure_file(lxengine/__init__.py ${pkg_dir}/__init__.py COPYONLY)

install(TARGETS lxengine_py LIBRARY DESTINATION ${LX_PYTHON_INSTALL_DIR}/lxengine)
install(FILES lxengine/__init__.py DESTINATION ${LX_PYTHON_INSTALL_DIR}/lxengine)

# The pytest suite. It writes the sample data with the lx tool, and reads the
# real third-party files from $LX_REALDATA (default ../shared/realdata beside
# the checkout; those tests skip when it is absent).
add_test(NAME python.pytest
  COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python.pytest PROPERTIES
  # No __pycache__ in the source tree.
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LX_BINARY=$<TARGET_FILE:lx>;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 300)
