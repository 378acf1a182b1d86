// lx view as a user sees it: the real window under an Xvfb of its own, driven
// by a script, with the viewer's own frame clock (`state`'s frame_ms: events,
// input, panels, drawing and swap, averaged over the frames since the last
// `state`). On this project's machines the window's OpenGL is llvmpipe, so
// these are software-rendering figures and the 3D view dominates the frame.
//
//   BM_ViewPanels: the sample hall at 1280x720, the same camera, panels shown
//     then hidden. Counters: frame_ms_panels, frame_ms_hidden, panels_pct (the
//     panels' share of a frame: (shown - hidden) / shown). Target: under 10%.
//   BM_ViewWhileTracing: the same view with the in-window ray tracer refining
//     on its worker thread (the trace view, then the raster | trace |
//     difference split, which draws the rasterizer too), against the raster
//     view alone. The UI is paced to 60 frames a second while a trace runs
//     (Xvfb has no vsync); frame_ms leaves that sleep out. Counters:
//     frame_ms_raster, frame_ms_tracing, frame_ms_split, ratio, ratio_split
//     (target: within 2x), trace_samples, trace_mrays_per_s.
// Each runs one viewer process; the warm-up frames (shader programs, ImGui's
// font atlas) are left out of the averages.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/mapped_file.h"
#include "lx/xvfb_test_util.h"

namespace {

using namespace lx;
namespace fs = std::filesystem;

fs::path temp_dir(const char* name) {
  std::string t = (fs::temp_directory_path() / (std::string(name) + "-XXXXXX")).string();
  return ::mkdtemp(t.data()) ? fs::path(t) : fs::temp_directory_path() / name;
}

test::Xvfb& display() {
  static test::Xvfb x;
  return x;
}

double frame_ms(const nlohmann::json& j) { return j["frame_ms"].is_number() ? j["frame_ms"].get<double>() : 0.0; }

// Runs `script` (with {dir} replaced by the run's folder) at 1280x720 and
// returns each state file named in `states`.
std::vector<nlohmann::json> run_script(benchmark::State& state, std::string script, const std::vector<std::string>& states) {
  if (!display().ready()) {
    state.SkipWithError("no Xvfb (/usr/bin/Xvfb): the viewer needs a display");
    return {};
  }
  fs::path dir = temp_dir("lxbench-view");
  for (size_t at; (at = script.find("{dir}")) != std::string::npos;) script.replace(at, 5, dir.string());
  test::ViewRun r = test::run_view(display(), dir, script, {"--width", "1280", "--height", "720"});
  std::vector<nlohmann::json> out;
  if (r.code != 0) {
    state.SkipWithError(("lx view failed: " + r.err).c_str());
  } else {
    for (const std::string& s : states) out.push_back(nlohmann::json::parse(read_file(dir / s)));
  }
  fs::remove_all(dir);
  return out;
}

void BM_ViewPanels(benchmark::State& state) {
  for (auto _ : state) {
    std::vector<nlohmann::json> j = run_script(state,
                                               "set panels on\nwait 20\nstate {dir}/warm1.json\nwait 150\n"
                                               "state {dir}/on.json\nset panels off\nwait 20\n"
                                               "state {dir}/warm2.json\nwait 150\nstate {dir}/off.json\nquit\n",
                                               {"on.json", "off.json"});
    if (j.size() != 2) return;
    double ms[2] = {frame_ms(j[0]), frame_ms(j[1])};
    state.SetIterationTime((ms[0] + ms[1]) * 150 / 1000.0);
    state.counters["frame_ms_panels"] = ms[0];
    state.counters["frame_ms_hidden"] = ms[1];
    state.counters["panels_pct"] = ms[0] > 0 ? 100.0 * (ms[0] - ms[1]) / ms[0] : 0.0;
  }
}
BENCHMARK(BM_ViewPanels)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ViewWhileTracing(benchmark::State& state) {
  for (auto _ : state) {
    // The cap high enough that the tracer is still refining while the frames are timed.
    std::vector<nlohmann::json> j =
        run_script(state,
                   "set panels on\nwait 20\nstate {dir}/warm1.json\nwait 100\nstate {dir}/raster.json\n"
                   "set trace-spp 4096\nset view trace\nwait 20\nstate {dir}/warm2.json\nwait 100\n"
                   "state {dir}/trace.json\nset view split\nwait 20\nstate {dir}/warm3.json\nwait 100\n"
                   "state {dir}/split.json\nquit\n",
                   {"raster.json", "trace.json", "split.json"});
    if (j.size() != 3) return;
    double ms[3] = {frame_ms(j[0]), frame_ms(j[1]), frame_ms(j[2])};
    // Still refining when the timed frames ended: otherwise the figure is of a finished picture.
    if (!j[1]["trace"]["running"].get<bool>()) state.SkipWithError("the trace finished before the frames were timed");
    state.counters["trace_samples"] = j[1]["trace"]["samples"].get<double>();
    state.counters["trace_mrays_per_s"] = j[1]["trace"]["mrays_per_s"].get<double>();
    state.SetIterationTime((ms[0] + ms[1] + ms[2]) * 100 / 1000.0);
    state.counters["frame_ms_raster"] = ms[0];
    state.counters["frame_ms_tracing"] = ms[1];
    state.counters["frame_ms_split"] = ms[2];
    state.counters["ratio"] = ms[0] > 0 ? ms[1] / ms[0] : 0.0;
    state.counters["ratio_split"] = ms[0] > 0 ? ms[2] / ms[0] : 0.0;
  }
}
BENCHMARK(BM_ViewWhileTracing)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
