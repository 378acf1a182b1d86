#include "vfs/config.h"

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"

namespace lx::vfs {

namespace fs = std::filesystem;

namespace {
void write_text(const fs::path& p, std::string_view s) {
  write_file(p, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
}
bool has_warning(const Config& c, std::string_view what) {
  for (const std::string& w : c.warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(OpenmwCfg, QuotedPaths) {
  EXPECT_EQ(unquote_cfg_path("\"C:\\Games\\Morrowind\\Data Files\""), "C:\\Games\\Morrowind\\Data Files");
  EXPECT_EQ(unquote_cfg_path("\"say &\"hi&\"\""), "say \"hi\"");
  EXPECT_EQ(unquote_cfg_path("\"Tom &&& Jerry\""), "Tom & Jerry");
  EXPECT_EQ(unquote_cfg_path("/plain/path with \"quotes\""), "/plain/path with \"quotes\"");
  std::string trailing;
  EXPECT_EQ(unquote_cfg_path("\"/a\" junk", &trailing), "/a");
  EXPECT_EQ(trailing, " junk");
  EXPECT_EQ(unquote_cfg_path("\"/unterminated", &trailing), "/unterminated");
  EXPECT_EQ(trailing, "");
}

TEST(OpenmwCfg, ReadsDataContentArchivesAndEncoding) {
  test::TempDir dir;
  write_text(dir / "openmw.cfg",
             "# a comment\r\n"
             "data=\"/games/Morrowind/Data Files\"\r\n"
             "  data = \"mods/Better &\"Bodies&\"\"\r\n"
             "data-local=\"?userdata?data\"\r\n"
             "data=/plain/path\r\n"
             "fallback-archive=Morrowind.bsa\n"
             "fallback-archive=Tribunal.bsa\n"
             "content=Morrowind.esm\n"
             "content=Tribunal.esm\n"
             "encoding=win1251\n"
             "fallback=Weather_Clear_Sky_Sunrise_Color,117,141,164\n"
             "no equals sign here\n");
  Config c = read_openmw_cfg(dir / "openmw.cfg");
  ASSERT_EQ(c.data_dirs.size(), 3u);
  EXPECT_EQ(c.data_dirs[0], fs::path("/games/Morrowind/Data Files"));
  EXPECT_EQ(c.data_dirs[1], dir.path() / "mods" / "Better \"Bodies\"");
  EXPECT_EQ(c.data_dirs[2], fs::path("/plain/path"));
  EXPECT_EQ(c.archives, (std::vector<std::string>{"Morrowind.bsa", "Tribunal.bsa"}));
  EXPECT_EQ(c.content, (std::vector<std::string>{"Morrowind.esm", "Tribunal.esm"}));
  EXPECT_EQ(c.encoding, CodePage::Win1251);
  EXPECT_TRUE(has_warning(c, "openmw.cfg line 4: data-local=\"?userdata?data\" uses the token ?userdata?")) << c.warnings[0];
  EXPECT_TRUE(has_warning(c, "line 12: 'no equals sign here' is not a key=value line"));
  EXPECT_EQ(c.warnings.size(), 2u);
}

TEST(OpenmwCfg, DataLocalComesLastAndReplaceClears) {
  Config c = parse_openmw_cfg("data-local=/local\ndata=/a\ncontent=x.esp\nreplace=content\ndata=/b\ncontent=y.esp\n",
                              "/cfg");
  EXPECT_EQ(c.data_dirs, (std::vector<fs::path>{"/a", "/b", "/local"}));
  EXPECT_EQ(c.content, (std::vector<std::string>{"y.esp"}));
}

TEST(OpenmwCfg, UnknownEncodingIsAWarning) {
  Config c = parse_openmw_cfg("encoding=klingon\n", "/cfg");
  EXPECT_FALSE(c.encoding);
  EXPECT_TRUE(has_warning(c, "unknown encoding 'klingon'"));
}

TEST(OpenmwCfg, MissingFileIsAnIoError) {
  test::TempDir dir;
  EXPECT_THROW(read_openmw_cfg(dir / "none.cfg"), IoError);
}

TEST(MorrowindIni, GameFilesArchivesAndDataFilesBesideIt) {
  test::TempDir dir;
  fs::create_directories(dir / "data files");  // any case
  write_text(dir / "data files" / "MORROWIND.BSA", "");
  write_text(dir / "Morrowind.ini",
             "[General]\r\nGameFile0=not this one\r\n"
             "[Game Files]\r\n"
             "GameFile1=Tribunal.esm\r\n"
             "GameFile0=Morrowind.esm\r\n"
             "GameFile2=Bloodmoon.esm\r\n"
             "; a comment\r\n"
             "[Archives]\r\n"
             "Archive 1=Bloodmoon.bsa\r\n"
             "Archive 0=Tribunal.bsa\r\n");
  Config c = read_morrowind_ini(dir / "Morrowind.ini");
  EXPECT_EQ(c.data_dirs, (std::vector<fs::path>{dir / "data files"}));
  EXPECT_EQ(c.content, (std::vector<std::string>{"Morrowind.esm", "Tribunal.esm", "Bloodmoon.esm"}));
  EXPECT_EQ(c.archives, (std::vector<std::string>{"Morrowind.bsa", "Tribunal.bsa", "Bloodmoon.bsa"}));
  EXPECT_TRUE(c.warnings.empty());
}

TEST(MorrowindIni, NoMorrowindBsaIsAWarning) {
  test::TempDir dir;
  write_text(dir / "Morrowind.ini", "[Game Files]\nGameFile0=Morrowind.esm\n");
  Config c = read_morrowind_ini(dir / "Morrowind.ini");
  EXPECT_EQ(c.data_dirs, (std::vector<fs::path>{dir / "Data Files"}));
  EXPECT_TRUE(c.archives.empty());
  EXPECT_TRUE(has_warning(c, "no Morrowind.bsa"));
}

TEST(ConfigAppend, LaterSourcesComeAfter) {
  Config a, b;
  a.data_dirs = {"/a"};
  a.content = {"a.esm"};
  b.data_dirs = {"/b"};
  b.content = {"b.esp"};
  b.encoding = CodePage::Win1250;
  a.append(b);
  EXPECT_EQ(a.data_dirs, (std::vector<fs::path>{"/a", "/b"}));
  EXPECT_EQ(a.content, (std::vector<std::string>{"a.esm", "b.esp"}));
  EXPECT_EQ(a.encoding, CodePage::Win1250);
}

}  // namespace lx::vfs
