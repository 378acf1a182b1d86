// An example for every subcommand's --help, in one table so that they read
// alike and a test can check that none is missing (cli_test.cpp). A command
// that writes its own footer (lx map, batch, export) keeps it.
#include "lx/cli.h"

#include <map>
#include <string>

namespace lx::cli {

namespace {

const std::map<std::string, std::string>& examples() {
  static const std::map<std::string, std::string> table = {
      {"info", "lx info Morrowind.esm\n  lx info --json meshes/f/furn_com_chair_01.nif"},
      {"esm stats", "lx esm stats --json \"Data Files/Tribunal.esm\""},
      {"esm dump", "lx esm dump Morrowind.esm --type LIGH --id torch_256"},
      {"esm generate", "lx esm generate synthetic.esm --scale 0.25   (a quarter of Morrowind.esm's size)"},
      {"bsa list", "lx bsa list --json \"Data Files/Morrowind.bsa\""},
      {"bsa extract", "lx bsa extract \"Data Files/Morrowind.bsa\" out/ --match 'meshes\\f\\*'"},
      {"bsa pack", "lx bsa pack mydata/ mymod.bsa"},
      {"vfs ls", "lx vfs ls --data \"Data Files\" 'textures\\tx_wood*'"},
      {"vfs show", "lx vfs show --openmw-cfg ~/.config/openmw/openmw.cfg"},
      {"nif dump", "lx nif dump --json meshes/f/furn_com_chair_01.nif"},
      {"nif tree", "lx nif tree meshes/f/furn_com_chair_01.nif"},
      {"image convert", "lx image convert tx_wood.dds wood.png\n  lx image convert wood.png wood.dds --format dxt1 --mips"},
      {"sample", "lx sample out/data   (then: lx cells --openmw-cfg out/data/openmw.cfg)"},
      {"cells", "lx cells --openmw-cfg ~/.config/openmw/openmw.cfg --json"},
      {"scene", "lx scene --cell \"Lx Sample Hall\" --json\n  lx scene --data \"Data Files\" --content Morrowind.esm --cell -3,-2 --radius 1"},
      {"render",
       "lx render --out hall.png   (the sample hall)\n"
       "  lx render --openmw-cfg openmw.cfg --cell \"Balmora, Guild of Mages\" --renderer trace --out mages.png"},
      {"view",
       "lx view   (the sample hall)\n"
       "  lx view --openmw-cfg openmw.cfg --cell \"Balmora, Guild of Mages\" --script shots.txt"},
      {"check", "lx check --data \"Data Files\" --content OAAB_Data.esm --content OAAB_Cells.ESP"},
      {"completion bash", "lx completion bash > ~/.local/share/bash-completion/completions/lx"},
      {"man", "lx man | man -l -   (or: lx man > lx.1)"},
  };
  return table;
}

void walk(CLI::App* app, const std::string& path) {
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) {
    std::string name = path.empty() ? sub->get_name() : path + " " + sub->get_name();
    if (sub->get_footer().empty())
      if (auto it = examples().find(name); it != examples().end()) sub->footer((it->second.find('\n') == std::string::npos ? "Example:\n  " : "Examples:\n  ") + it->second);
    walk(sub, name);
  }
}

}  // namespace

void add_help_examples(CLI::App& app) { walk(&app, ""); }

std::vector<std::string> leaf_commands(CLI::App& app) {
  std::vector<std::string> out;
  std::function<void(CLI::App*, const std::string&)> visit = [&](CLI::App* a, const std::string& path) {
    auto subs = a->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty() && !path.empty()) out.push_back(path);
    for (CLI::App* s : subs) visit(s, path.empty() ? s->get_name() : path + " " + s->get_name());
  };
  visit(&app, "");
  return out;
}

}  // namespace lx::cli
