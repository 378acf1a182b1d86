// Drawing one frame: per-frame uniforms, the draw list (opaque first, then
// blended back to front), GL state from each material, resolve, finish.
#include <algorithm>
#include <chrono>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "raster/camera.h"
#include "raster/renderer_impl.h"

namespace lx::raster {

namespace {

GLenum blend_factor(scene::BlendFactor f) {
  switch (f) {
    case scene::BlendFactor::One: return GL_ONE;
    case scene::BlendFactor::Zero: return GL_ZERO;
    case scene::BlendFactor::SrcColor: return GL_SRC_COLOR;
    case scene::BlendFactor::InvSrcColor: return GL_ONE_MINUS_SRC_COLOR;
    case scene::BlendFactor::DstColor: return GL_DST_COLOR;
    case scene::BlendFactor::InvDstColor: return GL_ONE_MINUS_DST_COLOR;
    case scene::BlendFactor::SrcAlpha: return GL_SRC_ALPHA;
    case scene::BlendFactor::InvSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
    case scene::BlendFactor::DstAlpha: return GL_DST_ALPHA;
    case scene::BlendFactor::InvDstAlpha: return GL_ONE_MINUS_DST_ALPHA;
    case scene::BlendFactor::SrcAlphaSaturate: return GL_SRC_ALPHA_SATURATE;
  }
  return GL_ONE;
}

// Per-frame uniforms, set once per program per frame.
struct FrameUniforms {
  glm::mat4 view_proj;
  glm::vec3 eye, view_forward, ambient, sun_color, sun_dir, fog_color;
  float fog_start, fog_end, debug_radius;
  int light_count;
  int highlight_slot;  // the frame block's slot of options.highlight_light, -1 none
};

void set_frame_uniforms(Program& p, const FrameUniforms& f) {
  glUniformMatrix4fv(p.u.view_proj, 1, GL_FALSE, glm::value_ptr(f.view_proj));
  glUniform3fv(p.u.eye, 1, glm::value_ptr(f.eye));
  glUniform3fv(p.u.view_forward, 1, glm::value_ptr(f.view_forward));
  glUniform3fv(p.u.ambient, 1, glm::value_ptr(f.ambient));
  glUniform3fv(p.u.sun_color, 1, glm::value_ptr(f.sun_color));
  glUniform3fv(p.u.sun_dir, 1, glm::value_ptr(f.sun_dir));
  glUniform3fv(p.u.fog_color, 1, glm::value_ptr(f.fog_color));
  glUniform1f(p.u.fog_start, f.fog_start);
  glUniform1f(p.u.fog_end, f.fog_end);
  glUniform1f(p.u.debug_radius, f.debug_radius);
  glUniform1i(p.u.light_count, f.light_count);
  glUniform1i(p.u.highlight_light, f.highlight_slot);
}

}  // namespace

void Renderer::Impl::draw(const scene::Camera& camera, const RasterOptions& o) {
  auto t0 = std::chrono::steady_clock::now();
  context.make_current();
  const Capabilities& caps = context.caps();
  if (o.width < 1 || o.height < 1 || o.width > caps.max_texture_size || o.height > caps.max_texture_size)
    throw Error("frame size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside 1.." +
                std::to_string(caps.max_texture_size));
  int samples = o.msaa < 2 ? 1 : o.msaa;
  if (samples > caps.max_samples) {
    warn("MSAA " + std::to_string(samples) + " asked for; the driver allows at most " +
         std::to_string(caps.max_samples) + ", which is used");
    samples = caps.max_samples;
  }
  sync_scene();
  framebuffer.ensure(o.width, o.height, samples);
  stats.msaa_samples = samples;
  res.textures.set_anisotropy(o.anisotropy);
  frame_id = ++res.frames;

  const scene::Environment& env = scene.environment;
  glm::mat4 view = view_matrix(camera);
  glm::mat4 view_proj = projection_matrix(camera, float(o.width) / float(o.height)) * view;
  Frustum frustum = Frustum::from(view_proj);
  pack_lights(camera, o);
  begin_light_lists(camera, o);

  FrameFeatures ff;
  ff.fog = o.fog && env.fog && env.fog_end > env.fog_start;
  ff.attenuation = o.attenuation;
  ff.debug_lights = o.debug_lights;
  ff.debug_dropped = o.debug_lights && o.light_mode != scene::LightMode::All;
  ff.glow = o.glow;
  ff.orthographic = camera.orthographic;
  ff.light_buffer = uint8_t(block_class);
  if ((o.debug_lights || o.glow || (!o.cull_lights_per_object && o.light_mode == scene::LightMode::All)) &&
      block_lights < scene.lights.size())
    warn("the scene has " + std::to_string(scene.lights.size()) + " lights; debug balls, glow and unculled loops see the " +
         std::to_string(block_lights) + " nearest the camera");

  FrameUniforms fu;
  fu.view_proj = view_proj;
  fu.eye = camera.position;
  fu.view_forward = -glm::vec3(view[0][2], view[1][2], view[2][2]);
  fu.ambient = env.ambient;
  fu.sun_color = env.sun_color;
  fu.sun_dir = glm::dot(env.sun_direction, env.sun_direction) > 0.0f ? glm::normalize(env.sun_direction) : glm::vec3(0.0f);
  fu.fog_color = env.fog_color;
  fu.fog_start = env.fog_start;
  fu.fog_end = env.fog_end;
  fu.debug_radius = o.debug_radius;
  fu.light_count = int(block_lights);
  fu.highlight_slot = -1;
  if (o.highlight_light >= 0 && size_t(o.highlight_light) < slot_of_light.size()) {
    int slot = slot_of_light[o.highlight_light];
    if (slot >= 0 && size_t(slot) < block_lights) fu.highlight_slot = slot;
  }

  // The draw list.
  items.clear();
  light_index.clear();
  dropped.clear();
  stats.instances_culled = 0;
  stats.light_loop_passes = 0;
  stats.grid_draws = 0;
  cell_ranges.clear();
  size_t built = 0;
  double programs_before = res.programs.build_ms();
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceState& is = instances[i];
    if (!is.ok) continue;
    const scene::Instance& inst = scene.instances[i];
    scene::Bounds world = meshes[inst.mesh].bounds.transformed(inst.transform);
    if (o.frustum_culling && !frustum.intersects(world)) {
      ++stats.instances_culled;
      continue;
    }
    DrawItem item;
    item.instance = int(i);
    FeatureKey key = with_frame(is.key, ff);
    if (key.lit) {
      key.light_loop = assign_lights(item, world, camera, o, key.debug_dropped);
      if (key.light_loop == LightLoop::List && make_grid(item, world, o)) {
        key.light_loop = LightLoop::Grid;
        ++stats.grid_draws;
        size_t cells = size_t(item.cell_dims.x * item.cell_dims.y * item.cell_dims.z);
        stats.light_loop_passes += (item.lights_count + cells / 2) / cells;
      } else {
        stats.light_loop_passes += key.light_loop == LightLoop::All ? block_lights : item.lights_count;
      }
    } else {
      key.light_loop = LightLoop::All;
      key.debug_dropped = false;  // an unlit object uses no lights, so drops none
    }
    item.program = &res.programs.get(key, &built);
    glm::vec4 centre = view * glm::vec4(world.center(), 1.0f);
    item.depth = -centre.z;
    items.push_back(item);
  }
  stats.programs_built += built;
  stats.programs_ms = res.programs.build_ms() - programs_before;
  upload_light_lists(caps.uniform_buffer_offset_alignment);
  stats.programs_cached = res.programs.size();

  // Opaque and alpha-tested first, grouped by program and near to far
  // within it (the depth test then spares shading hidden fragments); then
  // blended ones that asked not to be sorted, in scene order; then the
  // sorted ones, far to near.
  auto rank = [&](const DrawItem& d) {
    const scene::Material& m = scene.materials[scene.instances[d.instance].material];
    if (m.alpha_mode != scene::AlphaMode::Blend) return 0;
    return m.sort ? 2 : 1;
  };
  std::stable_sort(items.begin(), items.end(), [&](const DrawItem& a, const DrawItem& b) {
    int ra = rank(a), rb = rank(b);
    if (ra != rb) return ra < rb;
    if (ra == 0) return a.program->id != b.program->id ? a.program->id < b.program->id : a.depth < b.depth;
    if (ra == 2) return a.depth > b.depth;
    return false;
  });

  framebuffer.bind_for_drawing();
  glm::vec3 bg = o.background.value_or(ff.fog ? env.fog_color : glm::vec3(0.0f));
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(bg.r, bg.g, bg.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, light_ubo);

  stats.draw_calls = 0;
  stats.triangles = 0;
  GLuint current = 0;
  for (const DrawItem& d : items) {
    const scene::Instance& inst = scene.instances[d.instance];
    const scene::Material& m = scene.materials[inst.material];
    const MaterialState& ms = materials[inst.material];
    Program& p = *d.program;
    if (p.id != current) {
      glUseProgram(p.id);
      current = p.id;
    }
    if (p.frame != frame_id) {
      set_frame_uniforms(p, fu);
      p.frame = frame_id;
    }
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(inst.transform)));
    glUniformMatrix4fv(p.u.model, 1, GL_FALSE, glm::value_ptr(inst.transform));
    glUniformMatrix3fv(p.u.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    glUniform3fv(p.u.mat_ambient, 1, glm::value_ptr(m.ambient));
    glUniform3fv(p.u.mat_diffuse, 1, glm::value_ptr(m.diffuse));
    glUniform3fv(p.u.mat_emissive, 1, glm::value_ptr(m.emissive));
    glUniform1f(p.u.mat_alpha, m.alpha);
    glUniform1f(p.u.alpha_ref, m.alpha_threshold);
    if (p.key.lit && p.key.light_loop != LightLoop::All) {
      if (p.key.light_loop == LightLoop::List) {
        glUniform1i(p.u.draw_light_count, GLint(d.lights_count));
      } else {
        glUniform3fv(p.u.cell_origin, 1, glm::value_ptr(d.cell_origin));
        glUniform3fv(p.u.cell_scale, 1, glm::value_ptr(d.cell_scale));
        glUniform3iv(p.u.cell_dims, 1, glm::value_ptr(d.cell_dims));
        glUniform1iv(p.u.cells, d.cell_dims.x * d.cell_dims.y * d.cell_dims.z, &cell_ranges[d.cells_begin]);
      }
      glBindBufferRange(GL_UNIFORM_BUFFER, kDrawLightBlockBinding, draw_light_ubo, GLintptr(d.list_offset),
                        GLsizeiptr(limits.list_capacity) * 48);
    }
    if (p.key.debug_dropped)
      glUniform4uiv(p.u.dropped, GLsizei(dropped_words() / 4), &dropped[d.dropped_begin]);
    for (int s = 0; s < kShaderSlots; ++s) {
      if (!p.key.has(static_cast<ShaderSlot>(s))) continue;
      glActiveTexture(GL_TEXTURE0 + GLenum(texture_unit(static_cast<ShaderSlot>(s))));
      glBindTexture(GL_TEXTURE_2D, ms.slots[s].texture);
      glBindSampler(GLuint(texture_unit(static_cast<ShaderSlot>(s))), ms.slots[s].sampler);
    }
    if (m.alpha_mode == scene::AlphaMode::Blend) {
      glEnable(GL_BLEND);
      // The frame's alpha stays 1 (OpenMW's has none: DST_ALPHA reads as
      // one), so the alpha factors keep it; masking alpha instead would
      // cost a Mesa 22 leak per context (glColorMask with alpha off).
      GLenum dst = m.dst_blend == scene::BlendFactor::DstAlpha ? GL_ONE : blend_factor(m.dst_blend);
      glBlendFuncSeparate(blend_factor(m.src_blend), dst, GL_ZERO, GL_ONE);
    } else {
      glDisable(GL_BLEND);
    }
    glDepthFunc(m.depth_test ? GL_LEQUAL : GL_ALWAYS);
    glDepthMask(m.depth_write ? GL_TRUE : GL_FALSE);
    if (m.two_sided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, m.wireframe || o.wireframe ? GL_LINE : GL_FILL);
    const GpuMesh& g = meshes[inst.mesh];
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    ++stats.draw_calls;
    stats.triangles += size_t(g.index_count / 3);
  }
  if (o.highlight_instance >= 0) draw_outline(view_proj, o);
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_BLEND);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDepthMask(GL_TRUE);
  for (int s = 0; s < kShaderSlots; ++s) glBindSampler(GLuint(s), 0);
  framebuffer.resolve();
  glFinish();
  gl::check("drawing the frame");
  ++stats.frames;
  stats.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace lx::raster
