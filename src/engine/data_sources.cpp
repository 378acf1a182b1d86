#include "engine/data_sources.h"

#include "core/error.h"

namespace lx::engine {

bool DataSources::empty() const {
  return data.empty() && archives.empty() && content.empty() && openmw_cfg.empty() && morrowind_ini.empty();
}

vfs::Config config_of(const DataSources& s) {
  vfs::Config cfg;
  if (!s.openmw_cfg.empty()) cfg.append(vfs::read_openmw_cfg(s.openmw_cfg));
  if (!s.morrowind_ini.empty()) cfg.append(vfs::read_morrowind_ini(s.morrowind_ini));
  vfs::Config named;
  named.data_dirs.assign(s.data.begin(), s.data.end());
  named.archives = s.archives;
  named.content = s.content;
  if (!s.encoding.empty()) {
    named.encoding = parse_code_page(s.encoding);
    if (!named.encoding) throw Error("unknown encoding '" + s.encoding + "': expected win1250, win1251 or win1252");
  }
  cfg.append(named);
  return cfg;
}

vfs::Vfs open_vfs(const DataSources& s, Diagnostics& diag) {
  vfs::Config cfg = config_of(s);
  if (cfg.data_dirs.empty())
    throw Error("no data folder: give --data DIR, --openmw-cfg FILE or --morrowind-ini FILE");
  vfs::Vfs v(cfg);
  diag.warnings.insert(diag.warnings.end(), v.warnings().begin(), v.warnings().end());
  diag.errors.insert(diag.errors.end(), v.errors().begin(), v.errors().end());
  return v;
}

CodePage code_page_of(const vfs::Vfs& vfs) { return vfs.encoding().value_or(CodePage::Win1252); }

}  // namespace lx::engine
