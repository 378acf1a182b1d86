#include "lx/view_app.h"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy refuses to follow a GL header, and GLFW then includes none.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "core/encoding.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "formats/image/raster_writer.h"
#include "lx/view_trace.h"
#include "lx/world_options.h"
#include "scene/camera.h"
#include "scene/particles.h"
#include "tes3/cell_builder.h"
#include "tes3/model_view.h"
#include "tes3/textures.h"

namespace lx::cli {

namespace {

struct Input {
  double scroll = 0.0;
};

void on_scroll(GLFWwindow* w, double, double dy) { static_cast<Input*>(glfwGetWindowUserPointer(w))->scroll += dy; }

bool on_off(const std::string& name, const std::string& v) {
  if (v == "on" || v == "1" || v == "true") return true;
  if (v == "off" || v == "0" || v == "false") return false;
  throw Error(fmt::format("set {}: '{}' is not on or off", name, v));
}

double number(const std::string& name, const std::string& v, double lo, double hi) {
  char* end = nullptr;
  double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !(d >= lo && d <= hi))
    throw Error(fmt::format("set {}: '{}' is not a number from {} to {}", name, v, lo, hi));
  return d;
}

// Thrown by a load's progress callback when the window closes under it: build_cell stops between references.
struct LoadCancelled {};

std::string file_safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

}  // namespace

ViewApp::ViewApp(LoadedWorld world, const RenderChoices& c, Context& context)
    : ctx(context), choices(c), lw(std::move(world)) {
  options = raster_options(c);
  tracer = std::make_unique<ViewTracer>(c);  // a bad --shadows and the like fail before the window opens
  library = std::make_unique<tes3::ModelLibrary>(*lw.vfs);
  // A model on its own (--model) has a VFS and no world: the Cells panel is empty.
  if (lw.world)
    for (const tes3::MergedCell* mc : lw.world->cells()) {
      cells.push_back(to_utf8(mc->label(), lw.encoding));
      cell_args.push_back(mc->interior() ? to_utf8(mc->header.name, lw.encoding)
                                         : fmt::format("{},{}", mc->header.grid_x, mc->header.grid_y));
    }
  gl = raster::Context::window(c.width, c.height, "lx view");
  if (const char* d = std::getenv("LX_VIEW_LOAD_DELAY_MS")) load_delay_ms = std::clamp(std::atoi(d), 0, 10000);
}

ViewApp::~ViewApp() {
  if (loading) {  // its worker reads lw and library: stopped (at the next reference) and joined before they go
    loading->cancel = true;
    if (loading->thread.joinable()) loading->thread.join();
  }
  tracer.reset();    // joins its worker; its GL objects go while the context is still there
  renderer.reset();  // its GL objects go while the context is still there
}

void ViewApp::load_cell(const std::string& cell) {
  begin_load(cell, "", 0);
  loading->thread.join();
  if (!loading->error.empty()) {
    std::string e = std::move(loading->error);
    loading.reset();
    throw Error(e);
  }
  finish_load();
}

void ViewApp::start_load(const std::string& cell, const std::string& where) { begin_load(cell, where, load_delay_ms); }

void ViewApp::begin_load(const std::string& cell, const std::string& where, int delay_ms) {
  if (!lw.world) throw Error("a model is shown on its own: there are no cells to load");
  if (loading) throw Error("a cell is loading already");  // the loop starts one only when none runs
  tes3::CellSpec spec = engine::cell_spec_of(cell, lw);
  auto l = std::make_unique<CellLoad>();
  l->cell = cell, l->where = where, l->start = std::chrono::steady_clock::now();
  CellLoad* raw = l.get();
  tes3::BuildOptions bo = build;
  bo.time = choices.time;
  bo.progress = [raw, delay_ms](size_t done, size_t total) {
    if (raw->cancel.load(std::memory_order_relaxed)) throw LoadCancelled{};
    raw->total.store(total, std::memory_order_relaxed);
    raw->done.store(done, std::memory_order_relaxed);
    if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  };
  // The worker gets the world, the VFS and the library by reference (the app keeps them, and nothing on the
  // UI thread reads the first or the last while it runs) and writes only into *raw.
  const tes3::World& world = *lw.world;
  const vfs::Vfs& vfs = *lw.vfs;
  tes3::ModelLibrary& models = *library;
  l->thread = std::thread([raw, &world, &vfs, &models, spec, bo] {
    try {
      raw->scene = tes3::build_cell(world, vfs, models, spec, bo, raw->report);
    } catch (const LoadCancelled&) {
      raw->error = "cancelled";
    } catch (const std::exception& e) {
      raw->error = e.what();
    }
    raw->finished.store(true, std::memory_order_release);
  });
  loading = std::move(l);
}

bool ViewApp::finish_load() {
  if (!loading || !loading->finished.load(std::memory_order_acquire)) return false;
  if (loading->thread.joinable()) loading->thread.join();
  std::unique_ptr<CellLoad> l = std::move(loading);
  last_load.cell = l->cell, last_load.error = l->error;
  last_load.done = l->done, last_load.total = l->total, last_load.frames = l->frames;
  last_load.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - l->start).count();
  if (!l->error.empty()) {
    // The old cell stays. A script stops at the line; a pick in the Cells panel says why there.
    if (!l->where.empty()) throw Error(fmt::format("{}: {}", l->where, l->error));
    load_error = fmt::format("{}: {}", l->cell, l->error);
    ctx.warn("lx view: " + load_error);
    return false;
  }
  load_error.clear();
  renderer.reset();  // the old cell's GL objects go before the new cell's are made
  scene = std::move(l->scene);
  report_missing(l->report, ctx);
  show_scene(false);
  return true;
}

void ViewApp::load_model(scene::Scene model_scene) {
  renderer.reset();
  scene = std::move(model_scene);
  show_scene(true);
}

void ViewApp::show_scene(bool model) {
  apply_scene_choices(scene, choices);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(static_cast<GLFWwindow*>(gl->glfw_window()), &fw, &fh);
  RenderChoices rc = choices;
  rc.width = std::max(fw, 1), rc.height = std::max(fh, 1);
  // --camera/--look-at hold for the first cell only; others are framed.
  if (loaded_once) rc.camera.clear(), rc.look_at.clear();
  // A model is framed and lit as lx render --model shows it: from the front, lit from the camera.
  if (model && rc.camera.empty() && rc.look_at.empty())
    cam = scene::frame_object(scene, float(rc.width) / float(rc.height), rc.fov.value_or(45.0f));
  else
    cam = choose_camera(scene, rc);
  if (model) tes3::light_from_camera(scene, cam);
  // Particles face the camera the cell opened with (as lx render --window did).
  scene::bake_particles(scene, cam);
  all_lights = scene.lights;
  light_on.assign(all_lights.size(), 1);
  picked = highlight_light = -1;  // indices into the scene that was
  cell_label = to_utf8(scene.name, lw.encoding);
  renderer = std::make_unique<raster::Renderer>(*gl, scene, tes3::texture_decoder());
  for (const std::string& w : renderer->warnings()) ctx.warn("raster: " + w);
  tracer->scene_changed();  // traced from a copy of this scene, made when next traced
  glfwSetWindowTitle(static_cast<GLFWwindow*>(gl->glfw_window()), ("lx view: " + cell_label).c_str());
  loaded_once = true;
}

void ViewApp::apply_lights() {
  scene.lights.clear();
  for (size_t i = 0; i < all_lights.size(); ++i)
    if (light_on[i]) scene.lights.push_back(all_lights[i]);
}

void ViewApp::set_option(const std::string& name, const std::string& v) {
  if (name == "light-mode") {
    auto m = raster::parse_light_mode(v);
    if (!m) throw Error(fmt::format("set light-mode: '{}' is not all, per-object or nearest-camera", v));
    options.light_mode = *m;
  } else if (name == "attenuation") {
    auto a = raster::parse_attenuation(v);
    if (!a) throw Error(fmt::format("set attenuation: '{}' is not vanilla, openmw, physical or inverse-square", v));
    options.attenuation = *a;
  } else if (name == "max-lights") {
    options.max_lights = size_t(number(name, v, 1, 64));
  } else if (name == "msaa") {
    options.msaa = int(number(name, v, 1, 64));
  } else if (name == "anisotropy") {
    options.anisotropy = float(number(name, v, 1, 16));
  } else if (name == "debug-radius") {
    options.debug_radius = float(number(name, v, 0.1, 10000));
  } else if (name == "fog") {
    options.fog = on_off(name, v);
  } else if (name == "glow") {
    options.glow = on_off(name, v);
  } else if (name == "debug-lights") {
    options.debug_lights = on_off(name, v);
  } else if (name == "wireframe") {
    options.wireframe = on_off(name, v);
  } else if (name == "highlight-light") {
    // N as the Lights panel counts, from 0; -1 none.
    int i = int(number(name, v, -1, 1e9));
    if (i >= int(all_lights.size()))
      throw Error(fmt::format("set {}: the cell has {} lights", name, all_lights.size()));
    highlight_light = i;
  } else if (name == "panels") {
    panels = on_off(name, v);
  } else if (name.rfind("light.", 0) == 0 || name == "lights") {
    // light.N (0-based, as the Lights panel lists them) or lights: all of them.
    bool on = on_off(name, v);
    if (name == "lights") {
      std::fill(light_on.begin(), light_on.end(), char(on));
    } else {
      size_t i = size_t(number(name, name.substr(6), 0, 1e9));
      if (i >= light_on.size()) throw Error(fmt::format("set {}: the cell has {} lights", name, light_on.size()));
      light_on[i] = on;
    }
    apply_lights();
  } else if (name == "camera-mode") {
    if (v != "fly" && v != "orbit") throw Error(fmt::format("set camera-mode: '{}' is not fly or orbit", v));
    orbit = v == "orbit";
  } else if (tracer->set_option(name, v)) {
    // view, trace-spp: the tracer's own (view_trace.h)
  } else {
    throw Error(fmt::format("set: unknown option '{}' (light-mode, max-lights, attenuation, fog, msaa, glow, "
                            "debug-lights, debug-radius, anisotropy, wireframe, highlight-light, panels, "
                            "camera-mode, light.N, lights, view, trace-spp)",
                            name));
  }
}

bool ViewApp::press(const std::string& key) {
  if (key == "F1") options.debug_lights = !options.debug_lights;
  else if (key == "F2") options.glow = !options.glow;
  else if (key == "F3") options.light_mode = scene::LightMode((int(options.light_mode) + 1) % 3);
  else if (key == "F4") options.attenuation = scene::Attenuation((int(options.attenuation) + 1) % 4);  // all four
  else if (key == "F5") options.msaa = options.msaa > 1 ? 1 : std::max(choices.msaa, 4);
  else if (key == "F10") panels = !panels;
  else if (key == "F") frame_picked();
  else if (key == "T") tracer->toggle();
  else if (key == "Y") tracer->cycle_view();
  else if (key == "F12")
    pending_screenshot = fmt::format("lx-view-{}-{}.png", file_safe(cell_label), std::time(nullptr));
  else if (key == "ESCAPE") quit = true;
  else return false;
  return true;
}

void ViewApp::screenshot(const std::string& path) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(static_cast<GLFWwindow*>(gl->glfw_window()), &fw, &fh);
  std::vector<uint8_t> bottom_up(size_t(fw) * fh * 4), rgba(bottom_up.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  size_t row = size_t(fw) * 4;
  for (int y = 0; y < fh; ++y) std::copy_n(bottom_up.data() + size_t(fh - 1 - y) * row, row, rgba.data() + y * row);
  // The window's alpha is whatever the visual keeps; a screenshot is opaque.
  for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  write_file(p, image::encode_png(uint32_t(fw), uint32_t(fh), rgba));
  ctx.err << "lx view: " << path << " (" << fw << "x" << fh << ")\n";
}

int ViewApp::run(const Script* script) {
  auto* win = static_cast<GLFWwindow*>(gl->glfw_window());
  Input input;
  glfwSetWindowUserPointer(win, &input);
  glfwSetScrollCallback(win, on_scroll);  // before ImGui, which chains to it
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  size_t next = 0;
  int wait = 0, resize_frames = 0, resize_w = 0, resize_h = 0;
  glm::vec3 up(0, 0, 1);
  double last_x = 0, last_y = 0, last_t = glfwGetTime();
  glfwGetCursorPos(win, &last_x, &last_y);
  bool keys_before[GLFW_KEY_LAST + 1] = {};
  auto pressed = [&](int key) {  // on the key going down
    bool now = glfwGetKey(win, key) == GLFW_PRESS;
    bool edge = now && !keys_before[key];
    keys_before[key] = now;
    return edge;
  };
  std::string script_shot;
  // `state`'s frame_ms: the whole frame (events, input, panels, drawing, swap) on a steady clock, less what
  // only a script or a cell load does (its commands, screenshots), averaged since the last `state`.
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  double frame_ms_sum = 0.0;
  size_t frames_timed = 0;
  // A left press in the view let go within 3 pixels of where it went down is a click (a pick); beyond, a drag.
  bool left_before = false, press_in_view = false, dragging = false;
  double press_x = 0, press_y = 0;

  while (!quit && !glfwWindowShouldClose(win)) {
    Clock::time_point frame_start = Clock::now();
    glfwPollEvents();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);

    // The script: commands run until one needs frames drawn (wait, screenshot, resize).
    if (resize_w) {
      float sx = 1, sy = 1;
      glfwGetWindowContentScale(win, &sx, &sy);
      if (fw == int(std::lround(resize_w * sx)) && fh == int(std::lround(resize_h * sy))) resize_w = 0;
      else if (++resize_frames > 300) throw Error(fmt::format("{}: the window stayed {}x{}", script->file, fw, fh));
    }
    Clock::time_point script_start = Clock::now();
    // A cell built on the worker is swapped in first, so that the script's next command sees it shown.
    finish_load();
    // A script's `cell` waits here, drawing frames under the progress bar, until the cell is shown.
    while (script && !loading && !resize_w && wait == 0 && script_shot.empty() && !tracer->script_waiting() &&
           next < script->lines.size() && !quit) {
      const ScriptLine& l = script->lines[next++];
      const auto& a = l.args;
      try {
        if (l.command == "cell") {
          start_load(a[0], script->where(l));
        } else if (l.command == "camera") {
          RenderChoices rc = choices;
          rc.camera = a[0], rc.look_at = a[1];
          cam = choose_camera(scene, rc);
        } else if (l.command == "set") {
          set_option(a[0], a[1]);
        } else if (l.command == "resize") {
          resize_w = int(number("resize", a[0], 1, 16384)), resize_h = int(number("resize", a[1], 1, 16384));
          resize_frames = 0;
          glfwSetWindowSize(win, resize_w, resize_h);
        } else if (l.command == "key") {
          std::string k = a[0];
          for (char& ch : k) ch = char(std::toupper(static_cast<unsigned char>(ch)));
          if (k == "ESC") k = "ESCAPE";
          if (!press(k))
            throw Error(fmt::format("key '{}': not one the viewer handles (F1-F5, F, T, Y, F10, F12, Escape)", a[0]));
        } else if (l.command == "wait") {
          wait = int(number("wait", a[0], 0, 1e6));
        } else if (l.command == "screenshot") {
          script_shot = a[0];
        } else if (l.command == "click") {
          click(number("click", a[0], -1e6, 1e6), number("click", a[1], -1e6, 1e6));
        } else if (l.command == "state") {
          write_state(a[0], frames_timed ? frame_ms_sum / double(frames_timed) : 0.0, frames_timed);
          frame_ms_sum = 0.0, frames_timed = 0;
        } else if (l.command == "trace") {
          tracer->script_trace(int(number("trace", a[0], 1, 65536)), script->where(l));
        } else if (l.command == "quit") {
          quit = true;
        }
      } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", script->where(l), e.what()));
      }
    }
    if (quit) break;
    if (has_pending_cell && !loading) {  // a pick made during a load waits for it
      has_pending_cell = false;
      try {
        start_load(pending_cell, "");
      } catch (const Error& e) {
        load_error = fmt::format("{}: {}", pending_cell, e.what());
      }
    }
    double unframed_ms = ms_since(script_start);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();

    double t = glfwGetTime(), dt = std::min(t - last_t, 0.1);
    last_t = t;
    double x, y;
    glfwGetCursorPos(win, &x, &y);
    float dx = float(x - last_x), dy = float(y - last_y);
    last_x = x, last_y = y;
    glm::vec3 offset = cam.position - cam.target;
    float dist = std::max(glm::length(offset), 1.0f);
    glm::vec3 fwd = -offset / dist;
    glm::vec3 right = glm::normalize(glm::cross(fwd, up));
    bool left_now = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    if (left_now && !left_before) press_x = x, press_y = y, press_in_view = !io.WantCaptureMouse, dragging = false;
    if (left_now && std::hypot(x - press_x, y - press_y) > 3.0) dragging = true;
    // While a cell loads the 3D view takes no input: the camera and the pick belong to the cell on screen.
    const bool view_input = !loading;
    if (!left_now && left_before && press_in_view && !dragging && view_input) click(x, y);
    left_before = left_now;
    if (!io.WantCaptureMouse && view_input) {
      bool left = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      bool rightb = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
      bool middle = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
      // Orbit turns the eye about the target, mouse look turns the target about the eye; both
      // yaw about the up axis and pitch about the right axis, kept off the poles.
      auto turn = [&](glm::vec3 o, float yaw, float pitch) {
        o = o * std::cos(yaw) + glm::cross(up, o) * std::sin(yaw) + up * glm::dot(up, o) * (1 - std::cos(yaw));
        glm::vec3 r = glm::normalize(glm::cross(-o, up));
        glm::vec3 p =
            o * std::cos(pitch) + glm::cross(r, o) * std::sin(pitch) + r * glm::dot(r, o) * (1 - std::cos(pitch));
        return std::abs(glm::dot(glm::normalize(p), up)) < 0.99f ? p : o;
      };
      if (left && dragging && press_in_view) {
        // The same turn applied to eye and target about a pivot: the target (as turn() does to the eye
        // alone), or in orbit mode the picked point, which then stays where it is on the screen.
        glm::vec3 pivot = orbit && picked >= 0 ? picked_point : cam.target;
        auto rot = [](glm::vec3 v, glm::vec3 k, float a) {
          return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1 - std::cos(a));
        };
        float yaw = -dx * 0.005f, pitch = -dy * 0.005f;
        glm::vec3 f = rot(fwd, up, yaw);
        glm::vec3 r = glm::normalize(glm::cross(f, up));
        bool tilt = std::abs(glm::dot(glm::normalize(rot(f, r, pitch)), up)) < 0.99f;
        auto about = [&](glm::vec3 p) {
          glm::vec3 v = rot(p - pivot, up, yaw);
          return pivot + (tilt ? rot(v, r, pitch) : v);
        };
        cam.position = about(cam.position), cam.target = about(cam.target);
      }
      if (rightb && !orbit) cam.target = cam.position + turn(-offset, -dx * 0.003f, dy * 0.003f);
      if ((rightb && orbit) || middle) {
        glm::vec3 cam_up = glm::cross(right, fwd);
        glm::vec3 pan = (-right * dx + cam_up * dy) * dist * 0.002f;
        cam.position += pan, cam.target += pan;
      }
      if (input.scroll != 0.0) {
        if (orbit) cam.position = cam.target + (cam.position - cam.target) * std::pow(0.85f, float(input.scroll));
        else fly_speed = std::clamp(fly_speed * std::pow(1.25f, float(input.scroll)), 10.0f, 20000.0f);
      }
    }
    input.scroll = 0.0;
    if (!io.WantCaptureKeyboard && !view_input) {
      if (pressed(GLFW_KEY_ESCAPE)) press("ESCAPE");  // quitting stops the load
    } else if (!io.WantCaptureKeyboard) {
      float speed = float(dt) * fly_speed * (glfwGetKey(win, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 5.0f : 1.0f);
      glm::vec3 move(0.0f);
      if (glfwGetKey(win, GLFW_KEY_W) == GLFW_PRESS) move += fwd;
      if (glfwGetKey(win, GLFW_KEY_S) == GLFW_PRESS) move -= fwd;
      if (glfwGetKey(win, GLFW_KEY_D) == GLFW_PRESS) move += right;
      if (glfwGetKey(win, GLFW_KEY_A) == GLFW_PRESS) move -= right;
      if (glfwGetKey(win, GLFW_KEY_E) == GLFW_PRESS) move += up;
      if (glfwGetKey(win, GLFW_KEY_Q) == GLFW_PRESS) move -= up;
      cam.position += move * speed, cam.target += move * speed;
      static const std::pair<int, const char*> keys[] = {{GLFW_KEY_F1, "F1"},   {GLFW_KEY_F2, "F2"},
                                                          {GLFW_KEY_F3, "F3"},   {GLFW_KEY_F4, "F4"},
                                                          {GLFW_KEY_F5, "F5"},   {GLFW_KEY_F10, "F10"},
                                                          {GLFW_KEY_F12, "F12"}, {GLFW_KEY_ESCAPE, "ESCAPE"},
                                                          {GLFW_KEY_F, "F"},     {GLFW_KEY_T, "T"},
                                                          {GLFW_KEY_Y, "Y"}};
      for (const auto& [k, name] : keys)
        if (pressed(k)) press(name);
    }

    // The trace: started again if the view changed, its newest pass taken; it paces the frame while it runs.
    unframed_ms += tracer->update(*this, fw, fh);
    hovered_light = -1;  // the Lights panel sets it again while a row is under the mouse
    if (panels) draw_panels(*this);
    draw_load_progress(*this);
    ImGui::Render();
    if (fw > 0 && fh > 0 && renderer) {
      options.width = fw, options.height = fh;
      apply_highlight();
      if (tracer->wants_raster()) {  // not under a trace that covers the view
        renderer->draw(cam, options);
        renderer->present(fw, fh);
      }
      tracer->draw(*this, fw, fh);
      glViewport(0, 0, fw, fh);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      Clock::time_point shots = Clock::now();
      if (!script_shot.empty()) screenshot(script_shot), script_shot.clear();
      if (!pending_screenshot.empty()) screenshot(pending_screenshot), pending_screenshot.clear();
      unframed_ms += ms_since(shots);
      glfwSwapBuffers(win);
      frame_ms_sum += ms_since(frame_start) - unframed_ms;
      ++frames_timed;
      if (loading) ++loading->frames;
    }
    // While a cell loads, 30 frames a second are enough for the bar: the worker keeps the rest of the CPU
    // (under llvmpipe every frame is drawn by the CPU the build runs on).
    if (loading) std::this_thread::sleep_until(frame_start + std::chrono::milliseconds(33));
    if (wait > 0) --wait;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

int run_view(const DataOptions& data, const CellOptions& cell, const RenderChoices& choices,
             const std::string& script_path, Context& ctx) {
  // --renderer picks the view the window opens in: the rasterizer, the trace over it, or the split.
  std::optional<ViewMode> mode = choices.renderer == "raster"    ? std::optional(ViewMode::Raster)
                                 : choices.renderer == "trace"   ? std::optional(ViewMode::Trace)
                                 : choices.renderer == "compare" ? std::optional(ViewMode::Split)
                                                                 : std::nullopt;
  if (!mode) throw Error(fmt::format("lx view: --renderer '{}' is not raster, trace or compare", choices.renderer));
  // Read first: a bad script fails before any window opens.
  std::optional<Script> script;
  if (!script_path.empty()) script = read_script(script_path);
  if (!choices.model.empty()) {
    BuiltScene b = build_scene(data, cell, choices.model, choices.time, ctx, "lx view");
    ViewApp app(std::move(b.lw), choices, ctx);
    app.library = std::move(b.library);
    app.load_model(std::move(b.scene));
    app.tracer->set_view(*mode);
    return app.run(script ? &*script : nullptr);
  }
  ViewApp app(load_world(data, ctx), choices, ctx);
  app.build = cell.build;
  app.load_cell(cell.cell);
  app.tracer->set_view(*mode);
  return app.run(script ? &*script : nullptr);
}

}  // namespace lx::cli
