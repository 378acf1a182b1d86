# What every front end needs between the user's data options and a picture:
# data sources to a VFS and a merged world, a cell (or one model) to a scene,
# and a scene to RGBA by either renderer. lx, the Python module and the
# examples are thin layers over it; it sees every layer below, none above.
lx_layer(lx_engine ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_raster lx_trace lx_tes3 lx_sample lx_vfs lx_formats lx_scene
  lx_core fmt::fmt)
# The sample data set lx writes the first time a command needs it, when run
# from the build tree (world_loader.cpp says where an installed lx puts it).
target_compile_definitions(lx_engine PRIVATE LX_BUILD_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample")
