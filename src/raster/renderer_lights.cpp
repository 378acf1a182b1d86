// The light buffer and the per-draw light lists of the three light modes.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "raster/renderer_impl.h"

namespace lx::raster {

void Renderer::Impl::pack_lights(const scene::Camera& camera, const RasterOptions& o) {
  const auto& lights = scene.lights;
  // Every light gets a slot; draw lists copy theirs from here, so they can
  // use any of them. The frame's block holds the first slots only: when
  // there are more lights than it takes, the nearest to the camera go first.
  size_t block_max = size_t(light_buffer_capacity(limits.light_buffer_classes - 1));
  std::vector<int> order(lights.size());
  std::iota(order.begin(), order.end(), 0);
  if (lights.size() > block_max)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (lights[a].flags.off_by_default != lights[b].flags.off_by_default) return !lights[a].flags.off_by_default;
      return glm::distance(lights[a].position, camera.position) < glm::distance(lights[b].position, camera.position);
    });
  slot_of_light.assign(lights.size(), -1);
  light_of_slot = order;
  light_data.assign(order.size() * 12, 0.0f);
  slot_reach.assign(order.size(), 0.0f);
  for (size_t s = 0; s < order.size(); ++s) {
    const scene::PointLight& l = lights[order[s]];
    slot_of_light[order[s]] = int(s);
    float* d = &light_data[s * 12];
    bool off = l.flags.off_by_default;
    float sign = l.flags.negative ? -1.0f : 1.0f;
    d[0] = l.position.x, d[1] = l.position.y, d[2] = l.position.z;
    slot_reach[s] = off ? 0.0f : scene::influence_radius(o.attenuation, l.radius);
    d[3] = off ? 0.0f : 1.0f / slot_reach[s];
    d[4] = off ? 0.0f : sign * l.color.r, d[5] = off ? 0.0f : sign * l.color.g, d[6] = off ? 0.0f : sign * l.color.b;
    d[7] = scene::effective_radius(l.radius) / 3.0f;
    bool glows = !off && !l.flags.negative;
    d[8] = l.glow_radius.value_or(o.glow_radius);
    d[9] = glows ? l.glow_strength.value_or(o.glow_strength) : 0.0f;
    d[10] = l.flags.negative ? 1.0f : 0.0f;
    d[11] = off ? 1.0f : 0.0f;
  }
  block_lights = std::min(order.size(), block_max);
  block_class = 0;
  while (size_t(light_buffer_capacity(block_class)) < block_lights) ++block_class;
  glBindBuffer(GL_UNIFORM_BUFFER, light_ubo);
  if (block_lights)
    glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(block_lights * 12 * sizeof(float)), light_data.data());
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  stats.lights_uploaded = order.size();
}

void Renderer::Impl::begin_light_lists(const scene::Camera& camera, const RasterOptions& o) {
  frame_max_lights = o.max_lights;
  size_t cap = size_t(limits.list_capacity);
  if (o.light_mode != scene::LightMode::All && frame_max_lights > cap) {
    warn("max_lights " + std::to_string(o.max_lights) + " is above the " + std::to_string(cap) +
         " a draw can take; using " + std::to_string(cap));
    frame_max_lights = cap;
  }
  stats.light_slots = frame_max_lights;
  nearest_slots.clear();
  nearest_dropped.assign(dropped_words(), 0u);
  if (o.light_mode != scene::LightMode::NearestCamera) return;
  std::vector<int> pick =
      scene::select_lights(scene, scene::LightMode::NearestCamera, o.attenuation, {}, camera.position, frame_max_lights);
  std::vector<bool> picked(scene.lights.size(), false);
  for (int i : pick) {
    picked[i] = true;
    nearest_slots.push_back(slot_of_light[i]);
  }
  for (size_t i = 0; i < scene.lights.size(); ++i)
    if (!picked[i] && !scene.lights[i].flags.off_by_default) set_dropped(nearest_dropped.data(), slot_of_light[i]);
}

void Renderer::Impl::set_dropped(uint32_t* words, int slot) const {
  if (slot >= 0 && size_t(slot) < block_lights) words[slot >> 5] |= 1u << (slot & 31);  // the debug loop's lights
}

LightLoop Renderer::Impl::assign_lights(DrawItem& item, const scene::Bounds& world, const scene::Camera& camera,
                                        const RasterOptions& o, bool hatch) {
  item.lights_begin = light_index.size();
  item.lights_count = 0;
  if (hatch) {
    item.dropped_begin = dropped.size();
    dropped.resize(dropped.size() + dropped_words(), 0u);
  }
  switch (o.light_mode) {
    case scene::LightMode::All: {
      if (!o.cull_lights_per_object) return LightLoop::All;
      // The lights whose influence sphere touches the box: the same test as
      // select_lights, so that no light that reaches a fragment is missed.
      for (size_t s = 0; s < light_of_slot.size(); ++s) {
        const float* d = &light_data[s * 12];
        if (slot_reach[s] <= 0.0f) continue;
        glm::vec3 pos(d[0], d[1], d[2]);
        if (glm::distance(glm::clamp(pos, world.min, world.max), pos) > slot_reach[s]) continue;
        light_index.push_back(int(s));
      }
      item.lights_count = light_index.size() - item.lights_begin;
      if (item.lights_count > size_t(limits.list_capacity)) {
        // More than a draw's block holds: loop over the frame's instead.
        warn("instance '" + scene.instances[item.instance].source + "' is reached by " +
             std::to_string(item.lights_count) + " lights, more than a draw list holds (" +
             std::to_string(limits.list_capacity) + "); it loops over the frame's light buffer");
        light_index.resize(item.lights_begin);
        item.lights_count = 0;
        return LightLoop::All;
      }
      return LightLoop::List;
    }
    case scene::LightMode::PerObject: {
      scene::DrawLights d = scene::per_object_lights(scene, o.attenuation, world, camera.position, frame_max_lights);
      for (int i : d.got) light_index.push_back(slot_of_light[i]);
      if (hatch)
        for (int i : d.dropped) set_dropped(&dropped[item.dropped_begin], slot_of_light[i]);
      item.lights_count = d.got.size();
      return LightLoop::List;
    }
    case scene::LightMode::NearestCamera:
      light_index.insert(light_index.end(), nearest_slots.begin(), nearest_slots.end());
      item.lights_count = nearest_slots.size();
      if (hatch) std::copy(nearest_dropped.begin(), nearest_dropped.end(), dropped.begin() + item.dropped_begin);
      return LightLoop::List;
  }
  return LightLoop::All;
}

bool Renderer::Impl::make_grid(DrawItem& item, const scene::Bounds& world, const RasterOptions& o) {
  // Short lists gain nothing from the cell lookup (it makes the loop's
  // reads per-fragment, which costs llvmpipe about a third more a light).
  constexpr size_t kMinLights = 4;
  constexpr int kMaxPerAxis = 8;
  if (!o.light_grid || item.lights_count < kMinLights || !(o.grid_cell > 0.0f)) return false;
  glm::vec3 ext = world.extent();
  glm::ivec3 dims;
  for (int a = 0; a < 3; ++a) dims[a] = std::clamp(int(std::ceil(ext[a] / o.grid_cell)), 1, kMaxPerAxis);
  while (dims.x * dims.y * dims.z > kMaxGridCells) {
    int a = dims.x >= dims.y && dims.x >= dims.z ? 0 : dims.y >= dims.z ? 1 : 2;
    --dims[a];
  }
  if (dims.x * dims.y * dims.z == 1) return false;

  std::vector<int> list(light_index.begin() + std::ptrdiff_t(item.lights_begin), light_index.end());
  light_index.resize(item.lights_begin);
  glm::vec3 size = glm::max(ext, glm::vec3(1e-3f)) / glm::vec3(dims);
  size_t cells_begin = cell_ranges.size();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        glm::vec3 lo = world.min + size * glm::vec3(x, y, z), hi = lo + size;
        size_t first = light_index.size() - item.lights_begin;
        for (int s : list) {
          const float* d = &light_data[size_t(s) * 12];
          glm::vec3 pos(d[0], d[1], d[2]);
          if (glm::distance(glm::clamp(pos, lo, hi), pos) <= slot_reach[s]) light_index.push_back(s);
        }
        size_t count = light_index.size() - item.lights_begin - first;
        cell_ranges.push_back(int(first << 16 | count));
      }
  size_t total = light_index.size() - item.lights_begin;
  if (total > size_t(limits.list_capacity)) {  // does not fit the draw's block: keep the plain list
    light_index.resize(item.lights_begin);
    light_index.insert(light_index.end(), list.begin(), list.end());
    cell_ranges.resize(cells_begin);
    return false;
  }
  item.lights_count = total;
  item.cells_begin = cells_begin;
  item.cell_dims = dims;
  item.cell_origin = world.min;
  item.cell_scale = glm::vec3(dims) / glm::max(ext, glm::vec3(1e-3f));
  return true;
}

void Renderer::Impl::upload_light_lists(int alignment) {
  constexpr size_t kFloats = 12, kBytes = kFloats * sizeof(float);
  size_t align = size_t(std::max(alignment, 16)) / sizeof(float);
  draw_light_data.clear();
  for (DrawItem& item : items) {
    if (!item.program->key.lit || item.program->key.light_loop == LightLoop::All) continue;
    size_t at = (draw_light_data.size() + align - 1) / align * align;
    draw_light_data.resize(at + item.lights_count * kFloats, 0.0f);
    item.list_offset = at * sizeof(float);
    for (size_t k = 0; k < item.lights_count; ++k) {
      const float* src = &light_data[size_t(light_index[item.lights_begin + k]) * kFloats];
      std::copy(src, src + kFloats, &draw_light_data[at + k * kFloats]);
    }
  }
  // Every bound range spans the whole declared block, the last one too.
  size_t need = draw_light_data.size() * sizeof(float) + size_t(limits.list_capacity) * kBytes;
  glBindBuffer(GL_UNIFORM_BUFFER, draw_light_ubo);
  if (need > draw_light_capacity) {
    draw_light_capacity = need + need / 2;
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(draw_light_capacity), nullptr, GL_STREAM_DRAW);
  }
  if (!draw_light_data.empty())
    glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(draw_light_data.size() * sizeof(float)), draw_light_data.data());
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

}  // namespace lx::raster
