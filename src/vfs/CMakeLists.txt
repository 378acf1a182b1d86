lx_layer(lx_vfs ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_formats)
