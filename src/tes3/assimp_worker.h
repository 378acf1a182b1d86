// Runs a piece of work in a forked child process, so that a crash in it
// (Assimp 5.2.5 has memory errors on malformed Collada: docs/RELIABILITY.md)
// becomes an error here instead of taking the whole process down.
//
// The child runs `work` and sends its bytes back through a pipe; it ends
// with _exit, so nothing of the parent (atexit handlers, stdio buffers) runs
// twice. Safe to call from many threads at once: the forks are serialised
// (each pipe's write end is closed in the parent before the next fork, so
// no other child holds it) and the child closes every other descriptor it
// inherited. The child must do no more than compute: other threads do not
// exist there, so `work` must not wait on anything another thread holds.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace lx::tes3 {

struct WorkerResult {
  bool ok = false;
  std::string data;   // what work returned, when ok
  std::string error;  // otherwise: what work threw, or how the child ended
};

struct WorkerLimits {
  std::chrono::milliseconds timeout{30000};  // the child is killed after this
  size_t max_output = size_t(1) << 30;       // bytes; more kills the child
  size_t max_memory = size_t(1) << 30;       // address space the child may add (not under sanitizers); a 3 MB Collada file needs 30 MB
};

// `work` may throw: the message comes back as the error.
WorkerResult run_in_worker(const std::function<std::string()>& work, const WorkerLimits& limits = {});

}  // namespace lx::tes3
