lx_layer(lx_sample ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_formats lx_core)
