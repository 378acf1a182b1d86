// lx view end to end under Xvfb (started here, on a free display): the
// window's screenshot with the panels hidden equals lx render of the same
// camera at two window sizes, one reached by a resize (the 3D view must fill
// the framebuffer whatever its size); a scripted session on the sample hall
// whose debug-light balls, panels and a second cell show in the pixels; script errors name
// the file and line.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "lx/cli_test_support.h"
#include "lx/view_script.h"
#include "raster/golden_test_util.h"

extern char** environ;

namespace lx {
namespace {

namespace fs = std::filesystem;

class Xvfb {
 public:
  // Tries free display numbers until one Xvfb of ours holds its lock: CTest may run several test
  // processes at once, each with its own server.
  Xvfb() {
    if (!fs::exists("/usr/bin/Xvfb")) return;
    for (int n = 71; n < 200 && !ready_; ++n) {
      if (fs::exists(fmt::format("/tmp/.X11-unix/X{}", n)) || fs::exists(fmt::format("/tmp/.X{}-lock", n))) continue;
      std::string d = fmt::format(":{}", n);
      const char* argv[] = {"Xvfb", d.c_str(), "-screen", "0", "1600x1000x24", "-nolisten", "tcp", nullptr};
      posix_spawn_file_actions_t fa;
      posix_spawn_file_actions_init(&fa);
      posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
      int rc = posix_spawn(&pid_, "/usr/bin/Xvfb", &fa, nullptr, const_cast<char**>(argv), environ);
      posix_spawn_file_actions_destroy(&fa);
      if (rc != 0) {
        pid_ = -1;
        return;
      }
      std::string socket = fmt::format("/tmp/.X11-unix/X{}", n);
      bool exited = false;
      for (int i = 0; i < 100 && !exited && !fs::exists(socket); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        int status = 0;
        exited = waitpid(pid_, &status, WNOHANG) == pid_;
      }
      // The lock file holds the server's pid: ours, not one another test started on the same number.
      std::ifstream lock(fmt::format("/tmp/.X{}-lock", n));
      long owner = 0;
      lock >> owner;
      if (!exited && fs::exists(socket) && owner == pid_) {
        display_ = n, ready_ = true;
      } else {
        if (!exited) kill(pid_, SIGTERM), waitpid(pid_, nullptr, 0);
        pid_ = -1;
      }
    }
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  bool ready() const { return ready_; }
  std::string display() const { return fmt::format(":{}", display_); }

 private:
  pid_t pid_ = -1;
  int display_ = -1;
  bool ready_ = false;
};

struct ViewRun {
  int code = -1;
  std::string err;
};

class ViewCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { xvfb_ = new Xvfb(); }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!xvfb_->ready()) GTEST_SKIP() << "no Xvfb (/usr/bin/Xvfb, Debian's xvfb): the viewer needs a display";
  }

  // lx view under the test's display, its stderr kept.
  ViewRun view(const std::string& script, const std::vector<std::string>& extra = {}) {
    fs::path file = dir_ / "script.txt";
    std::ofstream(file) << script;
    std::vector<std::string> args{"lx", "view"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back("--script");
    args.push_back(file.string());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_store{"DISPLAY=" + xvfb_->display()};
    for (char** e = environ; *e; ++e)
      if (std::string_view(*e).substr(0, 8) != "DISPLAY=" && std::string_view(*e).substr(0, 16) != "WAYLAND_DISPLAY=")
        env_store.push_back(*e);
    // Under ASan (make test-asan), no leak check for the viewer process alone: Mesa's GLX stack leaks two
    // 56-byte blocks and unloads itself before exit (glfwTerminate), so LeakSanitizer sees them allocated from
    // "<unknown module>", which no suppression can name. Its other checks (ASan, UBSan) stay on here, and
    // leak checks stay on for every other test, headless rendering included.
    for (std::string& e : env_store)
      if (e.rfind("ASAN_OPTIONS=", 0) == 0) e += ":detect_leaks=0";
    std::vector<char*> env;
    for (auto& e : env_store) env.push_back(e.data());
    env.push_back(nullptr);
    std::string err_path = (dir_ / "stderr.txt").string();
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    ViewRun r;
    int rc = posix_spawn(&pid, LX_BINARY, &fa, nullptr, argv.data(), env.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return r;
    int status = 0;
    waitpid(pid, &status, 0);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::vector<uint8_t> e = read_file(err_path);
    r.err.assign(e.begin(), e.end());
    return r;
  }

  raster::Image png(const std::string& name) { return raster::test::load_png(dir_ / name); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static Xvfb* xvfb_;
  test::TempDir dir_;
};

Xvfb* ViewCli::xvfb_ = nullptr;

// Pixels in [x0, x1) x [y0, y1) where any channel differs by more than 8.
size_t differing(const raster::Image& a, const raster::Image& b, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
  size_t n = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.pixels[(size_t(y) * a.width + x) * 4 + c]) -
                     int(b.pixels[(size_t(y) * b.width + x) * 4 + c])) > 8) {
          ++n;
          break;
        }
  return n;
}

TEST_F(ViewCli, PanelsHiddenScreenshotEqualsLxRenderAtTwoSizesOneAfterResize) {
  // The camera --view auto picks at 800x450, given to both explicitly so that the resize keeps it.
  test::CliResult probe = test::run_lx({"render", "--width", "800", "--height", "450", "--out", path("probe.png"),
                                        "--json"});
  ASSERT_EQ(probe.code, 0) << probe.err;
  auto pos = probe.json()["camera"]["position"], tgt = probe.json()["camera"]["target"];
  auto point = [](const nlohmann::json& p) {
    return fmt::format("{:.9g},{:.9g},{:.9g}", p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  };
  std::string eye = point(pos), at = point(tgt);
  ViewRun r = view(fmt::format("camera {} {}\nset panels off\nwait 2\nscreenshot {}\nresize 512 384\nwait 2\n"
                               "screenshot {}\nquit\n",
                               eye, at, path("big.png"), path("small.png")),
                   {"--width", "800", "--height", "450"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (auto [w, h, name] : {std::tuple{800, 450, "big"}, std::tuple{512, 384, "small"}}) {
    std::string ref = path(fmt::format("{}_render.png", name));
    test::CliResult c = test::run_lx({"render", "--width", std::to_string(w), "--height", std::to_string(h),
                                      "--camera", eye, "--look-at", at, "--out", ref});
    ASSERT_EQ(c.code, 0) << c.err;
    raster::Image shot = png(fmt::format("{}.png", name));
    ASSERT_EQ(shot.width, uint32_t(w));
    ASSERT_EQ(shot.height, uint32_t(h));
    // The render goldens' gate (raster::DiffOptions' defaults).
    raster::DiffResult d = raster::diff_images(shot, raster::test::load_png(ref));
    EXPECT_TRUE(d.passed) << name << ": " << d.summary();
  }
}

TEST_F(ViewCli, ScriptedHallSessionShowsDebugBallsAndPanels) {
  ViewRun r = view(fmt::format("set light-mode per-object\nset max-lights 8\nset debug-radius 30\n"
                               "set panels off\nwait 2\nscreenshot {}\n"
                               "key F1\nwait 2\nscreenshot {}\nset panels on\nwait 3\nscreenshot {}\n"
                               "set panels off\nset debug-lights off\nset lights off\nwait 2\nscreenshot {}\n"
                               "cell lx sample cellar\nwait 2\nscreenshot {}\nquit\n",
                               path("plain.png"), path("balls.png"), path("panels.png"), path("dark.png"),
                               path("cellar.png")),
                   {"--width", "800", "--height", "450"});
  ASSERT_EQ(r.code, 0) << r.err;
  raster::Image plain = png("plain.png"), balls = png("balls.png"), panels = png("panels.png");
  ASSERT_EQ(plain.width, 800u);
  ASSERT_EQ(panels.height, 450u);
  // The balls (F1 = debug lights, radius 30): many pixels change.
  EXPECT_GT(differing(plain, balls, 0, 0, 800, 450), 1200u);
  // The Cells panel covers the top left; the bottom right corner stays the 3D view.
  EXPECT_GT(differing(balls, panels, 16, 16, 256, 300), 240u * 284u / 2);
  EXPECT_LT(differing(balls, panels, 600, 380, 800, 450), 10u);
  // Every light switched off (as the Lights panel's boxes do): the hall by its ambient light alone, darker.
  raster::Image dark = png("dark.png");
  auto sum = [](const raster::Image& im) {
    double t = 0;
    for (size_t i = 0; i < im.pixels.size(); i += 4) t += im.pixels[i] + im.pixels[i + 1] + im.pixels[i + 2];
    return t;
  };
  EXPECT_LT(sum(dark), sum(plain) * 0.9);
  // Another cell, loaded and framed in the same window: a different picture.
  EXPECT_GT(differing(balls, png("cellar.png"), 0, 0, 800, 450), 800u * 450u / 4);
}

TEST_F(ViewCli, ScriptErrorsNameFileAndLine) {
  // Found when the script is read, before any window opens.
  ViewRun bad = view("set panels off\nfrobnicate 3\nquit\n");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("script.txt:2: unknown command 'frobnicate'"), std::string::npos) << bad.err;
  // Found while it runs.
  ViewRun value = view("wait 1\n\nset light-mode sideways\nquit\n");
  EXPECT_EQ(value.code, 1);
  EXPECT_NE(value.err.find("script.txt:3: set light-mode: 'sideways'"), std::string::npos) << value.err;
}

// The parser alone, no window: a cell name keeps its spaces, comments and blank lines are skipped, and a
// wrong argument count names the line.
TEST(ViewScript, ParsesLinesAndNamesTheLineOfAnError) {
  cli::Script s = cli::parse_script("# hall\ncell  Lx Sample Hall \n\nresize 640 360\nquit\n", "s.txt");
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(s.lines[0].line, 2);
  EXPECT_EQ(s.lines[0].args, std::vector<std::string>{"Lx Sample Hall"});
  EXPECT_EQ(s.lines[1].args, (std::vector<std::string>{"640", "360"}));
  EXPECT_EQ(s.where(s.lines[2]), "s.txt:5");
  try {
    cli::parse_script("wait 1\nresize 640\n", "s.txt");
    FAIL() << "resize with one argument was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:2: resize takes 2 arguments, got 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lx
