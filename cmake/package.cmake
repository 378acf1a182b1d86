# make package: lxengine_VERSION_amd64.deb (CPack's DEB generator) with
# what cmake --install puts under /usr: lx, the man page and bash
# completion, the libraries, headers and CMake/pkg-config files, and the
# Python module in Debian's dist-packages. Depends is what dpkg-shlibdeps
# finds lx and the Python module linked against (the Debian runtime
# packages); the -dev packages a program built on the CMake package needs
# are Recommends, since running lx needs none of them, and so is the Python
# the module was built for (with NumPy, which it hands arrays out as).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lxengine)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "lxengine developers <lxengine@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Morrowind-format (TES3) data: tools, libraries, renderers")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "lx reads and writes ESM/ESP plugins, BSA archives, NIF models and DDS textures,
 builds any cell into a scene and renders it with an OpenGL rasterizer or a
 Monte Carlo ray tracer, exports cells to glTF and renders whole worlds as
 web maps. The package holds lx, its man page and bash completion, the
 static libraries with their headers and CMake package, and the lxengine
 Python module.")
set(CPACK_DEBIAN_PACKAGE_SECTION games)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libfmt-dev, libglm-dev, libpng-dev, nlohmann-json3-dev, libassimp-dev, \
libembree-dev, libtbb-dev, libopenexr-dev, libglfw3-dev, libtinygltf-dev, libxxhash-dev, libstb-dev, libsquish-dev, \
libepoxy-dev, libegl-dev, pkg-config, python3 (>= 3.11~), python3 (<< 3.12), python3-numpy")
# Headless rendering loads Mesa's EGL and GL drivers at run time (dlopen), and
# lx view's panels libGL (ImGui's OpenGL 3 backend has its own loader),
# which dpkg-shlibdeps cannot see.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri, libgl1")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
