// The picked instance's outline: a screen-space silhouette edge, which reads
// on any background and at any size, unlike a wireframe (a dense mesh turns
// into a solid blot) or wide lines (core profiles allow 1 pixel).
#include <algorithm>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "raster/gl_program.h"
#include "raster/renderer_impl.h"

namespace lx::raster {

namespace {

// The silhouette moved by u_offset (NDC units, times w so that it is a fixed
// shift on the screen), in one solid colour.
constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform vec2 u_offset;
void main() {
  gl_Position = u_view_proj * (u_model * vec4(a_position, 1.0));
  gl_Position.xy += u_offset * gl_Position.w;
}
)";
constexpr const char* kFragment = R"(#version 330 core
uniform vec4 u_color;
out vec4 o_color;
void main() { o_color = u_color; }
)";

}  // namespace

void Renderer::Impl::draw_outline(const glm::mat4& view_proj, const RasterOptions& o) {
  int index = o.highlight_instance;
  if (index < 0 || size_t(index) >= instances.size() || !instances[index].ok) return;
  const scene::Instance& inst = scene.instances[index];
  const GpuMesh& g = meshes[inst.mesh];
  if (!outline_program) {
    GLuint id = link_program(kVertex, kFragment, "the outline");
    outline_program = id;
    outline_model = glGetUniformLocation(id, "u_model");
    outline_view_proj = glGetUniformLocation(id, "u_view_proj");
    outline_offset = glGetUniformLocation(id, "u_offset");
    outline_color = glGetUniformLocation(id, "u_color");
  }
  glUseProgram(outline_program);
  glUniformMatrix4fv(outline_model, 1, GL_FALSE, glm::value_ptr(inst.transform));
  glUniformMatrix4fv(outline_view_proj, 1, GL_FALSE, glm::value_ptr(view_proj));
  glUniform4f(outline_color, kHighlightRgb[0] / 255.0f, kHighlightRgb[1] / 255.0f, kHighlightRgb[2] / 255.0f, 1.0f);
  glBindVertexArray(g.vao);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDepthMask(GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  // The silhouette into the stencil only.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glUniform2f(outline_offset, 0.0f, 0.0f);
  glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
  // Shifted copies around it, drawn outside it: a band `px` wide (more on large frames, so it stays visible).
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  float px = float(std::max(2, o.height / 360));
  const int dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  for (const auto& d : dirs) {
    glUniform2f(outline_offset, float(d[0]) * px * 2.0f / float(o.width), float(d[1]) * px * 2.0f / float(o.height));
    glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
}

}  // namespace lx::raster
