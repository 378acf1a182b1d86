find_package(assimp REQUIRED)
lx_layer(lx_tes3 ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_formats lx_vfs lx_scene assimp::assimp)
