#include "raster/gl.h"

#include <cstdio>

#include "core/error.h"

namespace lx::raster::gl {

void check(const char* what) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  clear_errors();
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04X", e);
  throw Error(std::string("OpenGL error ") + buf + " in " + what);
}

void clear_errors() {
  for (int i = 0; i < 64 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

}  // namespace lx::raster::gl
