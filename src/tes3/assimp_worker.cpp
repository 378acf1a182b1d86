#include "tes3/assimp_worker.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LX_WORKER_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define LX_WORKER_SANITIZED 1
#endif
#endif

// Public sanitizer interface; present only in sanitized programs. libFuzzer
// sets a death callback that writes the current input out as a crash: a
// child's crash is handled here, so the child clears it.
extern "C" void __sanitizer_set_death_callback(void (*)(void)) __attribute__((weak));

namespace lx::tes3 {

namespace {

// Messages are a tag ('O' result, 'E' error text), a 64-bit length and the bytes.
constexpr size_t kHeader = 1 + sizeof(uint64_t);

std::mutex& fork_mutex() {
  static std::mutex m;
  return m;
}

bool write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// The child's address space in bytes now (/proc/self/statm, first field, in pages).
size_t address_space_now() {
  int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buf[64] = {};
  ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (n <= 0) return 0;
  size_t pages = 0;
  for (ssize_t i = 0; i < n && buf[i] >= '0' && buf[i] <= '9'; ++i) pages = pages * 10 + size_t(buf[i] - '0');
  return pages * size_t(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void child_main(int fd, const std::function<std::string()>& work, const WorkerLimits& limits) {
  // Descriptors from elsewhere (another subsystem's pipes) are not ours to hold open.
  if (fd >= 3) {
    if (fd > 3) ::close_range(3, static_cast<unsigned>(fd) - 1, 0);
    ::close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  }
  // A crash ends the child by its own signal, so the parent can say which;
  // no core file for it.
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE, SIGSYS, SIGTRAP, SIGPIPE}) ::signal(s, SIG_DFL);
  rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
#ifndef LX_WORKER_SANITIZED
  // Room to allocate on top of what the parent already had mapped; a
  // sanitizer's shadow memory would not fit any such limit.
  if (size_t now = address_space_now(); now > 0) {
    rlimit as{now + limits.max_memory, now + limits.max_memory};
    ::setrlimit(RLIMIT_AS, &as);
  }
#endif
  char tag = 'E';
  std::string payload;
  try {
    payload = work();
    tag = 'O';
  } catch (const std::exception& e) {
    payload = e.what();
  } catch (...) {
    payload = "an exception that is not a std::exception";
  }
  char header[kHeader];
  header[0] = tag;
  uint64_t len = payload.size();
  std::memcpy(header + 1, &len, sizeof len);
  bool sent = write_all(fd, header, kHeader) && write_all(fd, payload.data(), payload.size());
  ::_exit(sent ? 0 : 3);
}

std::string how_it_ended(int status) {
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    const char* abbrev = ::sigabbrev_np(sig);
    return "crashed with signal " + std::to_string(sig) + (abbrev ? std::string(" (SIG") + abbrev + ")" : "");
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

}  // namespace

WorkerResult run_in_worker(const std::function<std::string()>& work, const WorkerLimits& limits) {
  WorkerResult out;
  int fds[2];
  pid_t pid;
  {
    std::lock_guard lock(fork_mutex());
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      out.error = std::string("cannot make a pipe: ") + std::strerror(errno);
      return out;
    }
    pid = ::fork();
    if (pid == 0) child_main(fds[1], work, limits);
    int fork_errno = errno;
    ::close(fds[1]);  // before the next fork, so that no other child inherits it
    if (pid < 0) {
      ::close(fds[0]);
      out.error = std::string("cannot start a worker process: ") + std::strerror(fork_errno);
      return out;
    }
  }

  std::string buf;
  std::string stopped;  // why the parent killed the child, if it did
  const auto deadline = std::chrono::steady_clock::now() + limits.timeout;
  char chunk[1 << 16];
  for (;;) {
    auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      stopped = "took longer than " + std::to_string(limits.timeout.count()) + " ms and was stopped";
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    int r = ::poll(&p, 1, static_cast<int>(std::min<int64_t>(left.count(), 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      stopped = std::string("could not be read from: ") + std::strerror(errno);
      break;
    }
    if (r == 0) continue;  // the deadline check above ends it
    ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // end of file: the child has finished (or died)
    if (buf.size() + size_t(n) > limits.max_output + kHeader) {
      stopped = "sent more than " + std::to_string(limits.max_output) + " bytes and was stopped";
      break;
    }
    buf.append(chunk, size_t(n));
  }
  ::close(fds[0]);
  if (!stopped.empty()) ::kill(pid, SIGKILL);
  int status = 0;
  pid_t waited;
  do waited = ::waitpid(pid, &status, 0);
  while (waited < 0 && errno == EINTR);

  if (!stopped.empty()) {
    out.error = "the worker process " + stopped;
    return out;
  }
  // With SIGCHLD ignored the child is reaped without a status: the message decides then.
  bool exited_well = waited < 0 || (WIFEXITED(status) && WEXITSTATUS(status) == 0);
  uint64_t len = 0;
  if (buf.size() >= kHeader) std::memcpy(&len, buf.data() + 1, sizeof len);
  if (!exited_well || buf.size() < kHeader || len != buf.size() - kHeader) {
    out.error = "the worker process " + (exited_well ? std::string("ended without a whole result") : how_it_ended(status));
    return out;
  }
  if (buf[0] == 'O') {
    out.ok = true;
    out.data = buf.substr(kHeader);
  } else {
    out.error = buf.substr(kHeader);
  }
  return out;
}

}  // namespace lx::tes3
