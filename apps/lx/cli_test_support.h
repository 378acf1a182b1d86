// Runs lx in-process for the CLI tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/test_support.h"
#include "lx/cli.h"
#include "sample/sample.h"

namespace lx::test {

struct CliResult {
  int code;
  std::string out;
  std::string err;
  nlohmann::json json() const { return nlohmann::json::parse(out); }
};

inline CliResult run_lx(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  int code = lx::cli::run(args, out, err);
  return {code, out.str(), err.str()};
}

// The sample data set written into a temporary folder, and its openmw.cfg.
struct Sample {
  TempDir dir;
  sample::Manifest manifest = sample::write_sample(dir / "data");
  std::string cfg = (dir / "data" / std::string(sample::kConfigName)).string();
};

}  // namespace lx::test
