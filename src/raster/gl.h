// Internal: the GL entry points (libepoxy) and small helpers. Not part of
// the public API; nothing outside src/raster includes it.
#pragma once

#include <epoxy/gl.h>

#include <string>

namespace lx::raster::gl {

// Throws lx::Error naming `what` when glGetError reports one.
void check(const char* what);
// Clears pending errors (so that check() blames the right call).
void clear_errors();

}  // namespace lx::raster::gl
