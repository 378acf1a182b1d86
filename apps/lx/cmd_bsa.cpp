// lx bsa list | extract | pack: Morrowind archives.
#include <fmt/format.h>

#include <cstring>
#include <filesystem>

#include "core/encoding.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "core/safe_path.h"
#include "formats/bsa/archive.h"
#include "formats/bsa/writer.h"
#include "lx/cli.h"
#include "vfs/glob.h"

namespace lx::cli {

namespace {

namespace fs = std::filesystem;

struct BsaArgs {
  std::string archive, dir, match = "*", encoding = "win1252";
  bool json = false;
};

CLI::Option* add_encoding(CLI::App* cmd, BsaArgs& a) {
  return cmd->add_option("--encoding", a.encoding, "Code page of the entry names (win1250, win1251, win1252)")
      ->check(CLI::Validator(
          [](std::string& v) { return parse_code_page(v) ? std::string() : "unknown encoding '" + v + "'"; },
          "ENCODING"));
}

bsa::Archive load(const std::string& path, Context& ctx) {
  bsa::Archive a = bsa::Archive::load(path);
  for (const std::string& w : a.warnings()) ctx.warn(path + ": " + w);
  return a;
}

void list(const BsaArgs& a, Context& ctx) {
  bsa::Archive ar = load(a.archive, ctx);
  CodePage cp = *parse_code_page(a.encoding);
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const bsa::Entry& e : ar.entries())
      out.push_back({{"name", to_utf8(e.name, cp)},
                     {"size", e.size},
                     {"offset", ar.file_offset(e)},
                     {"hash", bsa::hash_hex(e.hash)}});
    ctx.print_json(out);
    return;
  }
  ctx.out << fmt::format("{:>10}  {:>10}  {:<16}  {}\n", "offset", "size", "hash", "name");
  for (const bsa::Entry& e : ar.entries())
    ctx.out << fmt::format("{:>#10x}  {:>10}  {}  {}\n", ar.file_offset(e), e.size, bsa::hash_hex(e.hash),
                           to_utf8(e.name, cp));
  ctx.out << fmt::format("{} files\n", ar.size());
}

void extract(const BsaArgs& a, Context& ctx) {
  bsa::Archive ar = load(a.archive, ctx);
  CodePage cp = *parse_code_page(a.encoding);
  vfs::Glob glob(a.match);
  fs::path root(a.dir);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) {
    IoError e("cannot create the output folder: " + ec.message());
    e.set_file(a.dir);
    throw e;
  }
  size_t extracted = 0;
  uint64_t bytes = 0;
  nlohmann::json refused = nlohmann::json::array();
  for (size_t i = 0; i < ar.size(); ++i) {
    const bsa::Entry& e = ar.entries()[i];
    if (!glob.matches(ar.normalized_names()[i])) continue;
    std::string name = to_utf8(e.name, cp);
    try {
      // Every entry name goes through safe_join: an archive is untrusted
      // input and must not write outside the folder the user named.
      fs::path out = safe_join(root, name);
      fs::create_directories(out.parent_path(), ec);
      if (ec) {
        IoError err("cannot create the folder: " + ec.message());
        err.set_file(out.parent_path().string());
        throw err;
      }
      write_file(out, ar.bytes(e));
      ++extracted;
      bytes += e.size;
    } catch (const Error& err) {
      // Report and go on: one bad name must not cost the other entries.
      ctx.err << "lx: " << a.archive << ": entry " << i << ": " << err.what() << "\n";
      refused.push_back({{"name", name}, {"error", err.what()}});
      ctx.status = 1;
    }
  }
  if (a.json) {
    ctx.print_json({{"archive", a.archive}, {"outdir", a.dir}, {"extracted", extracted}, {"bytes", bytes},
                    {"refused", refused}});
    return;
  }
  ctx.out << fmt::format("extracted {} file{} ({} bytes) to {}", extracted, extracted == 1 ? "" : "s", bytes, a.dir);
  if (!refused.empty()) ctx.out << fmt::format("; refused {}", refused.size());
  ctx.out << "\n";
}

void pack(const BsaArgs& a, Context& ctx) {
  fs::path out(a.archive);
  std::vector<uint8_t> bytes = bsa::pack_folder(a.dir, *parse_code_page(a.encoding), out);
  write_file(out, bytes);
  uint32_t files;
  std::memcpy(&files, bytes.data() + 8, 4);
  if (a.json) {
    ctx.print_json({{"archive", a.archive}, {"files", files}, {"size", bytes.size()}});
    return;
  }
  ctx.out << fmt::format("packed {} file{} into {} ({} bytes)\n", files, files == 1 ? "" : "s", a.archive,
                         bytes.size());
}

}  // namespace

void add_bsa(CLI::App& app, Context& ctx) {
  auto* bsa = app.add_subcommand("bsa", "Morrowind BSA archives: list, extract, pack");
  bsa->require_subcommand(1);

  auto args = std::make_shared<BsaArgs>();
  auto* ls = bsa->add_subcommand("list", "List the entries: name, size, offset in the file, stored hash");
  ls->add_option("ARCHIVE", args->archive, "The .bsa file")->required();
  ls->add_flag("--json", args->json, "Machine-readable output: [{name, size, offset, hash}]");
  add_encoding(ls, *args);
  ls->callback([&ctx, args] { list(*args, ctx); });

  auto* ex = bsa->add_subcommand("extract", "Write the entries to a folder (never outside it)");
  ex->add_option("ARCHIVE", args->archive, "The .bsa file")->required();
  ex->add_option("OUTDIR", args->dir, "Output folder (created if missing)")->required();
  ex->add_option("--match", args->match, "Only names matching this glob (* and ?, any case, / or \\)");
  ex->add_flag("--json", args->json, "Machine-readable summary");
  add_encoding(ex, *args);
  ex->callback([&ctx, args] { extract(*args, ctx); });

  auto* pk = bsa->add_subcommand("pack", "Pack a folder into a new archive (names lower-cased, as the CS does)");
  pk->add_option("DIR", args->dir, "Folder to pack")->required();
  pk->add_option("ARCHIVE", args->archive, "The .bsa file to write")->required();
  pk->add_flag("--json", args->json, "Machine-readable summary");
  add_encoding(pk, *args);
  pk->callback([&ctx, args] { pack(*args, ctx); });
}

}  // namespace lx::cli
