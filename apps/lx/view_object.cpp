// lx view's picking and what it tells about the picked instance: the
// object it belongs to, its textures, and above all its lights: which the
// slot limit gave its draw and which it left out ("17 lights and a shader
// that takes 8"), from the same scene::select_lights call the rasterizer
// makes for that draw, so that the panel and the picture cannot disagree.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/encoding.h"
#include "core/mapped_file.h"
#include "lx/view_app.h"
#include "lx/view_trace.h"
#include "scene/lighting.h"
#include "scene/pick.h"

namespace lx::cli {

namespace {

const char* const kSlotNames[scene::kTextureSlots] = {"base",  "dark", "detail", "gloss",  "glow",
                                                      "bump",  "decal0", "decal1", "decal2", "decal3"};

nlohmann::json vec(const glm::vec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json bounds_json(const scene::Bounds& b) {
  if (b.empty()) return nullptr;
  return {{"min", vec(b.min)}, {"max", vec(b.max)}};
}

// The picked instance's object's box: all its instances (a model of several shapes is one reference).
scene::Bounds object_bounds(const scene::Scene& s, int instance) {
  const scene::Instance& inst = s.instances[instance];
  if (inst.object < 0) return scene::instance_bounds(s, inst);
  scene::Bounds b;
  for (const scene::Instance& other : s.instances)
    if (other.object == inst.object && other.overlay_of < 0) b.add(scene::instance_bounds(s, other));
  return b;
}

}  // namespace

const char* texture_slot_name(size_t slot) { return slot < scene::kTextureSlots ? kSlotNames[slot] : "?"; }

std::vector<std::string> light_flag_names(const scene::LightFlags& f) {
  std::vector<std::string> out;
  if (f.negative) out.push_back("negative");
  if (f.flicker) out.push_back("flicker");
  if (f.flicker_slow) out.push_back("flicker slow");
  if (f.pulse) out.push_back("pulse");
  if (f.pulse_slow) out.push_back("pulse slow");
  if (f.off_by_default) out.push_back("off by default");
  if (f.fire) out.push_back("fire");
  return out;
}

bool ViewApp::click(double x, double y) {
  auto* win = static_cast<GLFWwindow*>(gl->glfw_window());
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(win, &ww, &wh);
  glfwGetFramebufferSize(win, &fw, &fh);
  picked = -1;
  if (ww < 1 || wh < 1 || fw < 1 || fh < 1) return false;
  // The pixel's centre, in framebuffer pixels (HiDPI: several to a window pixel).
  float fx = float((x + 0.5) * fw / ww), fy = float((y + 0.5) * fh / wh);
  auto hit = scene::pick(scene, scene::pixel_ray(cam, fw, fh, fx, fy));
  if (!hit) return false;
  picked = hit->instance;
  picked_point = hit->point;
  return true;
}

void ViewApp::frame_picked() {
  if (picked < 0 || size_t(picked) >= scene.instances.size()) return;
  scene::Bounds b = object_bounds(scene, picked);
  if (b.empty()) return;
  int fw = std::max(options.width, 1), fh = std::max(options.height, 1);
  float aspect = float(fw) / float(fh);
  glm::vec3 centre = b.center();
  float radius = std::max(0.5f * glm::length(b.extent()), 1.0f);
  glm::vec3 dir = cam.target - cam.position;
  dir = glm::dot(dir, dir) > 1e-12f ? glm::normalize(dir) : glm::vec3(0, 1, 0);
  // The bounding sphere inside the narrower half angle of the view, with a tenth to spare.
  float half_v = glm::radians(std::clamp(cam.fov_degrees, 1.0f, 179.0f)) * 0.5f;
  float half = std::min(half_v, std::atan(std::tan(half_v) * aspect));
  float dist = 1.1f * radius / std::sin(half);
  if (cam.orthographic) {
    cam.ortho_height = 2.2f * radius * std::max(1.0f, 1.0f / aspect);
    dist = std::max(dist, 2.0f * radius);
  }
  cam.target = centre;
  cam.position = centre - dir * dist;
  cam.near_plane = std::min(cam.near_plane, std::max(0.5f, 0.5f * (dist - radius)));
  cam.far_plane = std::max(cam.far_plane, dist + 2.0f * radius);
}

void ViewApp::apply_highlight() {
  options.highlight_instance = picked;
  options.highlight_light = -1;
  int l = hovered_light >= 0 ? hovered_light : highlight_light;
  if (l < 0 || size_t(l) >= all_lights.size() || !light_on[l]) return;
  // scene.lights holds the lights that are on, in the panel's order.
  options.highlight_light = int(std::count(light_on.begin(), light_on.begin() + l, char(1)));
}

ViewApp::PickedLights ViewApp::picked_lights() const {
  PickedLights out;
  if (picked < 0 || size_t(picked) >= scene.instances.size()) return out;
  std::vector<int> to_all;  // scene.lights index -> all_lights index
  for (size_t i = 0; i < all_lights.size(); ++i)
    if (light_on[i]) to_all.push_back(int(i));
  // The draw's bounds and the rasterizer's calls (raster/renderer_lights.cpp, assign_lights and
  // begin_light_lists), with the slot limit its last frame had: PerObject takes per_object_lights' `got`;
  // NearestCamera gives every draw the frame's nearest (dropped: the lights that reach it and are not among
  // them); All culls to the lights that reach the box.
  size_t slots = renderer && renderer->stats().light_slots ? renderer->stats().light_slots : options.max_lights;
  scene::Bounds world = scene::instance_bounds(scene, scene.instances[picked]);
  std::vector<int> reach =
      scene::per_object_lights(scene, options.attenuation, world, cam.position, scene.lights.size()).got;
  std::vector<int> got;
  std::vector<int> dropped;
  switch (options.light_mode) {
    case scene::LightMode::All:
      got = reach;
      std::sort(got.begin(), got.end());  // the frame's order
      break;
    case scene::LightMode::PerObject: {
      scene::DrawLights d = scene::per_object_lights(scene, options.attenuation, world, cam.position, slots);
      got = std::move(d.got), dropped = std::move(d.dropped);
      break;
    }
    case scene::LightMode::NearestCamera: {
      got = scene::select_lights(scene, scene::LightMode::NearestCamera, options.attenuation, {}, cam.position, slots);
      std::set<int> taken(got.begin(), got.end());
      for (int i : reach)
        if (!taken.count(i)) dropped.push_back(i);
      break;
    }
  }
  std::set<int> reaching(reach.begin(), reach.end());
  auto known = [&](int i) { return size_t(i) < to_all.size(); };  // scene.lights as apply_lights left it
  for (int i : got)
    if (known(i)) {
      out.got.push_back(to_all[i]);
      out.got_reaches.push_back(reaching.count(i) ? 1 : 0);
    }
  for (int i : dropped)
    if (known(i)) out.dropped.push_back(to_all[i]);
  return out;
}

nlohmann::json ViewApp::state_json(double frame_ms, size_t frames) const {
  auto text = [&](const std::string& s) { return to_utf8(s, lw.encoding); };
  auto light_entry = [&](int i) {
    const scene::PointLight& l = all_lights[i];
    return nlohmann::json{{"index", i}, {"name", text(l.name)}, {"colour", vec(l.color)}, {"radius", l.radius}};
  };
  nlohmann::json j;
  j["cell"] = cell_label;
  j["framebuffer"] = {options.width, options.height};
  j["camera"] = {{"position", vec(cam.position)}, {"target", vec(cam.target)}, {"up", vec(cam.up)},
                 {"fov", cam.fov_degrees},        {"near", cam.near_plane},    {"far", cam.far_plane},
                 {"orthographic", cam.orthographic}, {"mode", orbit ? "orbit" : "fly"}};
  j["options"] = {{"light_mode", std::string(scene::light_mode_name(options.light_mode))},
                  {"max_lights", options.max_lights},
                  {"attenuation", std::string(scene::attenuation_name(options.attenuation))},
                  {"fog", options.fog},
                  {"msaa", options.msaa},
                  {"glow", options.glow},
                  {"debug_lights", options.debug_lights},
                  {"debug_radius", options.debug_radius},
                  {"wireframe", options.wireframe},
                  {"highlight_light", highlight_light},
                  {"hovered_light", hovered_light},
                  {"panels", panels}};
  j["picked"] = nullptr;
  if (picked >= 0 && size_t(picked) < scene.instances.size()) {
    const scene::Instance& inst = scene.instances[picked];
    nlohmann::json p;
    p["instance"] = picked;
    p["source"] = text(inst.source);
    p["placeholder"] = inst.placeholder;
    p["point"] = vec(picked_point);
    p["bounds"] = bounds_json(scene::instance_bounds(scene, inst));
    p["object_bounds"] = bounds_json(object_bounds(scene, picked));
    const scene::Mesh& mesh = scene.meshes[inst.mesh];
    p["mesh"] = text(mesh.name);
    p["triangles"] = mesh.triangle_count();
    p["object"] = nullptr;
    if (inst.object >= 0 && size_t(inst.object) < scene.objects.size()) {
      const scene::Object& o = scene.objects[inst.object];
      nlohmann::json tags = nlohmann::json::object();
      for (const auto& [k, v] : o.tags) tags[k] = text(v);
      p["object"] = {{"index", inst.object}, {"name", text(o.name)}, {"tags", tags}};
    }
    nlohmann::json textures = nlohmann::json::array();
    const scene::Material& m = scene.materials[inst.material];
    p["material"] = text(m.name);
    for (size_t s = 0; s < scene::kTextureSlots; ++s)
      if (int t = m.textures[s].texture; t >= 0 && size_t(t) < scene.textures.size())
        textures.push_back({{"slot", kSlotNames[s]}, {"name", text(scene.textures[t].name)}});
    p["textures"] = textures;
    // Every texture of the object's instances (its other shapes' too), once each.
    std::set<std::string> all;
    for (const scene::Instance& other : scene.instances)
      if (other.overlay_of < 0 && (inst.object >= 0 ? other.object == inst.object : &other == &inst))
        for (const scene::TextureBinding& b : scene.materials[other.material].textures)
          if (b.texture >= 0 && size_t(b.texture) < scene.textures.size()) all.insert(scene.textures[b.texture].name);
    nlohmann::json object_textures = nlohmann::json::array();
    for (const std::string& t : all) object_textures.push_back(text(t));
    p["object_textures"] = object_textures;
    nlohmann::json carried = nlohmann::json::array();
    for (size_t i = 0; i < all_lights.size(); ++i)
      if (inst.object >= 0 && all_lights[i].object == inst.object) carried.push_back(i);
    p["carries_lights"] = carried;
    PickedLights pl = picked_lights();
    nlohmann::json got = nlohmann::json::array(), dropped = nlohmann::json::array();
    for (size_t k = 0; k < pl.got.size(); ++k) {
      nlohmann::json e = light_entry(pl.got[k]);
      e["reaches"] = bool(pl.got_reaches[k]);
      got.push_back(e);
    }
    for (int i : pl.dropped) dropped.push_back(light_entry(i));
    p["lights"] = {{"got", got}, {"dropped", dropped}};
    j["picked"] = p;
  }
  nlohmann::json lights = nlohmann::json::array();
  for (size_t i = 0; i < all_lights.size(); ++i) {
    nlohmann::json e = light_entry(int(i));
    e["position"] = vec(all_lights[i].position);
    e["on"] = bool(light_on[i]);
    e["flags"] = light_flag_names(all_lights[i].flags);
    e["object"] = all_lights[i].object;
    lights.push_back(e);
  }
  j["lights"] = lights;
  const raster::RenderStats* st = renderer ? &renderer->stats() : nullptr;
  j["counts"] = {{"instances", scene.instances.size()},
                 {"scene_triangles", scene.triangle_count()},
                 {"triangles", st ? st->triangles : 0},
                 {"draws", st ? st->draw_calls : 0},
                 {"culled", st ? st->instances_culled : 0},
                 {"lights", all_lights.size()},
                 {"lights_on", scene.lights.size()}};
  j["frames"] = frames;
  j["frame_ms"] = frames ? nlohmann::json(frame_ms) : nlohmann::json(nullptr);
  j["trace"] = tracer->state_json();  // running, samples, spp_cap, mrays_per_s, view, phase
  // The last cell load (the first cell's included): references done of total, frames drawn while it ran.
  j["load"] = {{"cell", last_load.cell},   {"done", last_load.done},
               {"total", last_load.total}, {"frames_while_loading", last_load.frames},
               {"ms", last_load.ms},       {"error", last_load.error}};
  return j;
}

void ViewApp::write_state(const std::string& path, double frame_ms, size_t frames) const {
  std::string text = state_json(frame_ms, frames).dump(2) + "\n";
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  write_file(p, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace lx::cli
