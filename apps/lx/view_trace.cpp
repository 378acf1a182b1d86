#include "lx/view_trace.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "lx/view_app.h"
#include "raster/gl_program.h"
#include "raster/image_diff.h"
#include "tes3/textures.h"

namespace lx::cli {

namespace {

using Clock = std::chrono::steady_clock;

// A script's `trace N` fails when the window has not shown N samples by then: generous, for llvmpipe on two
// cores under a sanitizer.
constexpr std::chrono::seconds kScriptTimeout{300};
// While a trace runs the UI is held to this frame rate: with no vsync (Xvfb, some drivers) the loop would
// otherwise spin, and under llvmpipe every frame is drawn by the CPU the trace runs on.
constexpr std::chrono::microseconds kFramePeriod{16667};
// How often the split view's difference is made again when no new pass came (the raster can change alone:
// MSAA, glow, debug lights). Each time reads the frame back and compares it on the UI thread: at 1280x720 on
// llvmpipe, every 0.25 s was nearly every frame and took the split to 2.5x the raster view's frame time.
constexpr double kDiffRefreshSeconds = 2.0;

// Scene, fog, camera, lights and every option equal: the same picture (the types' defaulted ==).
bool same_job(const TraceJob& a, const TraceJob& b) {
  return a.scene == b.scene && a.fog == b.fog && a.camera == b.camera && a.lights == b.lights &&
         a.options == b.options;
}

void upload(GLuint texture, int w, int h, const uint8_t* rgba) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

// The GL state the trace quad changes, put back as it was: the rasterizer and ImGui's backend set what they
// need, but neither should find a scissor or a program of ours.
struct SavedState {
  GLint program, vao, texture, active, draw_fb, read_fb, unpack_align, unpack_row, viewport[4];
  GLboolean depth, blend, cull, scissor;
  SavedState() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_align);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &unpack_row);
    glGetIntegerv(GL_VIEWPORT, viewport);
    depth = glIsEnabled(GL_DEPTH_TEST), blend = glIsEnabled(GL_BLEND), cull = glIsEnabled(GL_CULL_FACE);
    scissor = glIsEnabled(GL_SCISSOR_TEST);
  }
  ~SavedState() {
    auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
    set(GL_DEPTH_TEST, depth), set(GL_BLEND, blend), set(GL_CULL_FACE, cull), set(GL_SCISSOR_TEST, scissor);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_align);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, unpack_row);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_fb));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fb));
    glBindTexture(GL_TEXTURE_2D, GLuint(texture));
    glActiveTexture(GLenum(active));
    glBindVertexArray(GLuint(vao));
    glUseProgram(GLuint(program));
  }
};

}  // namespace

std::string_view view_mode_name(ViewMode m) {
  switch (m) {
    case ViewMode::Raster: return "raster";
    case ViewMode::Trace: return "trace";
    case ViewMode::Split: return "split";
  }
  return "raster";
}

std::optional<ViewMode> parse_view_mode(std::string_view s) {
  for (ViewMode m : {ViewMode::Raster, ViewMode::Trace, ViewMode::Split})
    if (s == view_mode_name(m)) return m;
  return std::nullopt;
}

// --- TraceWorker ---

TraceWorker::TraceWorker(scene::TextureDecoder decoder) : decoder_(std::move(decoder)) {}

TraceWorker::~TraceWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    pending_.reset();
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

uint64_t TraceWorker::start(TraceJob job) {
  uint64_t id;
  {
    std::lock_guard lock(mutex_);
    id = ++next_id_;
    latest_ = id;
    pending_ = std::move(job);
    pending_id_ = id;
  }
  cv_.notify_all();  // a held job wakes and sees it is not the latest
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  return id;
}

void TraceWorker::stop() {
  {
    std::lock_guard lock(mutex_);
    latest_ = ++next_id_;
    pending_.reset();
  }
  cv_.notify_all();
}

bool TraceWorker::take(uint64_t job, uint64_t seen, TracePass& out) {
  std::lock_guard lock(mutex_);
  if (published_.job != job || published_.serial == seen) return false;
  out.job = published_.job, out.serial = published_.serial;
  out.width = published_.width, out.height = published_.height, out.samples = published_.samples;
  out.rays_per_second = published_.rays_per_second;
  out.rgba.swap(published_.rgba);
  return true;
}

bool TraceWorker::hold(int samples, uint64_t job) {
  bool ok = true;
  {
    std::lock_guard lock(mutex_);
    // A worker that is not held (nor done) is tracing state_.samples + 1; every publish checks the hold under
    // this mutex, so what it says now is what it will do.
    if (samples > 0 && state_.job == job) {
      bool stopped = state_.phase == "held" || state_.phase == "done";
      ok = state_.samples < samples || (state_.samples == samples && stopped);
    }
    stop_at_ = samples;
  }
  cv_.notify_all();
  return ok;
}

TraceWorker::State TraceWorker::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

std::vector<std::string> TraceWorker::take_warnings() {
  std::lock_guard lock(mutex_);
  return std::exchange(warnings_, {});
}

void TraceWorker::run() {
  std::shared_ptr<scene::Scene> scene;
  std::unique_ptr<trace::Tracer> tracer;
  uint64_t serial = 0;
  for (;;) {
    TraceJob job;
    uint64_t id = 0;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return quit_.load() || pending_.has_value(); });
      if (quit_) break;
      job = std::move(*pending_);
      id = pending_id_;
      pending_.reset();
      state_.job = id;
      state_.samples = 0;
      state_.phase = job.scene != scene || !tracer ? "building" : "tracing";
    }
    // Read from the tracer's threads: a newer job, or quitting, stops this one within a tile.
    auto live = [&] { return !quit_.load(std::memory_order_relaxed) && latest_.load(std::memory_order_relaxed) == id; };
    try {
      if (job.scene != scene || !tracer) {
        tracer.reset();  // it reads the copy it was built on
        scene = job.scene;
        tracer = std::make_unique<trace::Tracer>(*scene, decoder_);  // if it throws, the next job tries again
        std::lock_guard lock(mutex_);
        for (const std::string& w : tracer->warnings()) warnings_.push_back(w);
        if (state_.job == id) state_.phase = "tracing";
      }
      if (!live()) continue;
      // Only this thread reads the copy now: the window's lights and fog go into it between renders.
      scene->lights = std::move(job.lights);
      scene->environment.fog = job.fog;
      const int cap = job.options.spp;
      double held_s = 0.0;  // time spent held, left out of the rays per second
      trace::ProgressCallback progress = [&](const trace::TraceProgress&) { return live(); };
      trace::PassCallback on_pass = [&](const trace::TraceResult& r, int samples) {
        std::unique_lock lock(mutex_);
        if (!live()) return;
        published_.job = id;
        published_.serial = ++serial;
        published_.width = r.color.width, published_.height = r.color.height;
        published_.samples = samples;
        double busy = r.stats.seconds - held_s;
        published_.rays_per_second = busy > 0.0 ? double(r.stats.rays()) / busy : 0.0;
        published_.rgba.assign(r.rgba8.begin(), r.rgba8.end());
        state_.samples = samples;
        // A hold: wait here, between passes, until it is lifted or raised, or the job is replaced.
        if (stop_at_ > 0 && samples >= stop_at_ && samples < cap) {
          state_.phase = "held";
          auto t0 = std::chrono::steady_clock::now();
          cv_.wait(lock, [&] { return !live() || stop_at_ == 0 || samples < stop_at_; });
          held_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (state_.job == id) state_.phase = "tracing";
        }
      };
      trace::TraceResult r = tracer->render(job.camera, job.options, progress, on_pass);
      std::lock_guard lock(mutex_);
      for (const std::string& w : tracer->warnings()) warnings_.push_back(w);
      if (state_.job == id && !r.cancelled) state_.phase = "done";
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      state_.error = e.what();
      state_.error_job = id;
      if (state_.job == id) state_.phase = "error";
    }
  }
  tracer.reset();
}

// --- ViewTracer ---

ViewTracer::ViewTracer(const RenderChoices& c)
    : base_(trace_options(c)), compare_tolerance_(c.compare_tolerance), worker_(tes3::texture_decoder()) {
  base_.progressive_every = 1;
  int cores = int(std::thread::hardware_concurrency());
  threads_ = c.threads > 0 ? c.threads : std::max(1, cores - 1);
  base_.threads = threads_;
  // --spp caps the window's trace when it is on the command line (its default, 4, is lx render's one-off
  // picture and too few to watch refine); otherwise it refines up to 1024 samples.
  spp_cap_ = c.spp_given ? c.spp : 1024;
}

ViewTracer::~ViewTracer() {
  worker_.stop();
  if (program_) {
    glDeleteProgram(program_);
    glDeleteVertexArrays(1, &vao_);
    GLuint tex[2] = {trace_tex_, diff_tex_};
    glDeleteTextures(2, tex);
  }
}  // worker_ joins here

TraceJob ViewTracer::desired(ViewApp& app, int fw, int fh) const {
  TraceJob j;
  j.scene = copy_;
  j.lights = app.scene.lights;  // as the Lights panel left them
  j.fog = app.scene.environment.fog && app.options.fog;
  j.camera = app.cam;
  j.options = base_;
  j.options.width = fw, j.options.height = fh;
  j.options.spp = spp_cap_;
  // The light model as the Render panel shows it now (the command line's until it is changed there).
  j.options.attenuation = app.options.attenuation;
  j.options.light_mode = app.options.light_mode;
  j.options.max_lights = app.options.max_lights;
  return j;
}

void ViewTracer::post(TraceJob job) {
  current_ = job;
  current_id_ = worker_.start(std::move(job));
  have_pass_ = new_pass_ = diff_ready_ = shown_drawn_ = false;
  shown_samples_ = 0;
  shown_mrays_ = 0.0;
}

void ViewTracer::cancel() {
  worker_.stop();
  current_.reset();
  current_id_ = 0;
  have_pass_ = new_pass_ = diff_ready_ = shown_drawn_ = false;
  shown_samples_ = 0;
}

void ViewTracer::lift_hold() { worker_.hold(0, current_id_); }

double ViewTracer::update(ViewApp& app, int fw, int fh) {
  // The UI's time for the frame before this one, from the end of the last pacing sleep; then the pacing.
  Clock::time_point now = Clock::now();
  if (frame_start_ != Clock::time_point{}) {
    double ms = std::chrono::duration<double, std::milli>(now - frame_start_).count();
    ui_frame_ms_ = ui_frame_ms_ == 0.0 ? ms : ui_frame_ms_ * 0.9 + ms * 0.1;
  }
  double slept_ms = 0.0;
  if (status().running && now < pace_until_) {
    std::this_thread::sleep_until(pace_until_);
    Clock::time_point after = Clock::now();
    slept_ms = std::chrono::duration<double, std::milli>(after - now).count();
    now = after;
  }
  frame_start_ = now;
  pace_until_ = now + kFramePeriod;

  for (const std::string& w : worker_.take_warnings())
    if (std::find(reported_.begin(), reported_.end(), w) == reported_.end()) {
      app.ctx.warn("trace: " + w);
      reported_.push_back(w);
    }
  TraceWorker::State ws = worker_.state();
  if (current_ && ws.error_job == current_id_ && error_reported_ != current_id_) {
    app.ctx.warn("trace: " + ws.error);
    error_reported_ = current_id_;
  }
  if (wait_passes_ && current_ && ws.error_job == current_id_)
    throw Error(fmt::format("{}: trace {}: {}", wait_where_, wait_passes_, ws.error));

  if (view_ == ViewMode::Raster) {
    if (current_) cancel();
    return slept_ms;
  }
  if (fw <= 0 || fh <= 0) return slept_ms;
  if (scene_dirty_ || !copy_) {
    copy_ = std::make_shared<scene::Scene>(app.scene);
    scene_dirty_ = false;
  }
  TraceJob want = desired(app, fw, fh);
  if (!current_ || restart_ || !same_job(*current_, want)) {
    restart_ = false;
    post(std::move(want));
  }
  wait_updated_ = true;

  TracePass pass;
  if (!worker_.take(current_id_, shown_serial_, pass)) return slept_ms;
  shown_serial_ = pass.serial;
  trace_image_ = raster::Image();
  trace_image_.width = uint32_t(pass.width), trace_image_.height = uint32_t(pass.height);
  trace_image_.pixels = std::move(pass.rgba);
  shown_samples_ = pass.samples;
  shown_mrays_ = pass.rays_per_second / 1e6;
  have_pass_ = new_pass_ = true;
  shown_drawn_ = false;
  return slept_ms;
}

bool ViewTracer::wants_raster() const { return view_ != ViewMode::Trace || !have_pass_; }

void ViewTracer::ensure_gl() {
  if (program_) return;
  const char* vs = R"(#version 330 core
out vec2 uv;
void main() {
  // One triangle over the whole view; v = 0 at the top, as the image's rows go.
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  uv = vec2((p.x + 1.0) * 0.5, (1.0 - p.y) * 0.5);
  gl_Position = vec4(p, 0.0, 1.0);
})";
  const char* fs = R"(#version 330 core
in vec2 uv;
uniform sampler2D image;
out vec4 colour;
void main() { colour = vec4(texture(image, uv).rgb, 1.0); }
)";
  program_ = raster::link_program(vs, fs, "lx view: the trace view's shader");
  u_image_ = glGetUniformLocation(program_, "image");
  glGenVertexArrays(1, &vao_);  // core profile: a draw needs one bound, even with no attributes
  GLuint tex[2];
  glGenTextures(2, tex);
  trace_tex_ = tex[0], diff_tex_ = tex[1];
  for (GLuint t : tex) {
    glBindTexture(GL_TEXTURE_2D, t);
    // Nearest: a texel per framebuffer pixel, the bytes the tracer wrote.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
}

void ViewTracer::draw(ViewApp& app, int fw, int fh) {
  if (view_ == ViewMode::Raster || !have_pass_) return;
  SavedState saved;
  ensure_gl();
  if (new_pass_) upload(trace_tex_, int(trace_image_.width), int(trace_image_.height), trace_image_.pixels.data());
  const bool split = view_ == ViewMode::Split;
  double t = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  if (split && app.renderer && (new_pass_ || !diff_ready_ || t - diff_time_ > kDiffRefreshSeconds)) {
    // As lx render --renderer compare: the trace against the raster, matching pixels dimmed, differing red.
    raster::Image ri = app.renderer->read();
    if (ri.width == trace_image_.width && ri.height == trace_image_.height) {
      raster::DiffOptions d;
      d.tolerance = compare_tolerance_;
      raster::DiffResult r = raster::diff_images(trace_image_, ri, d);
      upload(diff_tex_, int(r.diff.width), int(r.diff.height), r.diff.pixels.data());
      diff_ready_ = true;
      diff_time_ = t;
    }
  }
  new_pass_ = false;

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fw, fh);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_);
  glUniform1i(u_image_, 0);
  glBindVertexArray(vao_);
  glActiveTexture(GL_TEXTURE0);
  if (!split) {
    glDisable(GL_SCISSOR_TEST);
    glBindTexture(GL_TEXTURE_2D, trace_tex_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  } else {
    // Thirds: raster (presented already) | trace | difference, each the same region of its own picture.
    int a = fw / 3, b = 2 * fw / 3;
    glEnable(GL_SCISSOR_TEST);
    glScissor(a, 0, b - a, fh);
    glBindTexture(GL_TEXTURE_2D, trace_tex_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (diff_ready_) {
      glScissor(b, 0, fw - b, fh);
      glBindTexture(GL_TEXTURE_2D, diff_tex_);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
  }
  shown_drawn_ = true;
}

ViewTracer::Status ViewTracer::status() const {
  Status s;
  s.view = view_;
  s.spp_cap = spp_cap_;
  s.samples = shown_samples_;
  s.mrays_per_s = shown_mrays_;
  s.ui_frame_ms = ui_frame_ms_;
  s.threads = threads_;
  if (!current_) {
    s.phase = "off";
    return s;
  }
  TraceWorker::State ws = worker_.state();
  if (ws.error_job == current_id_) s.phase = "error";
  else if (ws.job == current_id_) s.phase = ws.phase;
  else s.phase = "building";  // posted, not taken up yet
  s.running = s.phase == "building" || s.phase == "tracing";
  return s;
}

nlohmann::json ViewTracer::state_json() const {
  Status s = status();
  return {{"running", s.running}, {"samples", s.samples},  {"spp_cap", s.spp_cap},
          {"mrays_per_s", s.mrays_per_s}, {"view", std::string(view_mode_name(s.view))}, {"phase", s.phase}};
}

void ViewTracer::set_view(ViewMode m) {
  if (view_ == ViewMode::Raster && m != ViewMode::Raster) lift_hold();  // started by hand: no script hold
  view_ = m;
}

void ViewTracer::toggle() { set_view(view_ == ViewMode::Raster ? ViewMode::Trace : ViewMode::Raster); }

void ViewTracer::cycle_view() { set_view(ViewMode((int(view_) + 1) % 3)); }

bool ViewTracer::set_option(const std::string& name, const std::string& value) {
  if (name == "view") {
    std::optional<ViewMode> m = parse_view_mode(value);
    if (!m) throw Error(fmt::format("set view: '{}' is not raster, trace or split", value));
    set_view(*m);
    return true;
  }
  if (name == "trace-spp") {
    char* end = nullptr;
    long n = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end || n < 1 || n > 65536)
      throw Error(fmt::format("set trace-spp: '{}' is not a number from 1 to 65536", value));
    spp_cap_ = int(n);
    lift_hold();
    return true;
  }
  return false;
}

void ViewTracer::script_trace(int passes, const std::string& where) {
  if (passes > spp_cap_)
    throw Error(fmt::format("trace {}: more samples than the cap, {} (set trace-spp)", passes, spp_cap_));
  if (view_ == ViewMode::Raster) set_view(ViewMode::Trace);
  wait_passes_ = passes;
  wait_where_ = where;
  wait_updated_ = false;
  wait_deadline_ = Clock::now() + kScriptTimeout;
  // The running trace stops at `passes` unless it is past them already: then it starts again.
  if (!worker_.hold(passes, current_id_) && current_) restart_ = true;
}

bool ViewTracer::script_waiting() {
  if (!wait_passes_) return false;
  if (wait_updated_ && current_ && have_pass_ && shown_drawn_ && shown_samples_ >= wait_passes_) {
    wait_passes_ = 0;
    return false;
  }
  if (Clock::now() > wait_deadline_)
    throw Error(fmt::format("{}: trace {}: the window showed {} samples per pixel in {} s", wait_where_,
                            wait_passes_, shown_samples_, kScriptTimeout.count()));
  return true;
}

void ViewTracer::panel() {
  Status s = status();
  ImGui::Separator();
  ImGui::TextUnformatted("Trace");
  if (ImGui::Button(view_ == ViewMode::Raster ? "Start (T)" : "Stop (T)")) toggle();
  ImGui::SameLine();
  ImGui::TextUnformatted("view (Y):");
  int mode = int(view_);
  for (ViewMode m : {ViewMode::Raster, ViewMode::Trace, ViewMode::Split}) {
    if (m != ViewMode::Raster) ImGui::SameLine();
    if (ImGui::RadioButton(std::string(view_mode_name(m)).c_str(), &mode, int(m))) set_view(m);
  }
  int cap = spp_cap_;
  if (ImGui::InputInt("spp cap", &cap, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue))
    set_option("trace-spp", std::to_string(std::clamp(cap, 1, 65536)));
  ImGui::Text("%d / %d samples, %.2f Mrays/s, %s", s.samples, s.spp_cap, s.mrays_per_s, s.phase.c_str());
  if (s.phase == "held" && ImGui::Button("Go on to the cap")) lift_hold();
  ImGui::Text("UI %.1f ms a frame; %d trace thread%s", s.ui_frame_ms, s.threads, s.threads == 1 ? "" : "s");
}

void ViewTracer::overlay() {
  if (view_ == ViewMode::Raster) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  auto label = [&](ImVec2 at, const std::string& text) {
    ImVec2 size = ImGui::CalcTextSize(text.c_str());
    dl->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + size.x + 3, at.y + size.y + 2), IM_COL32(0, 0, 0, 160));
    dl->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
  };
  Status s = status();
  label(ImVec2(8, io.DisplaySize.y - 24),
        fmt::format("trace: {} / {} spp, {:.2f} Mrays/s, {}", s.samples, s.spp_cap, s.mrays_per_s, s.phase));
  if (view_ == ViewMode::Split) {
    float third = io.DisplaySize.x / 3.0f;
    const char* names[] = {"raster", "trace", "difference"};
    for (int k = 0; k < 3; ++k) label(ImVec2(third * float(k) + 8, io.DisplaySize.y - 48), names[k]);
  }
}

}  // namespace lx::cli
