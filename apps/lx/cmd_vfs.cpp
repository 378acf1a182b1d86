// lx vfs ls | show: what the virtual file system resolves from the data
// options, and where each path comes from.
#include <fmt/format.h>

#include "core/encoding.h"
#include "lx/cli.h"
#include "lx/data_options.h"
#include "vfs/vfs.h"

namespace lx::cli {

namespace {

std::string_view kind_name(vfs::ProviderKind k) { return k == vfs::ProviderKind::Folder ? "folder" : "archive"; }

struct VfsArgs {
  DataOptions data;
  std::string glob = "*";
  bool json = false;
};

void ls(const VfsArgs& a, Context& ctx) {
  vfs::Vfs v = build_vfs(a.data, ctx);
  CodePage cp = data_code_page(v);
  std::vector<vfs::FileInfo> files = v.list(a.glob);
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const vfs::FileInfo& f : files) {
      const vfs::Provider& p = v.provider(f);
      out.push_back({{"path", to_utf8(f.path, cp)},
                     {"provider", p.name},
                     {"kind", kind_name(p.kind)},
                     {"size", f.size}});
    }
    ctx.print_json(out);
    return;
  }
  size_t width = 0;
  for (const vfs::FileInfo& f : files) width = std::max(width, f.path.size());
  for (const vfs::FileInfo& f : files)
    ctx.out << fmt::format("{:<{}}  {}\n", to_utf8(f.path, cp), width, v.provider(f).name);
}

void show(const VfsArgs& a, Context& ctx) {
  vfs::Vfs v = build_vfs(a.data, ctx);
  nlohmann::json providers = nlohmann::json::array();
  std::vector<size_t> counts(v.providers().size());
  for (const vfs::FileInfo& f : v.list()) ++counts[f.provider];
  for (size_t i = 0; i < v.providers().size(); ++i) {
    const vfs::Provider& p = v.providers()[i];
    providers.push_back({{"kind", kind_name(p.kind)},
                         {"name", p.name},
                         {"path", p.path.string()},
                         {"files_served", counts[i]}});
  }
  nlohmann::json content = nlohmann::json::array();
  for (const vfs::ContentFile& c : v.content())
    content.push_back({{"name", c.name}, {"path", c.path.empty() ? nlohmann::json() : nlohmann::json(c.path.string())}});
  if (a.json) {
    ctx.print_json({{"files", v.size()},
                    {"providers", providers},
                    {"content", content},
                    {"encoding", code_page_name(data_code_page(v))},
                    {"errors", v.errors()},
                    {"warnings", v.warnings()}});
    return;
  }
  ctx.out << fmt::format("{} files; encoding {}\n", v.size(), code_page_name(data_code_page(v)));
  for (const auto& p : providers)
    ctx.out << fmt::format("{:<8} {:>7} served  {}\n", p["kind"].get<std::string>(), p["files_served"].get<size_t>(),
                           p["path"].get<std::string>());
  for (const vfs::ContentFile& c : v.content())
    ctx.out << fmt::format("content  {}  {}\n", c.name, c.path.empty() ? "(not found)" : c.path.string());
}

}  // namespace

void add_vfs(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("vfs", "The virtual file system over data folders and archives");
  cmd->require_subcommand(1);
  auto args = std::make_shared<VfsArgs>();

  auto* l = cmd->add_subcommand("ls", "List the paths the VFS resolves and the folder or archive of each");
  add_data_options(l, args->data);
  l->add_option("GLOB", args->glob, "Only paths matching this glob (* and ?, any case, / or \\)");
  l->add_flag("--json", args->json, "Machine-readable output: [{path, provider, kind, size}]");
  l->callback([&ctx, args] { ls(*args, ctx); });

  auto* s = cmd->add_subcommand("show", "The data folders, archives and content files, as resolved");
  add_data_options(s, args->data);
  s->add_flag("--json", args->json, "Machine-readable output");
  s->callback([&ctx, args] { show(*args, ctx); });
}

}  // namespace lx::cli
