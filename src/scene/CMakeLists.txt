lx_layer(lx_scene ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_core glm::glm)
