// lx view under a display of its own for the window tests (view_cli_test.cpp,
// view_trace_cli_test.cpp): an Xvfb started on a free display number, and
// lx view run there with a script, its exit status and stderr kept.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "core/mapped_file.h"

extern char** environ;

namespace lx::test {

class Xvfb {
 public:
  // Tries free display numbers until one Xvfb of ours holds its lock: CTest may run several test
  // processes at once, each with its own server.
  Xvfb() {
    namespace fs = std::filesystem;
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
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;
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

// lx view (LX_BINARY) under `x`'s display with `script` written to dir/script.txt; its stderr is
// dir/stderr.txt, and comes back with the exit status.
inline ViewRun run_view(const Xvfb& x, const std::filesystem::path& dir, const std::string& script,
                        const std::vector<std::string>& extra = {}) {
  std::filesystem::path file = dir / "script.txt";
  std::ofstream(file) << script;
  std::vector<std::string> args{"lx", "view"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--script");
  args.push_back(file.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_store{"DISPLAY=" + x.display()};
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
  std::string err_path = (dir / "stderr.txt").string();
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

}  // namespace lx::test
