lx_layer(lx_core ${CMAKE_CURRENT_SOURCE_DIR} DEPS fmt::fmt Threads::Threads)
