// lx man and lx completion bash read the CLI11 tree that lx parses with, so
// that the manual page and the completion script cannot list a command or an
// option that lx does not have, or miss one it has. These are the parts of the
// tree both generators need (cmd_docs.cpp), and the two generators
// (docs_man.cpp, docs_bash.cpp).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace lx::cli::docs {

// A command and its words after "lx": "esm stats"; "" is lx itself.
struct Command {
  std::string path;
  const CLI::App* app;
};

// lx itself, then every command depth first, in the order they were added.
std::vector<Command> commands(const CLI::App& root);
// The named subcommands (CLI11's option groups are nameless ones).
std::vector<const CLI::App*> subcommands(const CLI::App& app);
// The options --help lists, positionals among them; the help flag is one.
std::vector<const CLI::Option*> visible_options(const CLI::App& app);
// The options of the commands above `app` that lx also takes after it
// (CLI11's fallthrough: lx esm stats FILE -q), without their help and version flags.
std::vector<const CLI::Option*> inherited_options(const CLI::App& app);
// "-o", "--out": every name an option is given on the line by.
std::vector<std::string> option_names(const CLI::Option& o);

// What an option's value is, as far as CLI11 can tell from its type and checks.
struct Value {
  bool flag = false;                 // takes no value
  bool repeatable = false;           // a vector: the option may come more than once
  std::string type;                  // TEXT, INT, UINT, FLOAT
  std::vector<std::string> choices;  // a CLI::IsMember set
  std::string range;                 // "1 to 64": a CLI::Range
  std::string label;                 // a named check: FILE, DIR, ENCODING
  // How a shell completes the value: the choices, a file, a folder, or nothing (a number, a code page).
  enum class Completion { none, words, file, dir } completion = Completion::none;
};
Value value_of(const CLI::Option& o);

// The project version without the git part: manual pages name a release.
std::string version();

// lx(1) in roff (man(7) macros).
std::string man_page(const CLI::App& root);
// A bash script defining _lx and registering it for lx with `complete`.
std::string bash_completion(const CLI::App& root);

}  // namespace lx::cli::docs
