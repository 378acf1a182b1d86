// The ray tracer in lx view's window, end to end under Xvfb (xvfb_test_util.h):
// the progressive trace the window shows after N passes equals lx render
// --renderer trace --spp N of the same view and seed; a camera move restarts
// the samples (and a light switched off traces again), a cell change
// traces the new cell; the split view's
// thirds are lx render --renderer compare's raster, trace and difference in
// the same places. And the worker alone, in-process with no window: a new
// job replaces the running one, a hold stops it between passes, and what it
// hands over is the all-at-once render.
#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "lx/cli_test_support.h"
#include "lx/view_script.h"
#include "lx/view_trace.h"
#include "lx/world_options.h"
#include "lx/xvfb_test_util.h"
#include "raster/golden_test_util.h"
#include "tes3/textures.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

// Small enough for llvmpipe on two cores under a sanitizer; divisible by 3 for the split's thirds.
constexpr int kW = 192, kH = 108;
// The sample hall, from where --view auto puts the camera at this size, and a second view of it
// (nearer the far wall, looking a little to the left).
const char* kEye = "-790.4,-627.2,144";
const char* kAt = "208,156.8,104";
const char* kEye2 = "-300,-200,160";
const char* kAt2 = "300,300,90";
// Soft shadows with few samples a light, and a seed other than the default: both must reach the window's
// trace as lx render makes them.
const std::vector<std::string> kTraceOptions = {"--light-samples", "4", "--seed", "7"};

class ViewTraceCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { xvfb_ = new test::Xvfb(); }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!xvfb_->ready()) GTEST_SKIP() << "no Xvfb (/usr/bin/Xvfb, Debian's xvfb): the viewer needs a display";
  }

  // lx view at kW x kH on the first camera, with the trace options.
  test::ViewRun view(const std::string& script) {
    std::vector<std::string> args = {"--width", std::to_string(kW), "--height", std::to_string(kH),
                                     "--camera", kEye, "--look-at", kAt};
    args.insert(args.end(), kTraceOptions.begin(), kTraceOptions.end());
    return test::run_view(*xvfb_, dir_.path(), script, args);
  }
  // lx render of the same size and options, headless.
  raster::Image render(const std::string& renderer, int spp, const char* eye, const char* at, const std::string& name) {
    std::vector<std::string> args = {"render", "--quiet", "--renderer", renderer, "--width", std::to_string(kW),
                                     "--height", std::to_string(kH), "--camera", eye, "--look-at", at, "--spp",
                                     std::to_string(spp), "--out", path(name)};
    args.insert(args.end(), kTraceOptions.begin(), kTraceOptions.end());
    test::CliResult c = test::run_lx(args);
    EXPECT_EQ(c.code, 0) << c.err;
    return png(name);
  }
  raster::Image png(const std::string& name) { return raster::test::load_png(dir_ / name); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static test::Xvfb* xvfb_;
  test::TempDir dir_;
};

test::Xvfb* ViewTraceCli::xvfb_ = nullptr;

// Columns [x0, x0 + w) of `im`.
raster::Image columns(const raster::Image& im, uint32_t x0, uint32_t w) {
  raster::Image out(w, im.height);
  for (uint32_t y = 0; y < im.height; ++y) std::copy_n(im.at(x0, y), w * 4, out.at(0, y));
  return out;
}

double brightness(const raster::Image& im) {
  double t = 0;
  for (size_t i = 0; i < im.pixels.size(); i += 4) t += im.pixels[i] + im.pixels[i + 1] + im.pixels[i + 2];
  return t;
}

TEST_F(ViewTraceCli, ProgressiveTraceInTheWindowEqualsLxRenderTraceOfTheSameViewAndSeed) {
  // Eight passes of a trace capped at 64, held there, against one all-at-once render of eight samples.
  test::ViewRun r = view(fmt::format("set panels off\nset trace-spp 64\nset view trace\ntrace 8\nscreenshot {}\n"
                                     "state {}\nquit\n",
                                     path("window.png"), path("state.json")));
  ASSERT_EQ(r.code, 0) << r.err;
  raster::Image shot = png("window.png");
  ASSERT_EQ(shot.width, uint32_t(kW));
  ASSERT_EQ(shot.height, uint32_t(kH));
  raster::Image traced = render("trace", 8, kEye, kAt, "traced.png");
  // The render goldens' gate. Tracer::render's progressive passes add the same samples in the same order as
  // one pass of all of them, and the result depends on the seed, not the thread count, so this is exact
  // in practice; the gate is the one every picture test uses.
  raster::DiffResult d = raster::diff_images(shot, traced);
  EXPECT_TRUE(d.passed) << d.summary();
  // And it is the trace, not the rasterizer's frame: soft shadows the rasterizer has not.
  EXPECT_FALSE(raster::diff_images(shot, render("raster", 1, kEye, kAt, "raster.png")).passed);
  std::vector<uint8_t> bytes = read_file(path("state.json"));
  nlohmann::json trace = nlohmann::json::parse(bytes.begin(), bytes.end())["trace"];
  EXPECT_EQ(trace["samples"], 8);
  EXPECT_EQ(trace["spp_cap"], 64);
  EXPECT_EQ(trace["view"], "trace");
  EXPECT_EQ(trace["phase"], "held");
  EXPECT_GT(trace["mrays_per_s"].get<double>(), 0.0);
}

TEST_F(ViewTraceCli, ACameraMoveRestartsTheSamplesAndALightSwitchTracesAgain) {
  // Held after one pass of the first view (the trace alive, at pass 1 of 64); the camera moves; two passes:
  // the second view's own two samples, none of the first view's. Raising the hold from 1 to 2 does not
  // restart anything itself: only the camera can.
  test::ViewRun r = view(fmt::format("set panels off\nset trace-spp 64\ntrace 1\ncamera {} {}\ntrace 2\n"
                                     "screenshot {}\nset lights off\ntrace 2\nscreenshot {}\nquit\n",
                                     kEye2, kAt2, path("moved.png"), path("dark.png")));
  ASSERT_EQ(r.code, 0) << r.err;
  raster::Image moved = png("moved.png");
  raster::DiffResult d = raster::diff_images(moved, render("trace", 2, kEye2, kAt2, "moved_render.png"));
  EXPECT_TRUE(d.passed) << d.summary();
  // The two views differ, so a trace that kept the first camera's samples could not pass.
  EXPECT_FALSE(raster::diff_images(moved, render("trace", 2, kEye, kAt, "first_render.png")).passed);
  // Every light switched off: traced again with the hall's ambient light alone.
  EXPECT_LT(brightness(png("dark.png")), brightness(moved) * 0.8);
}

TEST_F(ViewTraceCli, ACellChangeTracesTheNewCellAfterAStormOfRestarts) {
  // A camera drag's worth of restarts, one a frame, each stopping the trace within a tile; then another
  // cell, whose scene the worker copies and builds a new Tracer for, framed as lx render frames it.
  std::string script = "set panels off\nset trace-spp 64\nset view trace\n";
  for (int i = 0; i < 12; ++i) script += fmt::format("camera {},-627.2,144 {}\nwait 1\n", -790 + 40 * i, kAt);
  script += fmt::format("cell lx sample cellar\ntrace 2\nscreenshot {}\nquit\n", path("cellar.png"));
  test::ViewRun r = view(script);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> args = {"render", "--quiet", "--renderer", "trace", "--cell", "lx sample cellar",
                                   "--width", std::to_string(kW), "--height", std::to_string(kH), "--spp", "2",
                                   "--out", path("cellar_render.png")};
  args.insert(args.end(), kTraceOptions.begin(), kTraceOptions.end());
  test::CliResult c = test::run_lx(args);
  ASSERT_EQ(c.code, 0) << c.err;
  raster::DiffResult d = raster::diff_images(png("cellar.png"), png("cellar_render.png"));
  EXPECT_TRUE(d.passed) << d.summary();
}

TEST_F(ViewTraceCli, SplitViewShowsRasterTraceAndDifferenceInThirds) {
  test::ViewRun r = view(fmt::format("set panels off\nset trace-spp 64\nset view split\ntrace 2\nscreenshot {}\nquit\n",
                                     path("split.png")));
  ASSERT_EQ(r.code, 0) << r.err;
  raster::Image shot = png("split.png");
  ASSERT_EQ(shot.width, uint32_t(kW));
  // lx render --renderer compare: raster | trace | difference, each kW wide.
  raster::Image strip = render("compare", 2, kEye, kAt, "compare.png");
  ASSERT_EQ(strip.width, uint32_t(3 * kW));
  const uint32_t third = kW / 3;
  for (uint32_t k = 0; k < 3; ++k) {
    // Third k of the window is third k of picture k of the strip.
    raster::DiffResult d =
        raster::diff_images(columns(shot, k * third, third), columns(strip, k * kW + k * third, third));
    EXPECT_TRUE(d.passed) << "third " << k << ": " << d.summary();
  }
  // The middle third is the trace's, not the raster's there.
  EXPECT_FALSE(raster::diff_images(columns(shot, third, third), columns(strip, third, third)).passed);
}

TEST_F(ViewTraceCli, ScriptErrorsNameTheLine) {
  test::ViewRun cap = view("set trace-spp 16\ntrace 20\nquit\n");
  EXPECT_EQ(cap.code, 1);
  EXPECT_NE(cap.err.find("script.txt:2: trace 20: more samples than the cap, 16"), std::string::npos) << cap.err;
  test::ViewRun mode = view("wait 1\nset view sideways\nquit\n");
  EXPECT_EQ(mode.code, 1);
  EXPECT_NE(mode.err.find("script.txt:2: set view: 'sideways' is not raster, trace or split"), std::string::npos)
      << mode.err;
}

// Read before any window opens: trace takes one pass count.
// --renderer trace and compare open the window in the trace and split views (before any script command
// changes the view), and the trace runs there as `trace N` asks; --spp caps it when given, its default value
// included, and without it the cap is 1024.
TEST_F(ViewTraceCli, RendererTraceAndCompareOpenTheTraceAndSplitViewsAndSppCapsWhenGiven) {
  auto run = [&](const std::vector<std::string>& extra, const std::string& tag) {
    std::vector<std::string> args = {"--width", std::to_string(kW), "--height", std::to_string(kH), "--camera", kEye,
                                     "--look-at", kAt};
    args.insert(args.end(), kTraceOptions.begin(), kTraceOptions.end());
    args.insert(args.end(), extra.begin(), extra.end());
    test::ViewRun r = test::run_view(*xvfb_, dir_.path(),
                                     fmt::format("set panels off\nwait 1\nstate {}\ntrace 2\nstate {}\nquit\n",
                                                 path(tag + "_open.json"), path(tag + "_traced.json")),
                                     args);
    EXPECT_EQ(r.code, 0) << r.err;
    auto read = [&](const std::string& name) {
      std::vector<uint8_t> b = read_file(path(name));
      return nlohmann::json::parse(std::string(b.begin(), b.end()))["trace"];
    };
    return std::pair{read(tag + "_open.json"), read(tag + "_traced.json")};
  };
  auto [trace_open, traced] = run({"--renderer", "trace"}, "trace");
  EXPECT_EQ(trace_open["view"], "trace");
  EXPECT_EQ(traced["view"], "trace");
  EXPECT_EQ(traced["samples"], 2);
  EXPECT_EQ(traced["spp_cap"], 1024);
  auto [split_open, split_traced] = run({"--renderer", "compare", "--spp", "4"}, "compare");
  EXPECT_EQ(split_open["view"], "split");
  EXPECT_EQ(split_traced["view"], "split");
  EXPECT_EQ(split_traced["samples"], 2);
  EXPECT_EQ(split_traced["spp_cap"], 4);  // the default's value, given: a cap all the same
}

TEST(ViewTraceScript, TraceTakesOnePassCount) {
  cli::Script s = cli::parse_script("trace 8\nset view split\nset trace-spp 256\n", "s.txt");
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(s.lines[0].command, "trace");
  EXPECT_EQ(s.lines[0].args, std::vector<std::string>{"8"});
  try {
    cli::parse_script("wait 1\ntrace\n", "s.txt");
    FAIL() << "trace with no pass count was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:2: trace takes 1 argument, got 0"), std::string::npos) << e.what();
  }
}

// The worker on its own, on the sample hall: no window, no GL.
TEST(ViewTraceWorker, ANewJobReplacesTheRunningOneAndAHoldStopsBetweenPasses) {
  std::ostringstream out, err;
  cli::Context ctx{out, err};
  cli::BuiltScene built = cli::build_scene({}, {}, "", 0.0f, ctx, "test");
  auto copy = std::make_shared<scene::Scene>(built.scene);
  cli::RenderChoices rc;
  rc.width = 64, rc.height = 36;
  rc.camera = kEye, rc.look_at = kAt;
  scene::Camera first = cli::choose_camera(built.scene, rc);
  rc.camera = kEye2, rc.look_at = kAt2;
  scene::Camera second = cli::choose_camera(built.scene, rc);
  trace::TraceOptions o;
  o.width = 64, o.height = 36;
  o.light_samples = 2;
  o.seed = 11;
  o.spp = 64;
  o.progressive_every = 1;
  o.threads = 2;
  auto job = [&](const scene::Camera& cam) {
    return cli::TraceJob{copy, built.scene.lights, built.scene.environment.fog, cam, o};
  };
  auto until = [](auto done) {  // done() once true is not asked again (take() moves the pass out)
    for (auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
         std::chrono::steady_clock::now() < deadline; std::this_thread::sleep_for(std::chrono::milliseconds(2)))
      if (done()) return true;
    return false;
  };

  cli::TraceWorker worker(tes3::texture_decoder());
  uint64_t a = worker.start(job(first));
  cli::TracePass pass;
  ASSERT_TRUE(until([&] { return worker.take(a, 0, pass); })) << worker.state().error;
  EXPECT_EQ(pass.job, a);
  EXPECT_GE(pass.samples, 1);
  EXPECT_EQ(pass.rgba.size(), size_t(64) * 36 * 4);

  // The second view replaces the first while it runs, and holds after three passes.
  uint64_t b = worker.start(job(second));
  EXPECT_GT(b, a);
  EXPECT_TRUE(worker.hold(3, b));
  ASSERT_TRUE(until([&] {
    cli::TraceWorker::State s = worker.state();
    return s.job == b && s.phase == "held";
  })) << worker.state().phase;
  EXPECT_EQ(worker.state().samples, 3);
  EXPECT_FALSE(worker.take(a, 0, pass)) << "a pass of the replaced job was handed over";
  ASSERT_TRUE(worker.take(b, 0, pass));
  EXPECT_EQ(pass.samples, 3);
  // A hold below what the job has shown cannot be kept: the caller must restart.
  EXPECT_FALSE(worker.hold(2, b));

  // What it handed over is the all-at-once render of three samples.
  trace::Tracer reference(built.scene, tes3::texture_decoder());
  trace::TraceOptions all = o;
  all.spp = 3;
  all.progressive_every = 0;
  EXPECT_EQ(pass.rgba, reference.render(second, all).rgba8);

  // Lifted, it goes on; the worker is destroyed mid-trace and joins.
  worker.hold(0, b);
  EXPECT_TRUE(until([&] { return worker.state().samples > 3; }));
}

}  // namespace
}  // namespace lx
