// Helpers for the tests only (header-only; nothing in the libraries uses it).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace lx::test {

// The folder of real third-party files: $LX_REALDATA, else ../shared/realdata
// beside the checkout. Empty when absent.
inline std::filesystem::path realdata() {
  if (const char* env = std::getenv("LX_REALDATA"); env && *env) {
    std::filesystem::path p(env);
    return std::filesystem::is_directory(p) ? p : std::filesystem::path{};
  }
#ifdef LX_SOURCE_DIR
  std::filesystem::path p = std::filesystem::path(LX_SOURCE_DIR) / ".." / "shared" / "realdata";
  if (std::filesystem::is_directory(p)) return std::filesystem::canonical(p);
#endif
  return {};
}

// A fresh empty folder under the system's temporary directory, removed when
// the object goes away.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "lxtest-XXXXXX").string();
    char* made = ::mkdtemp(tmpl.data());
    path_ = made ? std::filesystem::path(made) : std::filesystem::path(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

}  // namespace lx::test

// Skips the current test, with a message, when the realdata folder is absent.
#define LX_REQUIRE_REALDATA(var)                                                          \
  const std::filesystem::path var = ::lx::test::realdata();                               \
  if (var.empty()) GTEST_SKIP() << "realdata folder absent (set LX_REALDATA); skipping"
