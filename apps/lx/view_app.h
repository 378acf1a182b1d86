// lx view: the rasterizer in a GLFW window with Dear ImGui panels over it.
// The 3D view fills the whole framebuffer (framebuffer size, not window
// size, so HiDPI and resizes stay exact); the panels float above it and can
// be hidden, which makes a screenshot the same picture lx render writes.
// This file holds the state the panels (view_panels.cpp) and the script
// (view_script.h) act on; view_app.cpp runs the loop.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lx/render_options.h"
#include "lx/view_script.h"
#include "lx/world_loader.h"
#include "raster/context.h"
#include "raster/renderer.h"
#include "lx/world_options.h"
#include "tes3/cell_builder.h"
#include "tes3/models.h"

namespace lx::cli {

struct ViewApp {
  ViewApp(LoadedWorld world, const RenderChoices& choices, Context& ctx);
  ~ViewApp();

  // Builds `cell` (UTF-8, "" for the sample hall), frames it as --view auto
  // does (or with --camera/--look-at the first time) and makes a renderer for it.
  void load_cell(const std::string& cell);
  // Runs until the window closes, `quit` or Esc; returns the exit status.
  int run(const Script* script);

  // Lights switched off in the Lights panel are left out of scene.lights.
  void apply_lights();
  void screenshot(const std::string& path);
  // F1..F5, F12, Escape: what the keys do, shared by the keyboard and `key`.
  bool press(const std::string& key);
  // light-mode, max-lights, ...: `set` in a script; throws lx::Error for a bad name or value.
  void set_option(const std::string& name, const std::string& value);

  Context& ctx;
  RenderChoices choices;  // the command line, for framing and cameras
  tes3::BuildOptions build;  // --radius
  LoadedWorld lw;
  std::unique_ptr<tes3::ModelLibrary> library;
  std::unique_ptr<raster::Context> gl;
  std::unique_ptr<raster::Renderer> renderer;
  scene::Scene scene;
  std::string cell_label;                   // UTF-8
  std::vector<std::string> cells;           // every cell of the load order, UTF-8 labels
  std::vector<std::string> cell_args;       // what load_cell takes for each
  std::vector<scene::PointLight> all_lights;  // the cell's, before switching any off
  std::vector<char> light_on;
  raster::RasterOptions options;
  scene::Camera cam;
  bool panels = true;
  bool quit = false;
  std::string pending_cell;  // picked in the Cells panel; loaded between frames
  bool has_pending_cell = false;
  std::string pending_screenshot;  // the button and F12: after the frame is drawn
  float fly_speed = 400.0f;        // world units per second; the wheel scales it in fly mode
  bool orbit = false;  // right drag pans and the wheel dollies; in fly mode they look and set the speed
  bool loaded_once = false;
};

// The Cells, Render and Lights panels (ImGui calls between NewFrame and Render).
void draw_panels(ViewApp& app);

void run_view(const DataOptions& data, const CellOptions& cell, const RenderChoices& choices,
              const std::string& script_path, Context& ctx);

}  // namespace lx::cli
