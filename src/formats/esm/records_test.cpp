// LIGH, the placeable objects, LTEX, REGN, GMST, GLOB and the TES3 header:
// real records decoded to known values, and every typed record of every real
// plugin written back and read again.
#include <gtest/gtest.h>

#include "core/encoding.h"
#include "core/test_support.h"
#include "formats/esm/decode.h"
#include "formats/esm/esm_test_util.h"

namespace lx::esm {
namespace {

std::vector<uint8_t> saved(const auto& rec) {
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  rec.save(w);
  return buf;
}

bool same_bytes(const std::vector<uint8_t>& a, Bytes b) { return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin()); }

class RealAllTypes : public ::testing::Test {
 protected:
  void SetUp() override {
    auto root = lx::test::realdata();
    if (root.empty()) GTEST_SKIP() << "realdata folder absent (set LX_REALDATA); skipping";
    plugin_ = std::make_unique<Plugin>(Plugin::open(root / "esm/greatness7_tes3/all_types.esp"));
  }
  RecordView get(FourCC type, std::string_view id) {
    auto r = plugin_->find(type, id);
    if (!r) throw std::runtime_error("missing " + type.str() + " " + std::string(id));
    return *r;
  }
  std::unique_ptr<Plugin> plugin_;
};

TEST_F(RealAllTypes, Light) {
  RecordView r = get("LIGH", "test_light");
  Light l = plugin_->load<Light>(r);
  EXPECT_EQ(l.id, "test_light");
  EXPECT_EQ(l.model, "editormarker.nif");
  EXPECT_EQ(l.name, "test_name");
  EXPECT_EQ(l.icon, "default icon.dds");
  EXPECT_EQ(l.script, "test_script");
  EXPECT_EQ(l.sound, "test_sound");
  EXPECT_EQ(l.weight, 2.0f);
  EXPECT_EQ(l.value, 4);
  EXPECT_EQ(l.time, 3);
  EXPECT_EQ(l.radius, 16);
  EXPECT_EQ(l.color, 0x00070605u);
  EXPECT_EQ(l.rgb(), (std::array<uint8_t, 3>{5, 6, 7}));
  EXPECT_EQ(l.flags, 0x3Fu);
  EXPECT_TRUE(l.has(light_flags::kDynamic));
  EXPECT_TRUE(l.has(light_flags::kCanCarry));
  EXPECT_TRUE(l.has(light_flags::kNegative));
  EXPECT_TRUE(l.has(light_flags::kFlicker));
  EXPECT_TRUE(l.has(light_flags::kFire));
  EXPECT_TRUE(l.has(light_flags::kOffByDefault));
  EXPECT_FALSE(l.has(light_flags::kFlickerSlow));
  EXPECT_FALSE(l.has(light_flags::kPulse));
  EXPECT_FALSE(l.has(light_flags::kPulseSlow));
  EXPECT_EQ(l.record_flags, record_flags::kBlocked);
  // The CS field order, reproduced.
  EXPECT_TRUE(same_bytes(saved(l), r.raw()));
  EXPECT_EQ(plugin_->load<Light>(get("LIGH", "test_light_p")).record_flags,
            record_flags::kBlocked | record_flags::kPersistent);
}

TEST(EsmLight, BuiltLightWithEveryFlagRoundTrips) {
  Light l;
  l.id = "light_com_torch_01";
  l.model = "l\\light_com_torch_01.nif";
  l.name = "Torch";
  l.sound = "Fire";
  l.radius = 256;
  l.color = 0x0030A0FF;
  l.time = 600;
  for (uint32_t f = 1; f <= 0x100; f <<= 1) {
    l.flags = f;
    auto buf = saved(l);
    Light back = Light::load(parse_record(buf));
    ASSERT_EQ(back, l) << f;
    ASSERT_TRUE(back.has(f));
  }
  Light bare;  // no mesh: MODL absent
  bare.id = "light_no_mesh";
  auto buf = saved(bare);
  EXPECT_FALSE(parse_record(buf).find("MODL"));
  EXPECT_EQ(Light::load(parse_record(buf)), bare);
}

TEST_F(RealAllTypes, EveryPlaceableTypeGivesIdNameAndModel) {
  size_t objects = 0;
  for (FourCC type : Object::placeable_types()) {
    size_t of_type = 0;
    plugin_->for_each(type, [&](const RecordView& r) {
      SCOPED_TRACE(r.label());
      Object o = plugin_->load<Object>(r);
      EXPECT_EQ(o.type, type);
      EXPECT_EQ(o.id, r.id());
      EXPECT_FALSE(o.model.empty());
      EXPECT_EQ(o.model, r.find("MODL")->str());
      if (auto f = r.find("FNAM")) {
        EXPECT_EQ(o.name, f->str());
      }
      // Typed and back gives the same object (other fields kept as bytes).
      auto buf = saved(o);
      EXPECT_EQ(Object::load(parse_record(buf)), o);
      ++of_type;
    });
    EXPECT_GE(of_type, 1u) << type.str();
    objects += of_type;
  }
  EXPECT_EQ(objects, 40u);  // 2 of each type, 5 BODY, 1 CREA
  Object misc = plugin_->load<Object>(get("MISC", "test_misc"));
  ASSERT_NE(misc.find("MCDT"), nullptr);
  EXPECT_EQ(misc.find("MCDT")->data.size(), 12u);
  EXPECT_EQ(misc.icon, "default icon.dds");
  Object stat = plugin_->load<Object>(get("STAT", "test_static"));
  EXPECT_EQ(stat.model, plugin_->find("STAT", "test_static")->find("MODL")->str());
  EXPECT_TRUE(stat.other.empty());
  // A STAT in the CS order is reproduced byte for byte.
  EXPECT_TRUE(same_bytes(saved(stat), get("STAT", "test_static").raw()));
}

TEST_F(RealAllTypes, FindObjectAcrossTypes) {
  auto door = find_object(*plugin_, "TEST_DOOR");
  ASSERT_TRUE(door);
  EXPECT_EQ(door->type, FourCC("DOOR"));
  ASSERT_NE(door->find("SNAM"), nullptr);
  auto light = find_object(*plugin_, "test_light_p");
  ASSERT_TRUE(light);
  EXPECT_EQ(light->type, FourCC("LIGH"));
  EXPECT_EQ(light->model, "editormarker.nif");
  EXPECT_FALSE(find_object(*plugin_, "test_global_f"));  // a GLOB is no object
  EXPECT_THROW(Object::load(get("GLOB", "test_global_f")), FormatError);
}

TEST_F(RealAllTypes, LandTextureRegionSettingsGlobals) {
  RecordView lr = get("LTEX", "Tx_BC_mainroad_01.tga");
  LandTexture lt = plugin_->load<LandTexture>(lr);
  EXPECT_EQ(lt.index, 0u);
  EXPECT_EQ(lt.texture, "Tx_BC_mainroad_01.tga");
  EXPECT_TRUE(same_bytes(saved(lt), lr.raw()));

  RecordView rr = get("REGN", "test_region");
  Region g = plugin_->load<Region>(rr);
  EXPECT_EQ(g.name, "test_region");
  EXPECT_EQ(g.weather, (std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 0x37}));
  EXPECT_EQ(g.sleep_creature, "ex_ascadianisles_lev+0");
  EXPECT_EQ(g.map_color, 0x004D4D4Du);
  ASSERT_EQ(g.sounds.size(), 3u);
  EXPECT_EQ(g.sounds[0].sound, "cent steam fall");
  EXPECT_EQ(g.sounds[0].chance, 50);
  EXPECT_EQ(g.sounds[2].sound, "endrumble");
  EXPECT_TRUE(same_bytes(saved(g), rr.raw()));

  GameSetting f = plugin_->load<GameSetting>(get("GMST", "fAIFleeFleeMult"));
  EXPECT_EQ(std::get<float>(f.value), 1.0f);
  GameSetting i = plugin_->load<GameSetting>(get("GMST", "i1stPersonSneakDelta"));
  EXPECT_EQ(std::get<int32_t>(i.value), 2);
  RecordView sr = get("GMST", "sDefaultCellname");
  GameSetting s = plugin_->load<GameSetting>(sr);
  EXPECT_EQ(std::get<std::string>(s.value), "sDefaultCellname");
  EXPECT_TRUE(same_bytes(saved(s), sr.raw()));

  for (const char* id : {"test_global_f", "test_global_l", "test_global_s"}) {
    RecordView gr = get("GLOB", id);
    Global gl = plugin_->load<Global>(gr);
    EXPECT_EQ(gl.kind, id[12]);
    EXPECT_EQ(gl.value, 0.0f);
    EXPECT_TRUE(same_bytes(saved(gl), gr.raw()));
  }
}

TEST(EsmGameSetting, MisspelledValueFieldIsSkipped) {
  LX_REQUIRE_REALDATA(root);
  // Blank.esm's gmst02 holds INVT, not INTV: no value, no error.
  Plugin p = Plugin::open(root / "esm/ortham_testing_plugins/Blank.esm");
  GameSetting g = p.load<GameSetting>(*p.find("GMST", "gmst02"));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(g.value));
  EXPECT_EQ(std::get<int32_t>(p.load<GameSetting>(*p.find("GMST", "gmst03")).value), 3);
}

TEST(EsmRecords, BuiltRecordsRoundTrip) {
  GameSetting gs{0, "sEmpty", std::string(), false};
  EXPECT_EQ(GameSetting::load(parse_record(saved(gs))), gs);
  GameSetting none{0, "iNone", std::monostate{}, true};
  EXPECT_EQ(GameSetting::load(parse_record(saved(none))), none);
  Global gl{0, "PCRace", 'l', 7.0f, false};
  EXPECT_EQ(Global::load(parse_record(saved(gl))), gl);
  LandTexture lt{0, "rock_01", 3, "tx_rock_01.dds", false};
  EXPECT_EQ(LandTexture::load(parse_record(saved(lt))), lt);
  Region g;
  g.id = "Ascadian Isles Region";
  g.name = "Ascadian Isles";
  g.weather = {10, 20, 30, 40, 0, 0, 0, 0};  // pre-Bloodmoon: 8 chances
  g.sounds = {{"Bird 1", 10}, {"Bird 2", 20}};
  EXPECT_EQ(Region::load(parse_record(saved(g))), g);
  g.sounds.push_back({std::string(33, 'x'), 1});
  EXPECT_THROW(saved(g), RefusedError);
}

TEST(EsmHeader, LoadSaveAndCount) {
  Header h;
  h.version = kVersion12;
  h.file_type = file_type::kEsm;
  h.author = std::string(32, 'a');  // a full char[32], no NUL
  h.description = "A \x80 description";
  h.record_count = 5;
  h.masters = {{"Morrowind.esm", 79837557}, {"Tribunal.esm", 4565686}};
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  size_t count_at = 0;
  h.save(w, &count_at);
  EXPECT_EQ(count_at, 16u + 8 + 4 + 4 + 32 + 256);
  Header back = Header::load(parse_record(buf));
  EXPECT_EQ(back, h);
  EXPECT_EQ(file_type_name(back.file_type), "esm");
  EXPECT_EQ(file_type_name(32), "ess");
  EXPECT_EQ(file_type_name(7), "unknown");
  h.form = 1;
  buf.clear();
  h.save(w);
  EXPECT_EQ(Header::load(parse_record(buf)), h);
}

// Every record with a decoder in every real plugin: decoded, written,
// decoded again to the same value.
TEST(EsmRecords, EveryRealTypedRecordRoundTrips) {
  LX_REQUIRE_REALDATA(root);
  // How many to expect, from the independent reader's counts per type.
  nlohmann::json expected = test::expected_records(root);
  size_t want = 0;
  for (auto& [file, e] : expected.items()) {
    ++want;  // the header
    for (auto& [type, n] : e["record_types"].items()) {
      FourCC t;
      ASSERT_TRUE(FourCC::parse(type, t));
      if (has_decoder(t)) want += n.get<size_t>();
    }
  }
  size_t typed = 0;
  for (const auto& f : test::tes3_files(root)) {
    SCOPED_TRACE(f.string());
    Plugin p = Plugin::open(f);
    auto check = [&](const RecordView& r) {
      if (!has_decoder(r.type())) {
        EXPECT_FALSE(decode(r));
        return;
      }
      SCOPED_TRACE(r.label());
      std::optional<TypedRecord> a = with_file(p.name(), [&] { return decode(r); });
      ASSERT_TRUE(a);
      std::vector<uint8_t> buf;
      RecordWriter w(buf);
      save(*a, w);
      std::optional<TypedRecord> b = decode(parse_record(buf));
      ASSERT_TRUE(b);
      if (auto* c = std::get_if<Cell>(&*a)) {
        // save() writes NAM0 as the real number of temporaries.
        size_t temps = 0;
        for (const CellRef& ref : c->refs) temps += !ref.persistent;
        EXPECT_EQ(c->temporary_count.value_or(0), temps);
      }
      EXPECT_TRUE(*a == *b);
      ++typed;
    };
    check(p.header_record());
    for (const RecordView& r : p) check(r);
  }
  EXPECT_EQ(typed, want);
}

}  // namespace
}  // namespace lx::esm
