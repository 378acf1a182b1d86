find_package(assimp REQUIRED)
# The sample data set for the tests that build its cells (cell_progress_test.cpp).
lx_layer(lx_tes3 ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_formats lx_vfs lx_scene assimp::assimp TEST_DEPS lx_sample)
