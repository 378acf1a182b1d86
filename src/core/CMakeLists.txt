# xxhash: content hashes (hash.h); Debian ships no CMake package for it.
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
lx_layer(lx_core ${CMAKE_CURRENT_SOURCE_DIR} DEPS fmt::fmt Threads::Threads PkgConfig::XXHASH)
