# The world map's tile pyramid: which cells make up which tiles, shards of
# that work, and the coarser zoom levels made from the finer ones. Pictures
# in, PNG tiles out; it knows nothing of TES3 or of the renderers.
lx_layer(lx_map ${CMAKE_CURRENT_SOURCE_DIR} DEPS lx_image lx_core fmt::fmt nlohmann_json::nlohmann_json)
