# The format codecs, one target each so that they build and test on their own;
# lx_formats is the layer as a whole. None of them knows about rendering.
lx_layer(lx_esm ${CMAKE_CURRENT_SOURCE_DIR}/esm DEPS lx_core)
lx_layer(lx_bsa ${CMAKE_CURRENT_SOURCE_DIR}/bsa DEPS lx_core)
lx_layer(lx_nif ${CMAKE_CURRENT_SOURCE_DIR}/nif DEPS lx_core)
lx_layer(lx_image ${CMAKE_CURRENT_SOURCE_DIR}/image DEPS lx_core lx_squish PkgConfig::STB PNG::PNG)
add_library(lx_formats INTERFACE)
target_link_libraries(lx_formats INTERFACE lx_esm lx_bsa lx_nif lx_image)
