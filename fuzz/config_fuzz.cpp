// openmw.cfg and Morrowind.ini text parsed (and every data= value unquoted).
// The paths they name are looked up in an empty temporary folder.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "core/error.h"
#include "vfs/config.h"

namespace {
std::filesystem::path g_dir;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_dir = std::filesystem::temp_directory_path() / "lx_fuzz_config";
  std::filesystem::create_directories(g_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)lx::vfs::parse_openmw_cfg(text, g_dir);
  } catch (const lx::Error&) {
  }
  try {
    (void)lx::vfs::parse_morrowind_ini(text, g_dir / "Morrowind.ini");
  } catch (const lx::Error&) {
  }
  try {
    std::string trailing;
    (void)lx::vfs::unquote_cfg_path(text, &trailing);
  } catch (const lx::Error&) {
  }
  return 0;
}
