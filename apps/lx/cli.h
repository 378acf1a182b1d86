// The lx command line. Each subcommand lives in its own cmd_*.cpp and adds
// itself to the CLI11 app through one add_* function listed here; run() is
// what main() and the tests call.
//
// Exit codes: 0 success, 1 bad input (an lx::Error; its message on stderr),
// 2 usage (unknown option, missing argument).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace lx::cli {

struct Context {
  std::ostream& out;
  std::ostream& err;
  // Set to 1 by a command that went on past a bad file: the run still ends
  // with exit code 1, after everything else was done.
  int status = 0;

  // Prints a warning line on stderr ("lx: warning: ...").
  void warn(const std::string& message) const;
  // Prints JSON, indented, then a newline.
  void print_json(const nlohmann::json& j) const;
};

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

// "lx (lxengine) 0.1.0 (git v0.1.0-12-gabcdef)": lx --version.
std::string version_text();
// Every subcommand, with an example in each one's --help (help_examples.cpp).
void add_commands(CLI::App& app, Context& ctx);
void add_help_examples(CLI::App& app);
// "esm stats", "render", ...: the subcommands that have none of their own.
std::vector<std::string> leaf_commands(CLI::App& app);
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

void add_info(CLI::App& app, Context& ctx);
void add_esm(CLI::App& app, Context& ctx);
void add_bsa(CLI::App& app, Context& ctx);
void add_vfs(CLI::App& app, Context& ctx);
void add_nif(CLI::App& app, Context& ctx);
void add_image(CLI::App& app, Context& ctx);
void add_sample(CLI::App& app, Context& ctx);
void add_cells(CLI::App& app, Context& ctx);
void add_scene(CLI::App& app, Context& ctx);
void add_render(CLI::App& app, Context& ctx);
void add_export(CLI::App& app, Context& ctx);
void add_map(CLI::App& app, Context& ctx);
void add_batch(CLI::App& app, Context& ctx);
void add_check(CLI::App& app, Context& ctx);
void add_docs(CLI::App& app, Context& ctx);
void add_view(CLI::App& app, Context& ctx);

}  // namespace lx::cli
