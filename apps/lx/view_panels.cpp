// The viewer's panels: Cells (pick one to load it), Render (the options lx
// render takes, live, and what the last frame cost), Lights (the cell's
// lights; a light switched off leaves the scene until switched on again) and
// Object (what a click picked: its reference, textures and lights).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>

#include <fmt/format.h>

#include "core/encoding.h"
#include "lx/view_app.h"
#include "lx/view_trace.h"

namespace lx::cli {

namespace {

bool contains_nocase(const std::string& hay, const char* needle) {
  auto it = std::search(hay.begin(), hay.end(), needle, needle + std::strlen(needle), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  });
  return it != hay.end();
}

void cells_panel(ViewApp& app) {
  static char search[128] = "";
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(260, 320), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Cells")) return ImGui::End();
  ImGui::Text("%zu cells; showing %s", app.cells.size(), app.cell_label.c_str());
  if (app.loading) ImGui::TextColored(ImVec4(1, 0.85f, 0.3f, 1), "loading %s", app.loading->cell.c_str());
  if (app.has_pending_cell) ImGui::TextDisabled("next: %s", app.pending_cell.c_str());
  if (!app.load_error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", app.load_error.c_str());
  ImGui::InputText("search", search, sizeof search);
  if (ImGui::BeginChild("cell list")) {
    for (size_t i = 0; i < app.cells.size(); ++i) {
      if (search[0] && !contains_nocase(app.cells[i], search)) continue;
      ImGui::PushID(int(i));
      if (ImGui::Selectable(app.cells[i].c_str(), app.cells[i] == app.cell_label)) {
        app.pending_cell = app.cell_args[i];
        app.has_pending_cell = true;
      }
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
  ImGui::End();
}

void render_panel(ViewApp& app) {
  raster::RasterOptions& o = app.options;
  ImGui::SetNextWindowPos(ImVec2(276, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(280, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Render")) return ImGui::End();
  const raster::RenderStats& s = app.renderer->stats();
  ImGui::Text("%.1f ms, %zu draws, %zu lights, MSAA %d", s.frame_ms, s.draw_calls, s.lights_uploaded, s.msaa_samples);
  ImGui::Text("%zu triangles drawn of %zu", s.triangles, app.scene.triangle_count());
  const char* modes[] = {"all", "per-object", "nearest-camera"};
  int mode = int(o.light_mode);
  if (ImGui::Combo("light mode", &mode, modes, 3)) o.light_mode = scene::LightMode(mode);
  int max_lights = int(o.max_lights);
  if (ImGui::SliderInt("max lights", &max_lights, 1, 32)) o.max_lights = size_t(max_lights);
  const char* atts[] = {"vanilla", "openmw", "physical", "inverse-square"};
  int att = int(o.attenuation);
  if (ImGui::Combo("attenuation", &att, atts, 4)) o.attenuation = scene::Attenuation(att);
  ImGui::Checkbox("fog", &o.fog);
  int msaa = std::max(o.msaa, 1);
  if (ImGui::SliderInt("MSAA", &msaa, 1, 8)) o.msaa = msaa;
  ImGui::Checkbox("glow", &o.glow);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe", &o.wireframe);
  ImGui::Checkbox("debug lights", &o.debug_lights);
  ImGui::SliderFloat("ball radius", &o.debug_radius, 1.0f, 64.0f);
  ImGui::SliderFloat("anisotropy", &o.anisotropy, 1.0f, 16.0f);
  ImGui::Separator();
  int cam_mode = app.orbit ? 1 : 0;
  ImGui::RadioButton("fly", &cam_mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("orbit", &cam_mode, 1);
  app.orbit = cam_mode == 1;
  ImGui::Text("speed %.0f units/s (wheel)", app.fly_speed);
  if (ImGui::Button("Screenshot (F12)")) app.press("F12");
  app.tracer->panel();  // Trace: start/stop, view mode, spp cap, samples and Mrays/s
  ImGui::End();
}

void lights_panel(ViewApp& app) {
  ImGui::SetNextWindowPos(ImVec2(8, 336), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(260, 240), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Lights")) return ImGui::End();
  ImGui::Text("%zu lights, %zu on", app.all_lights.size(), app.scene.lights.size());
  bool changed = false;
  for (size_t i = 0; i < app.all_lights.size(); ++i) {
    const scene::PointLight& l = app.all_lights[i];
    ImGui::PushID(int(i));
    ImGui::BeginGroup();
    bool on = app.light_on[i];
    if (ImGui::Checkbox("##on", &on)) app.light_on[i] = on, changed = true;
    ImGui::SameLine();
    ImGui::ColorButton("##colour", ImVec4(l.color.r, l.color.g, l.color.b, 1.0f), ImGuiColorEditFlags_NoTooltip);
    ImGui::SameLine();
    std::string name = l.name.empty() ? fmt::format("light {}", i) : to_utf8(l.name, app.lw.encoding);
    std::string flags;
    for (const std::string& f : light_flag_names(l.flags)) flags += (flags.empty() ? "  " : ", ") + f;
    ImGui::Text("%s  r %.0f%s", name.c_str(), l.radius, flags.c_str());
    ImGui::EndGroup();
    // Hovering a row rings its debug ball (with debug lights on).
    if (ImGui::IsItemHovered()) app.hovered_light = int(i);
    ImGui::PopID();
  }
  if (changed) app.apply_lights();
  ImGui::End();
}

// A rule and a title under it (ImGui 1.86, Debian 12's, has no SeparatorText).
void heading(const char* title) {
  ImGui::Separator();
  ImGui::TextUnformatted(title);
}

// Rows of lights by their index into all_lights: colour, name, radius; hovering one rings its ball.
void light_rows(ViewApp& app, const std::vector<int>& lights, const std::vector<char>* reaches, int first_slot) {
  for (size_t k = 0; k < lights.size(); ++k) {
    int i = lights[k];
    const scene::PointLight& l = app.all_lights[i];
    ImGui::PushID(i);
    ImGui::BeginGroup();
    ImGui::ColorButton("##colour", ImVec4(l.color.r, l.color.g, l.color.b, 1.0f), ImGuiColorEditFlags_NoTooltip);
    ImGui::SameLine();
    std::string name = l.name.empty() ? fmt::format("light {}", i) : to_utf8(l.name, app.lw.encoding);
    std::string slot = first_slot >= 0 ? fmt::format("{}: ", first_slot + int(k)) : "";
    bool far = reaches && !(*reaches)[k];
    ImGui::Text("%s%s (#%d)  r %.0f%s", slot.c_str(), name.c_str(), i, l.radius, far ? "  does not reach it" : "");
    ImGui::EndGroup();
    if (ImGui::IsItemHovered()) app.hovered_light = i;
    ImGui::PopID();
  }
}

// Shown while something is picked (a click: F frames it, and orbit mode turns about it), at the right edge.
void object_panel(ViewApp& app) {
  if (app.picked < 0 || size_t(app.picked) >= app.scene.instances.size()) return;
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(std::max(8.0f, screen.x - 348.0f), 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, std::max(120.0f, std::min(520.0f, screen.y - 16.0f))), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Object")) return ImGui::End();
  auto text = [&](const std::string& s) { return to_utf8(s, app.lw.encoding); };
  const scene::Instance& inst = app.scene.instances[app.picked];
  ImGui::Text("%s  (instance %d)", text(inst.source).c_str(), app.picked);
  if (inst.placeholder) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "a placeholder: its model is missing");
  const scene::Mesh& mesh = app.scene.meshes[inst.mesh];
  const scene::Material& mat = app.scene.materials[inst.material];
  ImGui::Text("mesh %s, %zu triangles", text(mesh.name).c_str(), mesh.triangle_count());
  ImGui::Text("material %s", text(mat.name).c_str());
  if (inst.object >= 0 && size_t(inst.object) < app.scene.objects.size()) {
    const scene::Object& o = app.scene.objects[inst.object];
    heading(fmt::format("object {}", text(o.name)).c_str());
    for (const auto& [k, v] : o.tags) ImGui::Text("%s: %s", k.c_str(), text(v).c_str());
  }
  heading("textures");
  bool any = false;
  for (size_t s = 0; s < scene::kTextureSlots; ++s)
    if (int t = mat.textures[s].texture; t >= 0 && size_t(t) < app.scene.textures.size()) {
      ImGui::Text("%s: %s", texture_slot_name(s), text(app.scene.textures[t].name).c_str());
      any = true;
    }
  if (!any) ImGui::TextDisabled("none");
  ViewApp::PickedLights pl = app.picked_lights();
  const raster::RasterOptions& o = app.options;
  if (o.light_mode == scene::LightMode::All) {
    heading(fmt::format("lights: all {} that reach it", pl.got.size()).c_str());
    light_rows(app, pl.got, nullptr, -1);
  } else {
    const char* how = o.light_mode == scene::LightMode::PerObject ? "per object" : "nearest the camera";
    heading(fmt::format("lights got: {} of {} slots ({})", pl.got.size(), o.max_lights, how).c_str());
    light_rows(app, pl.got, &pl.got_reaches, 0);
    heading(fmt::format("dropped by the slot limit: {}", pl.dropped.size()).c_str());
    if (pl.dropped.empty()) ImGui::TextDisabled("none: every light that reaches it has a slot");
    light_rows(app, pl.dropped, nullptr, -1);
  }
  ImGui::Separator();
  if (ImGui::Button("Frame (F)")) app.press("F");
  ImGui::SameLine();
  if (ImGui::Button("Clear")) app.picked = -1;
  ImGui::End();
}

}  // namespace

void draw_load_progress(const ViewApp& app) {
  const ViewApp::CellLoad* l = app.loading.get();
  if (!l) return;
  size_t done = l->done.load(std::memory_order_relaxed), total = l->total.load(std::memory_order_relaxed);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - l->start).count();
  // done reaches total before the terrain, the water and the swap: say so rather than sit at a full bar.
  const char* doing = total == 0 && done == 0 ? "reading the cell"
                      : done < total           ? "placing references"
                                               : "terrain and water, then the renderer";
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(screen.x * 0.5f, screen.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(420.0f, std::max(screen.x - 16.0f, 120.0f)), 0), ImGuiCond_Always);
  ImGui::SetNextWindowFocus();  // over the panels
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Loading a cell", nullptr, flags)) {
    ImGui::TextUnformatted(l->cell.empty() ? "(the sample hall)" : l->cell.c_str());
    std::string of = total ? fmt::format("{} / {} references", done, total) : std::string("...");
    ImGui::ProgressBar(total ? float(done) / float(total) : 0.0f, ImVec2(-1, 0), of.c_str());
    ImGui::Text("%s, %.1f s", doing, seconds);
    if (app.has_pending_cell) ImGui::TextDisabled("then %s", app.pending_cell.c_str());
  }
  ImGui::End();
}

void draw_panels(ViewApp& app) {
  cells_panel(app);
  if (app.renderer) render_panel(app);
  lights_panel(app);
  object_panel(app);
  app.tracer->overlay();
}

}  // namespace lx::cli
