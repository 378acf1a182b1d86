// lx view's ray tracer: the current view traced progressively on a worker
// thread (one sample per pixel a pass, each pass shown as it comes), drawn
// over the window as the trace alone or as raster | trace | difference.
//
// The worker owns a trace::Tracer built over a copy of the window's scene:
// the Tracer reads its scene in place for as long as it lives (meshes, and
// the lights and environment at every render), so a copy that only the
// worker touches lets the viewer switch lights, load cells and frame
// cameras on its own thread without waiting for a render to stop. The copy
// is made again after a cell change (scene_changed) and the Tracer rebuilt
// from it; lights and fog are written into it by the worker between renders,
// since the Tracer reads them per render (no rebuild for a light switch).
//
// Each frame the UI thread compares what the window shows (camera, size,
// options, lights) with what the running trace was started with and posts
// a new job when they differ; the worker's progress callback sees the newer
// job and stops within a tile, so a camera drag never blocks the UI. Passes
// are handed over under a mutex (image, sample count, rays per second) and
// uploaded to a GL texture only when a new one came.
//
// The trace options are lx render --renderer trace's (trace_options of the
// command line: seed, shadows, light samples, sampling, bounces...), with
// the light model the Render panel shows now (attenuation, light mode, max
// lights, fog), the framebuffer's size, progressive_every = 1, spp = the cap,
// and threads = --threads, else one fewer than the cores (at least 1): the
// UI thread, and llvmpipe's rasterizer threads where there is no GPU, keep a
// core, so frames stay smooth while the trace runs. The picture does not
// depend on the thread count, only on the seed.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "lx/render_options.h"
#include "raster/image.h"
#include "scene/scene.h"
#include "scene/texture_data.h"
#include "trace/trace.h"

namespace lx::cli {

struct ViewApp;

// raster: the rasterizer alone (no trace runs); trace: the trace over the
// whole view (the rasterizer's frame until its first pass); split: three
// vertical thirds, raster | trace | difference, each the same third of its
// own full-size picture (the difference as lx render --renderer compare
// makes it: raster::diff_images of the trace against the raster, with
// --compare-tolerance).
enum class ViewMode { Raster, Trace, Split };
std::string_view view_mode_name(ViewMode m);
std::optional<ViewMode> parse_view_mode(std::string_view s);

// What one trace is of.
struct TraceJob {
  std::shared_ptr<scene::Scene> scene;  // the worker's copy: once posted, nothing else reads or writes it
  std::vector<scene::PointLight> lights;  // written into the copy before the render
  bool fog = false;                       // likewise its environment's fog
  scene::Camera camera;
  trace::TraceOptions options;  // progressive_every 1 for a pass at a time
};

// The newest pass of a job.
struct TracePass {
  uint64_t job = 0, serial = 0;  // serial: one more for every pass published, whatever the job
  int width = 0, height = 0, samples = 0;
  double rays_per_second = 0.0;  // over the job so far
  std::vector<uint8_t> rgba;     // rows top to bottom
};

// The worker thread and its hand-off, without GL or a window (tests drive
// it alone). One job at a time: a new one replaces the one before, which
// stops within a tile; passes are published under the mutex; the Tracer is
// built on the worker (the UI never waits for a BVH) and kept while jobs
// name the same scene copy.
class TraceWorker {
 public:
  explicit TraceWorker(scene::TextureDecoder decoder);
  ~TraceWorker();  // stops the job and joins
  TraceWorker(const TraceWorker&) = delete;
  TraceWorker& operator=(const TraceWorker&) = delete;

  // Replaces the job; returns its id (starting at 1).
  uint64_t start(TraceJob job);
  void stop();
  // The newest pass of `job` when its serial is not `seen` (moved out: the next take waits for another).
  bool take(uint64_t job, uint64_t seen, TracePass& out);
  // Holds every job after `samples` samples per pixel, between passes, until the hold is lifted (0) or raised.
  // False when `job` cannot stop there (it has published more, or is tracing past it): restart it.
  bool hold(int samples, uint64_t job);

  struct State {
    uint64_t job = 0;  // the job the worker has taken up (0: none yet)
    int samples = 0;   // its last pass
    std::string phase = "off";  // building, tracing, held, done, error (of `job`)
    std::string error;          // the last failure, of error_job
    uint64_t error_job = 0;
  };
  State state() const;
  // The Tracer's warnings since the last call (building and rendering).
  std::vector<std::string> take_warnings();

 private:
  void run();

  scene::TextureDecoder decoder_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<TraceJob> pending_;
  uint64_t pending_id_ = 0, next_id_ = 0;
  int stop_at_ = 0;
  TracePass published_;
  State state_;
  std::vector<std::string> warnings_;
  std::atomic<uint64_t> latest_{0};  // the newest job posted; the progress callback stops older ones
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

class ViewTracer {
 public:
  // Throws lx::Error for trace choices that name nothing (--shadows fuzzy),
  // before any window opens.
  explicit ViewTracer(const RenderChoices& choices);
  // Stops and joins the worker; the GL objects go (the context must be current).
  ~ViewTracer();
  ViewTracer(const ViewTracer&) = delete;
  ViewTracer& operator=(const ViewTracer&) = delete;

  // The window's scene was replaced (a cell or model loaded): the next
  // update copies it and the worker builds a new Tracer.
  void scene_changed() { scene_dirty_ = true; }

  // Each frame on the UI thread, before the panels: restarts the trace when
  // the view or its options changed, takes the newest pass, reports the
  // worker's warnings and errors. While a trace runs it first holds the
  // frame to 60 a second (returns the milliseconds it slept, which are no
  // part of the frame's work). Throws lx::Error "FILE:LINE: trace N: ..."
  // when the trace a script waits for failed.
  double update(ViewApp& app, int fw, int fh);
  // Whether this frame needs the rasterizer's picture (raster and split
  // views, and the trace view until its first pass).
  bool wants_raster() const;
  // After the rasterizer's frame is presented, before ImGui draws: the trace
  // and the difference over the view, as the mode says.
  void draw(ViewApp& app, int fw, int fh);
  // The Render panel's Trace section, and the overlay (samples, Mrays/s; the
  // split's labels), both ImGui calls between NewFrame and Render.
  void panel();
  void overlay();

  ViewMode view() const { return view_; }
  void set_view(ViewMode m);
  void toggle();      // T: raster <-> trace
  void cycle_view();  // Y: raster, trace, split
  // `set view raster|trace|split`, `set trace-spp N`; false for other names.
  bool set_option(const std::string& name, const std::string& value);

  // Script `trace PASSES`: shows the trace (if the raster alone was shown),
  // lets it run to PASSES samples per pixel and holds it there (a restart,
  // a camera move say, traces the new view to PASSES again; T, the panel or
  // `set trace-spp` let it go on to the cap); script_waiting is true until
  // the window has drawn that pass, and throws "FILE:LINE: trace N: ..."
  // after 300 s. `where` is the script's FILE:LINE.
  void script_trace(int passes, const std::string& where);
  bool script_waiting();

  struct Status {
    bool running = false;  // a job is being built or traced (not held, done or stopped)
    int samples = 0;       // samples per pixel of the pass shown (0: none yet for this view)
    int spp_cap = 0;
    double mrays_per_s = 0.0;
    ViewMode view = ViewMode::Raster;
    std::string phase;         // off, building, tracing, held, done, error
    double ui_frame_ms = 0.0;  // the UI thread's work a frame (the pacing sleep left out), smoothed
    int threads = 0;
  };
  Status status() const;
  // For `state`: {running, samples, spp_cap, mrays_per_s, view, phase}.
  nlohmann::json state_json() const;

 private:
  TraceJob desired(ViewApp& app, int fw, int fh) const;
  void post(TraceJob job);
  void cancel();
  void lift_hold();
  void ensure_gl();

  // Set once from the command line.
  trace::TraceOptions base_;
  int threads_ = 1;
  int compare_tolerance_ = 8;

  ViewMode view_ = ViewMode::Raster;
  int spp_cap_ = 1024;
  bool scene_dirty_ = true;
  std::shared_ptr<scene::Scene> copy_;  // made on the UI thread, then only the worker's
  std::optional<TraceJob> current_;     // what the trace now running (or held, or done) was started with
  uint64_t current_id_ = 0;
  bool restart_ = false;  // trace the same view again (a script's hold below what it has shown)
  uint64_t shown_serial_ = 0;
  int shown_samples_ = 0;
  double shown_mrays_ = 0.0;
  raster::Image trace_image_;  // the pass shown, for the difference
  bool have_pass_ = false;     // trace_image_ is of current_
  bool new_pass_ = false;      // taken this frame: to upload, and the split's difference is due
  bool shown_drawn_ = false;   // trace_image_ has been drawn into the window
  bool diff_ready_ = false;
  double diff_time_ = -1.0;
  std::vector<std::string> reported_;  // warnings printed, once each
  uint64_t error_reported_ = 0;
  // Script wait.
  int wait_passes_ = 0;
  bool wait_updated_ = false;  // an update has compared the view since the command
  std::string wait_where_;
  std::chrono::steady_clock::time_point wait_deadline_;
  // Frame pacing while a trace runs, and the UI's own time a frame.
  std::chrono::steady_clock::time_point frame_start_{}, pace_until_{};
  double ui_frame_ms_ = 0.0;
  // GL, made on the first draw with the window's context current.
  unsigned program_ = 0, vao_ = 0, trace_tex_ = 0, diff_tex_ = 0;
  int u_image_ = -1;

  TraceWorker worker_;
};

}  // namespace lx::cli
