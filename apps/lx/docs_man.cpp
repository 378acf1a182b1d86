// lx man: lx(1) in roff with the man(7) macros. The commands, their options
// and their examples come from the CLI11 tree; the sections around them
// (exit status, environment, files) are written here.
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "lx/docs.h"

namespace lx::cli::docs {

namespace {

// Appends one UTF-8 character from s[i] as \[uXXXX] (the page then needs no
// input encoding); a malformed sequence becomes '?'. Returns the bytes used.
size_t escape_utf8(std::string_view s, size_t i, std::string& out) {
  auto c = static_cast<unsigned char>(s[i]);
  size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
  uint32_t cp = n == 4 ? c & 0x07u : n == 3 ? c & 0x0Fu : c & 0x1Fu;
  if (n == 1 || i + n > s.size()) {
    out += '?';
    return 1;
  }
  for (size_t k = 1; k < n; ++k) {
    auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) {
      out += '?';
      return 1;
    }
    cp = (cp << 6) | (b & 0x3Fu);
  }
  out += fmt::format("\\[u{:04X}]", cp);
  return n;
}

// Text for roff: a backslash is \e; every '-' is \-, so that options and
// negative numbers stay ASCII minus signs when copied from the page.
std::string escape(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    char c = s[i];
    if (static_cast<unsigned char>(c) >= 0x80) {
      i += escape_utf8(s, i, out);
      continue;
    }
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else if (c == '\t')
      out += ' ';
    else if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7F)
      out += c;
    ++i;
  }
  return out;
}

// A line of text (not a request): \& keeps a '.' or ''' at its start from
// being read as one.
std::string line(std::string_view s) {
  std::string e = escape(s);
  if (!e.empty() && (e[0] == '.' || e[0] == '\'')) e = "\\&" + e;
  return e + "\n";
}

std::string bold(std::string_view s) { return "\\fB" + escape(s) + "\\fR"; }
std::string italic(std::string_view s) { return "\\fI" + escape(s) + "\\fR"; }

// "--renderer raster|trace|compare", "-o, --out TEXT", "--data TEXT ...": an option as the page shows it.
std::string option_tag(const CLI::Option& o) {
  std::string tag;
  for (const std::string& n : option_names(o)) tag += (tag.empty() ? "" : ", ") + bold(n);
  if (o.get_positional()) tag = italic(o.get_name(true));
  Value v = value_of(o);
  if (v.flag || o.get_positional()) return tag;
  std::string value;
  for (const std::string& c : v.choices) value += (value.empty() ? "" : "|") + italic(c);
  if (value.empty()) value = italic(!v.label.empty() && v.type == "TEXT" ? v.label : v.type);
  return tag + " " + value + (v.repeatable ? " ..." : "");
}

std::string option_help(const CLI::Option& o) {
  Value v = value_of(o);
  std::string text = o.get_description();
  if (!v.range.empty()) text += ", " + v.range;
  if (!o.get_default_str().empty()) text += " (default: " + o.get_default_str() + ")";
  if (o.get_required() && !o.get_positional()) text += " (required)";
  return line(text);
}

// The words after the command: required options, [options], then the positionals.
std::string usage(const Command& c) {
  std::string u = ".B lx";
  if (!c.path.empty()) u += " " + escape(c.path);
  u += "\n";
  std::string rest;
  bool optional = false;
  for (const CLI::Option* o : visible_options(*c.app)) {
    if (o->get_positional() || o == c.app->get_help_ptr()) continue;
    if (o->get_required())
      rest += option_tag(*o) + " ";
    else
      optional = true;
  }
  if (optional) rest += "[\\fIoptions\\fR] ";
  if (!subcommands(*c.app).empty()) rest += "\\fIcommand\\fR ";
  for (const CLI::Option* o : visible_options(*c.app)) {
    if (!o->get_positional()) continue;
    std::string p = italic(o->get_name(true)) + (value_of(*o).repeatable ? " ..." : "");
    rest += (o->get_required() ? p : "[" + p + "]") + " ";
  }
  if (!rest.empty()) rest.pop_back();
  return u + (rest.empty() ? "" : rest + "\n");
}

// The positionals, then the options group by group (Data, Rasterizer, ...) in the order --help shows them.
// Commands leave out --help, which OPTIONS lists once for all.
void options_section(const Command& c, std::ostream& out) {
  std::vector<const CLI::Option*> opts;
  for (const CLI::Option* o : visible_options(*c.app))
    if (c.path.empty() || o != c.app->get_help_ptr()) opts.push_back(o);
  std::vector<std::string> groups;
  bool positionals = false;
  for (const CLI::Option* o : opts) {
    positionals = positionals || o->get_positional();
    if (!o->get_positional() && std::find(groups.begin(), groups.end(), o->get_group()) == groups.end())
      groups.push_back(o->get_group());
  }
  auto items = [&](bool positional, const std::string& group) {
    for (const CLI::Option* o : opts)
      if (o->get_positional() == positional && (positional || o->get_group() == group))
        out << ".TP\n" << option_tag(*o) << "\n" << option_help(*o);
  };
  // Headings only where there is more than one kind to tell apart.
  bool headings = groups.size() + (positionals ? 1 : 0) > 1;
  if (positionals) {
    if (headings) out << ".PP\n" << italic("Arguments") << "\n";
    items(true, "");
  }
  for (const std::string& g : groups) {
    if (headings) out << ".PP\n" << italic(g) << "\n";
    items(false, g);
  }
}

// The footer add_help_examples (or the command itself) set: "Example:" and indented command lines.
void examples_section(const CLI::App& app, std::ostream& out) {
  std::istringstream footer(app.get_footer());
  bool open = false;
  for (std::string l; std::getline(footer, l);) {
    if (l.find_first_not_of(' ') == std::string::npos) continue;
    if (!open && l.back() == ':' && l.front() != ' ') {
      out << ".PP\n" << line(l);
      continue;
    }
    if (!open) out << ".RS\n.nf\n";
    open = true;
    out << line(l.substr(std::min(l.find_first_not_of(' '), size_t(2))));
  }
  if (open) out << ".fi\n.RE\n";
}

void command_section(const Command& c, std::ostream& out) {
  out << ".SS " << escape("lx " + c.path) << "\n" << usage(c) << ".PP\n" << line(c.app->get_description());
  options_section(c, out);
  examples_section(*c.app, out);
}

// After the commands: what the tree cannot say.
const char* const kTail = R"(.SH EXIT STATUS
.TP
.B 0
Success.
.TP
.B 1
Bad input: a file lx cannot read, or a value it cannot use; the message is on standard error. A command
that goes on past a bad file does the rest of its work and then ends with 1.
.TP
.B 2
Usage: an unknown command or option, or a missing argument.
.SH ENVIRONMENT
.TP
.B LX_SAMPLE_DIR
The folder of the sample data set, which the world commands (cells, scene, render, export, map, batch,
check) load when given no data options; lx writes it there the first time it is needed. Without it, an lx
run from its build folder uses the sample/ folder there, and an installed one
.IR $XDG_CACHE_HOME/lxengine/sample .
.TP
.B XDG_CACHE_HOME
Where the sample data goes, as above; when unset,
.IR $HOME/.cache/lxengine/sample .
.TP
.B LX_EMBREE_CONFIG
A device configuration the ray tracer passes to Embree, as Embree's own configuration string (for
example
.BR isa=avx2 ,
to run the kernels a CPU without AVX\-512 runs, for benchmarks). Unset: Embree's defaults.
.SH FILES
.TP
.I ~/.config/openmw/openmw.cfg
OpenMW's configuration: data folders, content files and fallback archives. lx reads one only when given
.BR \-\-openmw\-cfg .
.TP
.I Morrowind.ini
The original engine's configuration, read with
.BR \-\-morrowind\-ini .
.TP
.I /usr/share/bash\-completion/completions/lx
The bash completion script, as
.B lx completion bash
prints it.
.SH SEE ALSO
.BR bash (1),
.BR man (1)
.PP
.B lx
.I command
.B \-\-help
prints a command's options and examples.
)";

}  // namespace

std::string man_page(const CLI::App& root) {
  std::ostringstream out;
  std::vector<Command> all = commands(root);
  std::string summary = root.get_description();
  if (summary.rfind(root.get_name() + ": ", 0) == 0) summary.erase(0, root.get_name().size() + 2);
  // No date in .TH: the page is built from the sources and should not change from one day to the next.
  out << ".\\\" lx(1), printed by lx man from the command line of lx " << escape(version()) << ". Do not edit.\n"
      << ".TH LX 1 \"\" \"lxengine " << escape(version()) << "\" \"lxengine manual\"\n"
      // Left-aligned and unhyphenated: paths and option names stay whole.
      << ".ad l\n.nh\n"
      << ".SH NAME\nlx \\- " << line(summary) << ".SH SYNOPSIS\n"
      << usage(all.front()) << ".br\n.B lx \\-\\-version\n"
      << ".SH DESCRIPTION\n"
      << line("lx reads, checks, converts and renders Morrowind's data and data in its format (TES3): plugins, "
              "BSA archives, NIF models, textures, and whole load orders given as data folders and content files "
              "or by an openmw.cfg.")
      << ".PP\n"
      << line("Each command is described under COMMANDS, with its options and an example;")
      << ".B lx\n.I command\n.B \\-\\-help\n" << line("prints the same for one command.");
  if (!subcommands(root).empty() && subcommands(root).front()->get_fallthrough())
    out << line("The options of lx itself, below, may also come after the command.");
  out << ".SH OPTIONS\n";
  options_section(all.front(), out);
  out << ".SH COMMANDS\n";
  for (size_t i = 1; i < all.size(); ++i) command_section(all[i], out);
  out << kTail;
  return out.str();
}

}  // namespace lx::cli::docs
