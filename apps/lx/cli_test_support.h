// Runs lx in-process for the CLI tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lx/cli.h"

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

}  // namespace lx::test
