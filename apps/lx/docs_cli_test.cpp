#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "core/test_support.h"
#include "lx/cli_test_support.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

// The tree the real lx parses with, to compare the generated texts against.
struct Tree {
  std::ostringstream out, err;
  cli::Context ctx{out, err};
  CLI::App app{"lx", "lx"};
  Tree() { cli::add_commands(app, ctx); }
};

// "--out" as the manual page types it.
std::string roff(std::string s) {
  std::string out;
  for (char c : s) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool have(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

// Runs a shell command; its standard output and error, and its exit status.
std::pair<std::string, int> shell(const std::string& command) {
  std::string out;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return {"popen failed", -1};
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  int status = ::pclose(p);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(DocsCli, ManPageHasEveryCommand) {
  Tree t;
  test::CliResult r = test::run_lx({"man"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> leaves = cli::leaf_commands(t.app);
  EXPECT_GE(leaves.size(), 20u);
  for (const std::string& leaf : leaves)
    EXPECT_NE(r.out.find("\n.SS lx " + roff(leaf) + "\n"), std::string::npos) << leaf;
  EXPECT_NE(r.out.find("\n.SS lx esm\n"), std::string::npos) << "a command with subcommands has a section too";
}

TEST(DocsCli, ManPageTitleNamesTheVersion) {
  test::CliResult r = test::run_lx({"man"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\n.TH LX 1 \"\" \"lxengine " LX_VERSION_FOR_TEST "\""), std::string::npos)
      << r.out.substr(0, 300);
  for (const char* section : {"NAME", "SYNOPSIS", "DESCRIPTION", "OPTIONS", "COMMANDS", "EXIT STATUS", "ENVIRONMENT",
                              "FILES", "SEE ALSO"})
    EXPECT_NE(r.out.find("\n.SH " + std::string(section) + "\n"), std::string::npos) << section;
  EXPECT_NE(r.out.find("\n.B LX_SAMPLE_DIR\n"), std::string::npos);
}

TEST(DocsCli, ManPageHasEveryRenderOptionWithItsHelp) {
  Tree t;
  std::string page = test::run_lx({"man"}).out;
  // From the render section on: the options of other commands do not count.
  std::string render = page.substr(page.find("\n.SS lx render\n"));
  render = render.substr(0, render.find("\n.SS ", 1));
  size_t count = 0;
  CLI::App* cmd = t.app.get_subcommand("render");
  for (const CLI::Option* o : cmd->get_options())
    for (const std::string& l : o->get_lnames()) {
      if (o == cmd->get_help_ptr()) continue;  // listed once, under OPTIONS
      EXPECT_NE(render.find("\\fB" + roff("--" + l) + "\\fR"), std::string::npos) << "--" << l;
      ++count;
    }
  EXPECT_GT(count, 30u);
  EXPECT_NE(render.find("\\fIraster\\fR|\\fItrace\\fR|\\fIcompare\\fR"), std::string::npos)
      << "--renderer's choices, from its CLI::IsMember";
  EXPECT_NE(render.find("Image width, 1 to 16384"), std::string::npos) << "--width's help and range";
  EXPECT_NE(render.find("\n.PP\n\\fIRay tracer\\fR\n"), std::string::npos) << "the option groups";
}

TEST(DocsCli, ManPageShowsTheHelpExamples) {
  std::string page = test::run_lx({"man"}).out;
  EXPECT_NE(page.find("\nlx esm generate synthetic.esm \\-\\-scale 0.25"), std::string::npos);
  EXPECT_NE(page.find("\nlx map \\-\\-openmw\\-cfg ~/.config/openmw/openmw.cfg \\-\\-out map"), std::string::npos)
      << "a footer a command wrote itself";
  EXPECT_NE(page.find("meshes\\ef\\e*"), std::string::npos) << "backslashes as \\e";
}

// Every line is text or one of the requests the generator writes; a '.' or
// ''' that starts a line of text would be read as a request.
TEST(DocsCli, ManPageLinesAreTextOrKnownRequests) {
  std::string page = test::run_lx({"man"}).out;
  const std::set<std::string> requests = {"\\\"", "TH", "SH", "SS", "TP", "PP", "RS", "RE",
                                          "nf", "fi", "br", "B", "I", "BR", "IR", "ad", "nh"};
  int n = 0;
  for (const std::string& l : lines(page)) {
    ++n;
    ASSERT_FALSE(l.empty()) << "line " << n << ": an empty line is a paragraph break man(7) does not want";
    EXPECT_NE(l[0], '\'') << "line " << n << ": " << l;
    if (l[0] == '.') {
      std::string name = l.substr(1, l.find(' ') == std::string::npos ? std::string::npos : l.find(' ') - 1);
      EXPECT_TRUE(requests.count(name)) << "line " << n << ": " << l;
    }
    if (l.rfind(".\\\"", 0) == 0) continue;
    for (size_t i = 0; i < l.size(); ++i)
      if (l[i] == '-') {
        EXPECT_TRUE(i > 0 && l[i - 1] == '\\') << "line " << n << ": a bare '-': " << l;
      }
    for (char c : l) EXPECT_LT(static_cast<unsigned char>(c), 0x80u) << "line " << n << ": not ASCII";
  }
}

TEST(DocsCli, ManPageRendersWithoutWarnings) {
  test::TempDir dir;
  write(dir / "lx.1", test::run_lx({"man"}).out);
  std::string file = quote((dir / "lx.1").string()), errors = quote((dir / "err").string());
  std::string command;
  if (have("groff"))
    command = "groff -man -Tutf8 -ww -P-cbou " + file + " 2>" + errors;  // -P-cbou: plain text, no overstriking
  else if (have("man"))
    command = "MANPAGER=cat MANWIDTH=100 man --warnings -l " + file + " 2>" + errors;
  else
    GTEST_SKIP() << "neither groff nor man is installed (Debian: groff-base); the page was not rendered";
  auto [text, code] = shell(command);
  EXPECT_EQ(code, 0) << command;
  std::ifstream err(dir / "err");
  std::string warnings((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(warnings, "") << command;
  EXPECT_NE(text.find("Header, masters and record counts per type"), std::string::npos) << text.substr(0, 2000);
  EXPECT_NE(text.find("EXIT STATUS"), std::string::npos);
}

// The script's _lx_options line for a command: its option names.
std::set<std::string> completion_options(const std::string& script, const std::string& command) {
  std::set<std::string> out;
  std::string key = "    '" + command + "') REPLY='";
  size_t at = script.find(key, script.find("_lx_options() {"));
  if (at == std::string::npos) return out;
  at += key.size();
  std::istringstream words(script.substr(at, script.find('\'', at) - at));
  for (std::string w; words >> w;) out.insert(w);
  return out;
}

TEST(DocsCli, CompletionHasEveryCommandAndRenderOption) {
  Tree t;
  test::CliResult r = test::run_lx({"completion", "bash"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string& leaf : cli::leaf_commands(t.app))
    EXPECT_NE(r.out.find("'" + leaf + "') REPLY='"), std::string::npos) << leaf;
  std::set<std::string> render = completion_options(r.out, "render");
  for (const CLI::Option* o : t.app.get_subcommand("render")->get_options()) {
    for (const std::string& l : o->get_lnames()) EXPECT_TRUE(render.count("--" + l)) << "--" << l;
    for (const std::string& s : o->get_snames()) EXPECT_TRUE(render.count("-" + s)) << "-" << s;
  }
  EXPECT_TRUE(render.count("--quiet")) << "lx's own options are taken after the command too";
  EXPECT_FALSE(render.count("--version"));
}

// Runs _lx as bash would for the words (the last one the word being
// completed), in `dir`; its candidates, sorted.
std::vector<std::string> complete(const fs::path& script, const fs::path& dir, const std::vector<std::string>& words) {
  std::string array;
  for (const std::string& w : words) array += " " + quote(w);
  std::string body = "source " + quote(script.string()) + " && cd " + quote(dir.string()) + " && COMP_WORDS=(" + array +
                     ") && COMP_CWORD=" + std::to_string(words.size() - 1) +
                     " && _lx && printf '%s\\n' \"${COMPREPLY[@]}\" | LC_ALL=C sort";
  auto [out, code] = shell("bash --norc --noprofile -c " + quote(body));
  EXPECT_EQ(code, 0) << out;
  std::vector<std::string> got;
  for (const std::string& l : lines(out))
    if (!l.empty()) got.push_back(l);
  return got;
}

using Words = std::vector<std::string>;

TEST(DocsCli, BashCompletesCommandsOptionsAndValues) {
  if (!have("bash")) GTEST_SKIP() << "no bash to run the completion script in";
  test::TempDir dir;
  fs::path script = dir / "lx.bash";
  write(script, test::run_lx({"completion", "bash"}).out);
  auto [syntax, code] = shell("bash -n " + quote(script.string()));
  ASSERT_EQ(code, 0) << syntax;
  fs::create_directory(dir / "data");
  write(dir / "data" / "Morrowind.esm", "TES3");
  write(dir / "data" / "notes.txt", "");
  fs::path d = dir / "data";

  EXPECT_EQ(complete(script, d, {"lx", "esm", ""}), (Words{"dump", "generate", "stats"}));
  Words top = complete(script, d, {"lx", ""});
  for (const char* c : {"info", "esm", "render", "check", "man", "completion"})
    EXPECT_NE(std::find(top.begin(), top.end(), c), top.end()) << c;
  EXPECT_EQ(complete(script, d, {"lx", "-q", "esm", "d"}), (Words{"dump"})) << "past lx's own flag";
  EXPECT_EQ(complete(script, d, {"lx", "completion", ""}), (Words{"bash"}));
  EXPECT_EQ(complete(script, d, {"lx", "render", "--rend"}), (Words{"--renderer"}));
  EXPECT_EQ(complete(script, d, {"lx", "render", "--renderer", ""}), (Words{"compare", "raster", "trace"}));
  EXPECT_EQ(complete(script, d, {"lx", "render", "--renderer", "=", "t"}), (Words{"trace"})) << "--renderer=t";
  EXPECT_EQ(complete(script, d, {"lx", "map", "--renderer", ""}), (Words{"raster", "trace"}));
  EXPECT_EQ(complete(script, d, {"lx", "image", "convert", "--format", "d"}), (Words{"dxt1", "dxt5"}));
  EXPECT_EQ(complete(script, d, {"lx", "render", "--width", ""}), Words{}) << "a number: nothing to offer";
  EXPECT_EQ(complete(script, d, {"lx", "render", "-o", "M"}), (Words{"Morrowind.esm"}));
  EXPECT_EQ(complete(script, d, {"lx", "render", "--openmw-cfg", "n"}), (Words{"notes.txt"}));
  // The value of --cell is passed over: the command is still render.
  EXPECT_EQ(complete(script, d, {"lx", "render", "--cell", "Hall", "--no-f"}), (Words{"--no-fog"}));
  EXPECT_EQ(complete(script, d, {"lx", "esm", "stats", "--json", ""}), (Words{"Morrowind.esm", "notes.txt"}));
  EXPECT_EQ(complete(script, d, {"lx", "esm", "stats", "-"}),
            (Words{"--encoding", "--help", "--json", "--quiet", "-h", "-q"}));
  std::string list = "source " + quote(script.string()) + " && complete -p lx";
  auto [registered, rc] = shell("bash --norc --noprofile -c " + quote(list));
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(registered, "complete -F _lx lx\n");
}

}  // namespace
}  // namespace lx
