#include "vfs/vfs.h"

#include <gtest/gtest.h>

#include <atomic>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/bsa/writer.h"

namespace lx::vfs {

namespace fs = std::filesystem;

namespace {

void put(const fs::path& p, std::string_view s) {
  fs::create_directories(p.parent_path());
  write_file(p, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
}

void put_bsa(const fs::path& p, const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<bsa::PackEntry> in;
  for (auto& [name, data] : files)
    in.push_back({name, {reinterpret_cast<const uint8_t*>(data.data()), data.size()}});
  fs::create_directories(p.parent_path());
  write_file(p, bsa::pack(in));
}

std::string text(const Vfs& v, std::string_view path) {
  FileData d = v.read(path);
  return std::string(d.bytes.begin(), d.bytes.end());
}

std::string from(const Vfs& v, std::string_view path) { return v.provider(*v.find(path)).name; }

Config folders(std::initializer_list<fs::path> dirs) {
  Config c;
  c.data_dirs = dirs;
  return c;
}

}  // namespace

TEST(Vfs, LaterDataFolderWins) {
  test::TempDir t;
  put(t / "d1/meshes/a.nif", "one");
  put(t / "d1/meshes/only1.nif", "1");
  put(t / "d2/Meshes/A.NIF", "two");
  Vfs v(folders({t / "d1", t / "d2"}));
  EXPECT_TRUE(v.errors().empty());
  EXPECT_EQ(text(v, "meshes\\a.nif"), "two");
  EXPECT_EQ(from(v, "meshes/a.nif"), (t / "d2").string());
  EXPECT_EQ(text(v, "meshes\\only1.nif"), "1");
  EXPECT_EQ(v.size(), 2u);
}

TEST(Vfs, LooseFilesOverrideEveryArchive) {
  test::TempDir t;
  put_bsa(t / "d1/test.bsa", {{"meshes\\a.nif", "archived a"}, {"meshes\\b.nif", "archived b"}});
  put(t / "d1/meshes/a.nif", "loose a");
  // A loose file in an earlier folder still wins over a later folder's archive.
  put(t / "d1/meshes/c.nif", "loose c");
  put_bsa(t / "d2/later.bsa", {{"meshes\\c.nif", "archived c"}});
  Vfs v(folders({t / "d1", t / "d2"}));
  EXPECT_TRUE(v.errors().empty());
  EXPECT_EQ(text(v, "meshes\\a.nif"), "loose a");
  EXPECT_EQ(text(v, "meshes\\b.nif"), "archived b");
  EXPECT_EQ(from(v, "meshes\\b.nif"), "test.bsa");
  EXPECT_EQ(text(v, "meshes\\c.nif"), "loose c");
  EXPECT_EQ(v.provider(*v.find("meshes\\b.nif")).kind, ProviderKind::Archive);
  EXPECT_EQ(v.provider(*v.find("meshes\\a.nif")).kind, ProviderKind::Folder);
}

TEST(Vfs, LaterArchiveWinsByDefaultNameOrderOrByTheList) {
  test::TempDir t;
  put_bsa(t / "d/A.bsa", {{"x.txt", "from a"}});
  put_bsa(t / "d/b.bsa", {{"x.txt", "from b"}});
  {
    Vfs v(folders({t / "d"}));
    EXPECT_EQ(text(v, "x.txt"), "from b");
  }
  Config c = folders({t / "d"});
  c.archives = {"B.BSA", "a.bsa"};  // names resolved case-insensitively
  Vfs v(c);
  EXPECT_TRUE(v.errors().empty());
  EXPECT_EQ(text(v, "x.txt"), "from a");
  EXPECT_EQ(from(v, "x.txt"), "A.bsa");
}

TEST(Vfs, LookupIgnoresCaseAndSeparators) {
  test::TempDir t;
  put(t / "Data/Meshes/F/Furn_Com_Chair_01.NIF", "chair");
  Vfs v(folders({t / "Data"}));
  ASSERT_TRUE(v.exists("meshes\\f\\furn_com_chair_01.nif"));
  EXPECT_TRUE(v.exists("MESHES/F/furn_com_chair_01.nif"));
  EXPECT_TRUE(v.exists("/meshes//f\\FURN_COM_CHAIR_01.nif"));
  auto f = v.find("meshes/f/furn_com_chair_01.nif");
  EXPECT_EQ(f->path, "meshes\\f\\furn_com_chair_01.nif");
  EXPECT_EQ(f->size, 5u);
  std::ostringstream ss;
  ss << v.open("Meshes\\F\\FURN_COM_CHAIR_01.nif")->rdbuf();
  EXPECT_EQ(ss.str(), "chair");
  EXPECT_FALSE(v.exists("meshes\\f\\furn_com_chair_02.nif"));
  try {
    v.open("meshes\\f\\missing.nif");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("'meshes\\f\\missing.nif' is not in the VFS"), std::string::npos);
  }
}

TEST(Vfs, TextureNamesResolveAsTheGameDoes) {
  test::TempDir t;
  put(t / "d/Textures/TX_A.dds", "a");
  put(t / "d/textures/tx_b.tga", "b");
  put(t / "d/textures/tx_c.dds", "c");
  put(t / "d/bookart/page.dds", "p");
  Vfs v(folders({t / "d"}));
  EXPECT_EQ(v.resolve_texture("tx_a.tga"), "textures\\tx_a.dds");
  EXPECT_EQ(v.resolve_texture("TX_A.TGA"), "textures\\tx_a.dds");
  EXPECT_EQ(v.resolve_texture("textures\\tx_a.bmp"), "textures\\tx_a.dds");
  EXPECT_EQ(v.resolve_texture("C:\\Work\\Data Files\\Textures\\tx_a.tga"), "textures\\tx_a.dds");
  EXPECT_EQ(v.resolve_texture("tx_b.tga"), "textures\\tx_b.tga");
  EXPECT_EQ(v.resolve_texture("sub\\dir\\tx_c.tga"), "textures\\tx_c.dds");
  EXPECT_EQ(v.resolve_texture("bookart/page.tga"), "bookart\\page.dds");
  EXPECT_EQ(v.resolve_texture("missing.tga"), std::nullopt);
  EXPECT_EQ(v.resolve_texture(""), std::nullopt);
  EXPECT_EQ(Vfs::texture_candidates("sub\\tx_b.tga"),
            (std::vector<std::string>{"textures\\sub\\tx_b.dds", "textures\\sub\\tx_b.tga", "textures\\tx_b.dds",
                                      "textures\\tx_b.tga"}));
  EXPECT_EQ(Vfs::texture_candidates("tx.dir\\noext"), (std::vector<std::string>{"textures\\tx.dir\\noext", "textures\\noext"}));
}

TEST(Vfs, MeshPathsGetTheMeshesPrefix) {
  EXPECT_EQ(Vfs::resolve_mesh("f\\Furn_Com_Chair_01.NIF"), "meshes\\f\\furn_com_chair_01.nif");
  EXPECT_EQ(Vfs::resolve_mesh("x/ex_hlaalu_b_01.nif"), "meshes\\x\\ex_hlaalu_b_01.nif");
}

TEST(Vfs, ListsWithProvidersSorted) {
  test::TempDir t;
  put_bsa(t / "d/arc.bsa", {{"meshes\\z.nif", "z"}, {"textures\\t.dds", "t"}});
  put(t / "d/meshes/a.nif", "a");
  Vfs v(folders({t / "d"}));
  std::vector<FileInfo> all = v.list();
  ASSERT_EQ(all.size(), 4u);  // arc.bsa itself is a loose file too
  EXPECT_EQ(all[0].path, "arc.bsa");
  EXPECT_EQ(all[1].path, "meshes\\a.nif");
  EXPECT_EQ(all[2].path, "meshes\\z.nif");
  EXPECT_EQ(v.provider(all[2]).name, "arc.bsa");
  std::vector<FileInfo> meshes = v.list("Meshes/*");
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(v.provider(meshes[0]).kind, ProviderKind::Folder);
  EXPECT_EQ(v.provider(meshes[1]).kind, ProviderKind::Archive);
  EXPECT_EQ(v.list("*.dds").size(), 1u);
}

TEST(Vfs, CorruptArchiveIsReportedAndTheOthersServed) {
  test::TempDir t;
  put(t / "d/Bad.bsa", std::string("\x00\x02\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00", 12));
  put_bsa(t / "d/good.bsa", {{"meshes\\ok.nif", "ok"}});
  Vfs v(folders({t / "d"}));
  ASSERT_EQ(v.errors().size(), 1u);
  EXPECT_NE(v.errors()[0].find("Bad.bsa: at 0x0: version field is 0x00000200"), std::string::npos) << v.errors()[0];
  EXPECT_EQ(text(v, "meshes\\ok.nif"), "ok");
}

TEST(Vfs, MissingFoldersArchivesAndContentAreReported) {
  test::TempDir t;
  put(t / "d1/Morrowind.esm", "m");
  put(t / "d2/Mod.ESP", "p");
  Config c = folders({t / "d1", t / "nope", t / "d2"});
  c.archives = {"Missing.bsa"};
  c.content = {"morrowind.esm", "mod.esp", "absent.esp"};
  Vfs v(c);
  ASSERT_EQ(v.errors().size(), 3u);
  EXPECT_NE(v.errors()[0].find("nope: data folder does not exist"), std::string::npos);
  EXPECT_NE(v.errors()[1].find("archive 'Missing.bsa' is not in any data folder"), std::string::npos);
  EXPECT_NE(v.errors()[2].find("content file 'absent.esp' is not in any data folder"), std::string::npos);
  ASSERT_EQ(v.content().size(), 3u);
  EXPECT_EQ(v.content()[0].path, t / "d1/Morrowind.esm");
  EXPECT_EQ(v.content()[1].path, t / "d2/Mod.ESP");
  EXPECT_TRUE(v.content()[2].path.empty());
  EXPECT_EQ(v.content()[1].name, "mod.esp");
  EXPECT_EQ(text(v, "morrowind.esm"), "m");
}

TEST(Vfs, CaseTwinsInOneFolderAreReported) {
  test::TempDir t;
  put(t / "d/a/X.txt", "upper");
  put(t / "d/a/x.txt", "lower");
  Vfs v(folders({t / "d"}));
  ASSERT_EQ(v.warnings().size(), 1u);
  EXPECT_NE(v.warnings()[0].find("differ only in case"), std::string::npos);
  EXPECT_EQ(text(v, "a\\x.txt"), "upper");  // 'X' sorts before 'x'
}

TEST(Vfs, StreamsAndBytesOutliveTheVfs) {
  test::TempDir t;
  put_bsa(t / "d/arc.bsa", {{"in\\archive.txt", "archived"}});
  put(t / "d/loose.txt", "loose");
  std::unique_ptr<std::istream> s;
  FileData d;
  {
    Vfs v(folders({t / "d"}));
    Vfs moved = std::move(v);
    s = moved.open("in/archive.txt");
    d = moved.read("loose.txt");
  }
  std::ostringstream ss;
  ss << s->rdbuf();
  EXPECT_EQ(ss.str(), "archived");
  EXPECT_EQ(std::string(d.bytes.begin(), d.bytes.end()), "loose");
}

TEST(Vfs, ConcurrentReadsFromManyThreads) {
  test::TempDir t;
  std::vector<std::pair<std::string, std::string>> archived;
  for (int i = 0; i < 64; ++i) archived.push_back({"a\\f" + std::to_string(i) + ".bin", std::string(100 + i, static_cast<char>('a' + i % 26))});
  put_bsa(t / "d/arc.bsa", archived);
  for (int i = 0; i < 16; ++i) put(t / ("d/Loose/L" + std::to_string(i) + ".txt"), std::string(50 + i, static_cast<char>('A' + i)));
  const Vfs v(folders({t / "d"}));
  std::atomic<int> bad{0}, reads{0};
  std::vector<std::thread> threads;
  for (int th = 0; th < 8; ++th)
    threads.emplace_back([&, th] {
      for (int round = 0; round < 10; ++round) {
        for (int i = 0; i < 64; ++i) {
          const auto& [name, data] = archived[static_cast<size_t>((i + th) % 64)];
          std::ostringstream ss;
          ss << v.open(name)->rdbuf();
          if (ss.str() != data) ++bad;
          ++reads;
        }
        for (int i = 0; i < 16; ++i) {
          std::string want(50 + i, static_cast<char>('A' + i));
          if (text(v, "loose\\l" + std::to_string(i) + ".txt") != want) ++bad;
          if (!v.resolve_texture("x.tga") && v.exists("textures\\x.dds")) ++bad;
          ++reads;
        }
        if (v.list("loose\\*").size() != 16) ++bad;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(reads.load(), 8 * 10 * 80);
}

TEST(Vfs, FromAMorrowindIni) {
  test::TempDir t;
  put_bsa(t / "Data Files/Morrowind.bsa", {{"meshes\\m.nif", "from morrowind.bsa"}, {"meshes\\t.nif", "old"}});
  put_bsa(t / "Data Files/Tribunal.bsa", {{"meshes\\t.nif", "from tribunal.bsa"}});
  put(t / "Data Files/Morrowind.esm", "esm");
  put(t / "Morrowind.ini", "[Game Files]\r\nGameFile0=Morrowind.esm\r\n[Archives]\r\nArchive 0=Tribunal.bsa\r\n");
  Vfs v(read_morrowind_ini(t / "Morrowind.ini"));
  EXPECT_TRUE(v.errors().empty());
  EXPECT_EQ(text(v, "meshes\\m.nif"), "from morrowind.bsa");
  EXPECT_EQ(text(v, "meshes\\t.nif"), "from tribunal.bsa");
  ASSERT_EQ(v.content().size(), 1u);
  EXPECT_EQ(v.content()[0].path, t / "Data Files/Morrowind.esm");
}

}  // namespace lx::vfs
