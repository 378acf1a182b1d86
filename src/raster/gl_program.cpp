#include "raster/gl_program.h"

#include "core/error.h"
#include "raster/gl.h"

namespace lx::raster {

namespace {

GLuint compile(GLenum type, const std::string& source, const std::string& what, bool with_source) {
  GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::string log(static_cast<size_t>(n > 0 ? n : 1), '\0');
    glGetShaderInfoLog(s, n, nullptr, log.data());
    glDeleteShader(s);
    throw Error(what + ": the " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader does not compile: " +
                log + (with_source ? "\n" + source : std::string()));
  }
  return s;
}

}  // namespace

unsigned link_program(const std::string& vertex, const std::string& fragment, const std::string& what,
                      bool with_source) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, what, with_source);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment, what, with_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  GLuint id = glCreateProgram();
  glAttachShader(id, vs);
  glAttachShader(id, fs);
  glLinkProgram(id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetProgramiv(id, GL_INFO_LOG_LENGTH, &n);
    std::string log(static_cast<size_t>(n > 0 ? n : 1), '\0');
    glGetProgramInfoLog(id, n, nullptr, log.data());
    glDeleteProgram(id);
    throw Error(what + ": the program does not link: " + log);
  }
  return id;
}

}  // namespace lx::raster
