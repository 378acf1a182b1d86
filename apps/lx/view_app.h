// lx view: the rasterizer in a GLFW window with Dear ImGui panels over it.
// The 3D view fills the whole framebuffer (framebuffer size, not window
// size, so HiDPI and resizes stay exact); the panels float above it and can
// be hidden, which makes a screenshot the same picture lx render writes.
// This file holds the state the panels (view_panels.cpp) and the script
// (view_script.h) act on; view_app.cpp runs the loop.
//
// The ray tracer in the window (view_trace.h): T starts and stops it (the
// trace over the whole view, refining a sample per pixel a pass), Y cycles
// the view raster, trace, split (raster | trace | difference in thirds); the
// Render panel's Trace section does the same and sets the spp cap;
// --renderer trace or compare opens the window in the trace or split view.
//
// A cell picked in the Cells panel, or a script's `cell`, is built on a
// worker thread (start_load) while the window draws the old cell under a
// progress bar; a second pick waits for it (the latest pick wins).
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "lx/render_options.h"
#include "lx/view_script.h"
#include "lx/world_loader.h"
#include "raster/context.h"
#include "raster/renderer.h"
#include "lx/world_options.h"
#include "tes3/cell_builder.h"
#include "tes3/models.h"

namespace lx::cli {

class ViewTracer;

struct ViewApp {
  ViewApp(LoadedWorld world, const RenderChoices& choices, Context& ctx);
  ~ViewApp();

  // Builds `cell` (UTF-8, "" for the sample hall), frames it as --view auto
  // does (or with --camera/--look-at the first time) and makes a renderer for it.
  // Waits for the build (the first cell, before the window's loop runs).
  void load_cell(const std::string& cell);
  // The same on a worker thread while the window keeps drawing the old cell
  // under a progress bar: only tes3::build_cell (and its report) runs there,
  // into a scene of the load's own; finish_load, on the UI thread, swaps it
  // in and does the GL part (renderer, tracer) and the rest of load_cell.
  // Meanwhile nothing else reads lw.world or library (the panels keep to
  // `cells`, the tracer to its copy of the old scene), and the Vfs and the
  // ModelLibrary are safe to share. `where` is the script's FILE:LINE, ""
  // for the Cells panel, whose errors are shown there instead of thrown.
  // Throws at once for a model view (no cells).
  void start_load(const std::string& cell, const std::string& where);
  // When the load's worker is done: joins it and shows the cell (true), or
  // keeps the old one on an error (a script's throws "FILE:LINE: ...").
  bool finish_load();
  // One model instead of a cell (--model), built by the caller with the
  // library it now owns; framed from the front and lit from the camera as
  // lx render --model shows it.
  void load_model(scene::Scene model_scene);
  // Runs until the window closes, `quit` or Esc; returns the exit status.
  int run(const Script* script);

  // Lights switched off in the Lights panel are left out of scene.lights.
  void apply_lights();
  void screenshot(const std::string& path);
  // F1..F5, F, T, Y, F12, Escape: what the keys do, shared by the keyboard and `key`.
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
  std::unique_ptr<ViewTracer> tracer;  // made with the app (checks the trace options); traces when asked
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
  bool has_pending_cell = false;  // a pick during a load waits for it (a later pick replaces the waiting one)

  // A cell being built (start_load). The worker writes done/total (atomics) while it runs and scene, report
  // and error before it sets finished; the UI thread reads those only after finished.
  struct CellLoad {
    std::string cell, where;  // as start_load got them
    std::chrono::steady_clock::time_point start;
    std::atomic<size_t> done{0}, total{0};
    std::atomic<bool> finished{false}, cancel{false};  // cancel: the window closes; the build stops
    size_t frames = 0;  // drawn while it ran
    scene::Scene scene;
    tes3::BuildReport report;
    std::string error;
    std::thread thread;
  };
  std::unique_ptr<CellLoad> loading;  // null when no load runs
  // The last load, for `state`'s load: the cell, references done of total, frames drawn meanwhile.
  struct LoadInfo {
    std::string cell, error;
    size_t done = 0, total = 0, frames = 0;
    double ms = 0.0;
  };
  LoadInfo last_load;
  std::string load_error;  // the Cells panel's last failed pick, until the next load
  // Test hook: LX_VIEW_LOAD_DELAY_MS (read once, at start) sleeps that long in the build's progress
  // callback after every reference, so that a test sees frames drawn during a load of the small sample.
  int load_delay_ms = 0;
  std::string pending_screenshot;  // the button and F12: after the frame is drawn
  float fly_speed = 400.0f;        // world units per second; the wheel scales it in fly mode
  bool orbit = false;  // right drag pans and the wheel dollies; in fly mode they look and set the speed
  bool loaded_once = false;

  // Picking (view_object.cpp). A left click without a drag, or `click`, picks what is under the cursor; the
  // Object panel and `state` describe it, the frame outlines it, F frames it, orbit mode turns about it.
  int picked = -1;  // index into scene.instances, -1 none
  glm::vec3 picked_point{0.0f};
  // The window pixel (x, y) (window coordinates, as GLFW's cursor and `click` give them) picked through its
  // centre; true when something was hit. Clears the pick on a miss.
  bool click(double x, double y);
  void frame_picked();
  // The lights the picked instance's draw got, in slot order, and those that reach its bounds but the slot
  // limit left out: scene::select_lights over its world bounds, as the rasterizer calls it for the draw.
  // Indices into all_lights. All mode: every light that reaches it, nothing dropped.
  struct PickedLights {
    std::vector<int> got, dropped;
    std::vector<char> got_reaches;  // per `got`: whether it reaches the bounds (nearest-camera slots need not)
  };
  PickedLights picked_lights() const;
  nlohmann::json state_json(double frame_ms, size_t frames) const;  // what `state` writes
  // `state PATH`: state_json as a file; frame_ms the mean of the `frames` frames drawn since the last one.
  void write_state(const std::string& path, double frame_ms, size_t frames) const;
  int highlight_light = -1;  // index into all_lights (`set highlight-light`), -1 none
  int hovered_light = -1;    // the Lights panel's row under the mouse this frame; wins over highlight_light
  // options.highlight_instance and highlight_light from the pick and the lights, before each frame is drawn.
  void apply_highlight();

 private:
  // After load_cell or load_model: the camera, particles, lights and a renderer for `scene`.
  void show_scene(bool model);
  // start_load with the test hook's delay given: none for load_cell, which the window does not wait on.
  void begin_load(const std::string& cell, const std::string& where, int delay_ms);
};

// The Cells, Render, Lights and Object panels (ImGui calls between NewFrame and Render).
void draw_panels(ViewApp& app);
// While a cell loads (app.loading): its name, a bar of the references placed, what it is doing and the time
// so far, in a window at the middle of the view; shown with the panels hidden too.
void draw_load_progress(const ViewApp& app);
// "flicker", "pulse slow", "negative", ...: what a light's flags say, for the Lights panel and `state`.
std::vector<std::string> light_flag_names(const scene::LightFlags& f);
// "base", "dark", "detail", ...: a material's texture slot (scene::TextureSlot's order).
const char* texture_slot_name(size_t slot);

// Returns the exit status ViewApp::run gives (0; failures throw).
int run_view(const DataOptions& data, const CellOptions& cell, const RenderChoices& choices,
             const std::string& script_path, Context& ctx);

}  // namespace lx::cli
