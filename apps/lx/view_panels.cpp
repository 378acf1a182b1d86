// The viewer's panels: Cells (pick one to load it), Render (the options lx
// render takes, live, and what the last frame cost) and Lights (the cell's
// lights; a light switched off leaves the scene until switched on again).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include <fmt/format.h>

#include "core/encoding.h"
#include "lx/view_app.h"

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
    bool on = app.light_on[i];
    if (ImGui::Checkbox("##on", &on)) app.light_on[i] = on, changed = true;
    ImGui::SameLine();
    ImGui::ColorButton("##colour", ImVec4(l.color.r, l.color.g, l.color.b, 1.0f), ImGuiColorEditFlags_NoTooltip);
    ImGui::SameLine();
    std::string name = l.name.empty() ? fmt::format("light {}", i) : to_utf8(l.name, app.lw.encoding);
    ImGui::Text("%s  r %.0f", name.c_str(), l.radius);
    ImGui::PopID();
  }
  if (changed) app.apply_lights();
  ImGui::End();
}

}  // namespace

void draw_panels(ViewApp& app) {
  cells_panel(app);
  if (app.renderer) render_panel(app);
  lights_panel(app);
}

}  // namespace lx::cli
