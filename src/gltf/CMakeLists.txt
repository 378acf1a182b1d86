# The glTF 2.0 exporter, on tinygltf (Debian's libtinygltf-dev: it reads and
# writes .gltf and .glb on the nlohmann-json we already use). Like the
# renderers, it sees the scene layer only.
find_package(TinyGLTF REQUIRED)
lx_layer(lx_gltf ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_scene lx_core TinyGLTF::TinyGLTF fmt::fmt)
