// Progress of long work: a bar on stderr when stderr is a terminal, nothing
// otherwise or when quiet was asked for. Safe to advance from many threads.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace lx {

class Progress {
 public:
  // total = 0 means unknown (a counter instead of a bar).
  Progress(std::string label, uint64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(uint64_t n = 1);
  // Extra text after the bar ("1.2 Mrays/s").
  void set_status(std::string status);
  void finish();

  bool enabled() const { return enabled_; }

  // Process-wide switch set by --quiet.
  static void set_quiet(bool quiet);
  static bool quiet();

 private:
  void draw(bool final);

  std::string label_;
  std::string status_;
  uint64_t total_;
  std::atomic<uint64_t> done_{0};
  bool enabled_;
  bool finished_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace lx
