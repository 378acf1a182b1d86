// Internal: the renderer's state, shared by renderer.cpp (uploads) and
// renderer_frame.cpp (drawing a frame).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "raster/features.h"
#include "raster/framebuffer.h"
#include "raster/gl.h"
#include "raster/program_cache.h"
#include "raster/renderer.h"
#include "raster/resources.h"
#include "scene/lighting.h"

namespace lx::raster {

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
  bool has_colors = false;
  int uv_sets = 0;
  scene::Bounds bounds;
  bool ok = false;
};

struct SlotBinding {
  GLuint texture = 0, sampler = 0;
};

struct MaterialState {
  FeatureKey key;  // the material's share: textures, lighting, alpha test
  std::array<SlotBinding, kShaderSlots> slots{};
  std::array<int, kShaderSlots> uv_set{};  // as the material asks
};

struct InstanceState {
  bool ok = false;
  FeatureKey key;  // material share adjusted to the mesh (vertex colours, UV sets present)
};

// One draw of a frame.
struct DrawItem {
  int instance = 0;
  Program* program = nullptr;
  float depth = 0.0f;  // view-space distance of the bounds centre
  size_t lights_begin = 0, lights_count = 0;  // into light_index (buffer slots)
  size_t list_offset = 0;                     // of its light list in draw_light_ubo, bytes
  // Grid draws: light_index holds the cells' lists one after the other.
  glm::vec3 cell_origin{0.0f}, cell_scale{0.0f};
  glm::ivec3 cell_dims{1};
  size_t cells_begin = 0;  // into cell_ranges
  size_t dropped_begin = 0;                   // into Frame::dropped, when the key hatches dropped lights
};

struct Renderer::Impl {
  Context& context;
  ContextResources& res;
  const scene::Scene& scene;
  scene::TextureDecoder decoder;
  ShaderLimits limits;

  std::vector<GpuMesh> meshes;
  std::vector<MaterialState> materials;
  std::vector<bool> material_ready;
  std::vector<InstanceState> instances;
  GLuint light_ubo = 0;
  GLuint draw_light_ubo = 0;  // every draw's light list, each at an aligned offset
  size_t draw_light_capacity = 0;
  std::vector<float> draw_light_data;
  Framebuffer framebuffer;
  RenderStats stats;
  std::vector<std::string> warnings;
  std::set<std::string> warned;
  std::set<std::string> counted_textures;  // each name counted once in stats
  uint64_t frame_id = 0;

  // Per-frame scratch, kept to avoid reallocating.
  std::vector<float> light_data;  // 12 floats a slot, as the Lights block holds them
  std::vector<float> slot_reach;  // influence radius per slot; 0 when off
  std::vector<int> slot_of_light;  // scene light index -> buffer slot, -1 if not uploaded
  std::vector<int> light_of_slot;
  std::vector<int> light_index;
  std::vector<uint32_t> dropped;
  std::vector<int> cell_ranges;  // (first << 16) | count per cell of grid draws
  std::vector<DrawItem> items;

  Impl(Context& c, const scene::Scene& s, scene::TextureDecoder d);
  ~Impl();
  void warn(const std::string& message);
  // Takes in meshes, materials and instances appended since the last call
  // (those already there are not looked at again).
  void sync_scene();
  void upload_mesh(size_t index);
  void prepare_material(size_t index);
  void prepare_instance(size_t index);
  void draw(const scene::Camera& camera, const RasterOptions& options);

  // renderer_highlight.cpp: the outline of options.highlight_instance, over
  // the frame bound for drawing (stencil: its silhouette; then the
  // silhouette shifted a few pixels each way, drawn where it is not).
  void draw_outline(const glm::mat4& view_proj, const RasterOptions& options);
  GLuint outline_program = 0;  // made on first use
  GLint outline_model = -1, outline_view_proj = -1, outline_offset = -1, outline_color = -1;

  // renderer_lights.cpp
  void pack_lights(const scene::Camera& camera, const RasterOptions& options);
  // Before the instance loop: the nearest-camera list, the clamped limit.
  void begin_light_lists(const scene::Camera& camera, const RasterOptions& options);
  // Fills item's index list (and dropped mask when hatching) and returns the
  // loop its key needs.
  LightLoop assign_lights(DrawItem& item, const scene::Bounds& world, const scene::Camera& camera,
                          const RasterOptions& options, bool hatch_dropped);
  // Splits a long list over a grid of the bounds; true when it did.
  bool make_grid(DrawItem& item, const scene::Bounds& world, const RasterOptions& options);
  // Copies each List draw's lights into draw_light_ubo.
  void upload_light_lists(int alignment);
  size_t dropped_words() const { return size_t((light_buffer_capacity(block_class) + 127) / 128) * 4; }
  void set_dropped(uint32_t* words, int slot) const;
  size_t block_lights = 0;  // lights in the frame's block (the first slots)
  int block_class = 0;      // its FeatureKey::light_buffer
  size_t frame_max_lights = 8;
  std::vector<int> nearest_slots;        // NearestCamera: the frame's list
  std::vector<uint32_t> nearest_dropped; // and the lights it leaves out
};

}  // namespace lx::raster
