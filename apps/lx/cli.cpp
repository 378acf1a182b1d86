#include "lx/cli.h"

#include "core/error.h"
#include "core/progress.h"
#include "lx_git_version.h"

namespace lx::cli {

void Context::warn(const std::string& message) const { err << "lx: warning: " << message << "\n"; }

void Context::print_json(const nlohmann::json& j) const {
  // Strings in lxengine's JSON are UTF-8 already; replace stray bytes rather
  // than throw, so that a dump of a badly encoded plugin still prints.
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

std::string version_text() {
  std::string v = "lx (lxengine) " LX_VERSION;
  if (*LX_GIT_DESCRIBE) v += std::string(" (git ") + LX_GIT_DESCRIBE + ")";
  return v;
}

void add_commands(CLI::App& app, Context& ctx) {
  add_info(app, ctx);
  add_esm(app, ctx);
  add_bsa(app, ctx);
  add_vfs(app, ctx);
  add_nif(app, ctx);
  add_image(app, ctx);
  add_sample(app, ctx);
  add_cells(app, ctx);
  add_scene(app, ctx);
  add_render(app, ctx);
  add_export(app, ctx);
  add_map(app, ctx);
  add_batch(app, ctx);
  add_check(app, ctx);
  add_docs(app, ctx);
  add_view(app, ctx);
  add_help_examples(app);
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Context ctx{out, err};
  CLI::App app{"lx: tools for Morrowind-format (TES3) game data", "lx"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "The version, and the git commit it was built from");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress output");
  app.fallthrough();  // --quiet anywhere on the line, after the subcommand too
  app.parse_complete_callback([&] { Progress::set_quiet(quiet); });
  add_commands(app, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp& e) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << e.what() << "\n";
      return 0;
    }
    err << "lx: " << e.what() << "\n";
    err << "Run with --help for more information.\n";
    return 2;
  } catch (const Error& e) {
    err << "lx: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "lx: " << e.what() << "\n";
    return 1;
  }
  return ctx.status;
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::vector<const char*> argv;
  argv.push_back("lx");
  for (const auto& a : args) argv.push_back(a.c_str());
  return run(static_cast<int>(argv.size()), argv.data(), out, err);
}

}  // namespace lx::cli
