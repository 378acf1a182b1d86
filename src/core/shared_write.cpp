#include "core/shared_write.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace lx {

namespace {

IoError io_error(const std::filesystem::path& path, const char* what) {
  IoError e(std::string(what) + ": " + std::strerror(errno));
  e.set_file(path.string());
  return e;
}

}  // namespace

void write_file_shared(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == bytes.size() && !ec) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> have(bytes.size());
    if (in.read(have.data(), std::streamsize(have.size())) &&
        std::equal(have.begin(), have.end(), bytes.begin(), [](char a, uint8_t b) { return uint8_t(a) == b; }))
      return;
  }
  std::filesystem::path tmp = path;
  tmp += ".lxtmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw io_error(path, "cannot create");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      throw io_error(path, "cannot write");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw io_error(path, "cannot rename into place");
  }
}

}  // namespace lx
