// lx man and lx completion bash: the manual page and the bash completion
// script, made at run time from the CLI11 tree they are a command of. Here:
// the commands, and what the generators learn from the tree (docs.h).
#include <algorithm>

#include "lx/cli.h"
#include "lx/docs.h"

namespace lx::cli {

namespace docs {

namespace {

void collect(const CLI::App& app, const std::string& path, std::vector<Command>& out) {
  out.push_back({path, &app});
  for (const CLI::App* sub : subcommands(app))
    collect(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
}

// Every check's description, in the order CLI11 keeps them. CLI11 2.x has no
// count of an option's validators: get_validator(i) throws past the last one.
std::vector<std::string> check_descriptions(const CLI::Option& o) {
  std::vector<std::string> out;
  auto& opt = const_cast<CLI::Option&>(o);  // get_validator(int) has no const overload
  for (int i = 0;; ++i) {
    try {
      out.push_back(opt.get_validator(i)->get_description());
    } catch (const CLI::OptionNotFound&) {
      break;
    }
  }
  return out;
}

// "{raster,trace,compare}", CLI::IsMember's description; a map's ("{a->1}") is not a list of values.
bool parse_choices(const std::string& d, std::vector<std::string>& out) {
  if (d.size() < 3 || d.front() != '{' || d.back() != '}' || d.find("->") != std::string::npos) return false;
  std::string body = d.substr(1, d.size() - 2);
  for (size_t start = 0;;) {
    size_t comma = body.find(',', start);
    out.push_back(body.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

// "INT in [1 - 64]", CLI::Range's description, becomes "1 to 64".
bool parse_range(const std::string& d, std::string& out) {
  size_t open = d.find(" in [");
  size_t dash = d.find(" - ", open == std::string::npos ? 0 : open);
  if (open == std::string::npos || dash == std::string::npos || d.back() != ']') return false;
  out = d.substr(open + 5, dash - open - 5) + " to " + d.substr(dash + 3, d.size() - dash - 4);
  return true;
}

}  // namespace

std::vector<Command> commands(const CLI::App& root) {
  std::vector<Command> out;
  collect(root, "", out);
  return out;
}

std::vector<const CLI::App*> subcommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* s) { return !s->get_name().empty(); });
}

std::vector<const CLI::Option*> visible_options(const CLI::App& app) {
  // An option in no group is hidden from --help, and so from these.
  return app.get_options([](const CLI::Option* o) { return !o->get_group().empty(); });
}

std::vector<const CLI::Option*> inherited_options(const CLI::App& app) {
  std::vector<const CLI::Option*> out;
  for (const CLI::App* a = &app; a->get_parent() && a->get_fallthrough();) {
    a = a->get_parent();
    for (const CLI::Option* o : visible_options(*a))
      if (!o->get_positional() && o != a->get_help_ptr() && o != a->get_help_all_ptr() && o != a->get_version_ptr())
        out.push_back(o);
  }
  return out;
}

std::vector<std::string> option_names(const CLI::Option& o) {
  std::vector<std::string> out;
  for (const std::string& s : o.get_snames()) out.push_back("-" + s);
  for (const std::string& l : o.get_lnames()) out.push_back("--" + l);
  return out;
}

Value value_of(const CLI::Option& o) {
  Value v;
  v.flag = o.get_items_expected_max() == 0;
  if (v.flag) return v;
  v.repeatable = o.get_expected_max() > 1;
  std::string full = o.get_type_name();  // "TEXT:{a,b}": the type, then each check's description
  v.type = full.substr(0, full.find(':'));
  for (const std::string& d : check_descriptions(o)) {
    if (d.empty() || parse_choices(d, v.choices) || parse_range(d, v.range)) continue;
    if (v.label.empty()) v.label = d;
  }
  using C = Value::Completion;
  if (!v.choices.empty())
    v.completion = C::words;
  else if (v.label == "DIR")
    v.completion = C::dir;
  else if (v.label.rfind("FILE", 0) == 0 || v.label.rfind("PATH", 0) == 0)
    v.completion = C::file;
  else if (v.label.empty() && v.type == "TEXT")
    // CLI11 cannot tell which text is a path; most of lx's are (--out, --data, --content, --model), and a
    // file name is what bash itself offers where it knows nothing better.
    v.completion = C::file;
  return v;
}

std::string version() { return LX_VERSION; }

}  // namespace docs

void add_docs(CLI::App& app, Context& ctx) {
  // The callbacks run while `app` parses, when every command has been added
  // (and add_help_examples has set the footers the manual shows).
  const CLI::App* root = &app;
  auto* comp =
      app.add_subcommand("completion", "Shell completion scripts, generated from lx's own commands and options");
  comp->require_subcommand(1);
  auto* bash = comp->add_subcommand(
      "bash", "Print the bash completion script (installed as /usr/share/bash-completion/completions/lx)");
  bash->callback([&ctx, root] { ctx.out << docs::bash_completion(*root); });

  auto* man =
      app.add_subcommand("man", "Print the lx(1) manual page (roff), generated from lx's own commands and options");
  man->callback([&ctx, root] { ctx.out << docs::man_page(*root); });
}

}  // namespace lx::cli
