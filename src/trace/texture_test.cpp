#include "trace/texture_cache.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <iterator>
#include <limits>

#include "core/error.h"
#include "trace/surface.h"

namespace lx::trace {
namespace {

Texture::Level level(uint32_t w, uint32_t h, auto&& fn) {
  Texture::Level l{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * h * 4)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      glm::u8vec4 c = fn(x, y);
      for (int k = 0; k < 4; ++k) l.rgba[(static_cast<size_t>(y) * w + x) * 4 + k] = c[k];
    }
  return l;
}

TEST(Texture, MipChainAveragesDownToOnePixel) {
  auto chain = build_mip_chain(level(8, 4, [](uint32_t x, uint32_t) {
    return glm::u8vec4(x < 4 ? 0 : 200, 100, 50, 255);
  }));
  ASSERT_EQ(chain.size(), 4u);  // 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(chain[1].width, 4u);
  EXPECT_EQ(chain[1].height, 2u);
  EXPECT_EQ(chain[3].width, 1u);
  EXPECT_EQ(chain[3].rgba[0], 100);
  EXPECT_EQ(chain[3].rgba[1], 100);
}

TEST(Texture, FilteredTexelsAreTheirBytesOver255) {
  // Filtering works on 0..255 and scales once at the end; every byte value
  // must still come back as byte / 255 (to an ulp), with 0 and 255 exact,
  // through both filters.
  scene::TextureBinding b;
  b.mipmaps = false;
  for (int i = 0; i < 256; ++i) {
    Texture t;
    auto v = static_cast<uint8_t>(i);
    t.levels.push_back(level(1, 1, [&](uint32_t, uint32_t) { return glm::u8vec4(v, 255 - v, 0, 255); }));
    b.linear = true;
    glm::vec4 c = sample_texture(t, {0.3f, 0.7f}, 0, b);
    b.linear = false;
    glm::vec4 n = sample_texture(t, {0.3f, 0.7f}, 0, b);
    EXPECT_NEAR(c.r, i / 255.0f, 1.2e-7f) << i;
    EXPECT_NEAR(c.r, n.r, 1.2e-7f) << i;
    EXPECT_NEAR(c.g, (255 - i) / 255.0f, 1.2e-7f) << i;
    EXPECT_EQ(c.b, 0.0f);
    EXPECT_EQ(c.a, 1.0f);
  }
}

TEST(Texture, BilinearNearestWrapAndClamp) {
  Texture t;
  // 2x1: black, white.
  t.levels.push_back(level(2, 1, [](uint32_t x, uint32_t) { return glm::u8vec4(x ? 255 : 0, 0, 0, 255); }));
  scene::TextureBinding b;
  b.mipmaps = false;
  EXPECT_NEAR(sample_texture(t, {0.25f, 0.5f}, 0, b).r, 0.0f, 1e-6f);   // texel centre
  EXPECT_NEAR(sample_texture(t, {0.5f, 0.5f}, 0, b).r, 0.5f, 1e-6f);    // between
  EXPECT_NEAR(sample_texture(t, {0.0f, 0.5f}, 0, b).r, 0.5f, 1e-6f);    // wraps to the white texel
  b.wrap_s = false;
  EXPECT_NEAR(sample_texture(t, {0.0f, 0.5f}, 0, b).r, 0.0f, 1e-6f);    // clamps
  EXPECT_NEAR(sample_texture(t, {7.9f, 0.5f}, 0, b).r, 1.0f, 1e-6f);
  b.linear = false;
  EXPECT_EQ(sample_texture(t, {0.49f, 0.5f}, 0, b).r, 0.0f);
  EXPECT_EQ(sample_texture(t, {0.51f, 0.5f}, 0, b).r, 1.0f);
  b.wrap_s = true;
  EXPECT_EQ(sample_texture(t, {-0.2f, 0.5f}, 0, b).r, 1.0f);  // -0.2 wraps to 0.8
}

TEST(Texture, LevelOfDetailPicksAndBlendsLevels) {
  Texture t;
  t.levels.push_back(level(4, 4, [](uint32_t, uint32_t) { return glm::u8vec4(0, 0, 0, 255); }));
  t.levels.push_back(level(2, 2, [](uint32_t, uint32_t) { return glm::u8vec4(255, 0, 0, 255); }));
  t.levels.push_back(level(1, 1, [](uint32_t, uint32_t) { return glm::u8vec4(255, 255, 0, 255); }));
  scene::TextureBinding b;
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.3f}, -1.0f, b).r, 0.0f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.3f}, 0.5f, b).r, 0.5f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.3f}, 1.0f, b).r, 1.0f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.3f}, 1.25f, b).g, 0.25f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.3f}, 9.0f, b).g, 1.0f, 1e-6f);
  b.mipmaps = false;
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.3f}, 9.0f, b).r, 0.0f, 1e-6f);
}

// The random cases below: a 64-bit LCG (the same sequence everywhere) and
// textures of random texels with their mip chains.
struct Lcg {
  uint64_t state;
  uint32_t operator()() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<uint32_t>(state >> 33);
  }
};

Texture random_texture(uint32_t w, uint32_t h, Lcg& next) {
  Texture::Level top{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * h * 4)};
  for (uint8_t& v : top.rgba) v = static_cast<uint8_t>(next());
  Texture t;
  t.levels = build_mip_chain(std::move(top));
  return t;
}

// Trilinear lookups (both levels' coordinates and wraps computed together)
// against the two bilinear lookups they blend, each made on a texture of
// that one level: random texels, UVs far outside [0, 1), on the edges and
// on texel centres, every wrap mode, odd sizes and 1-texel levels.
TEST(Texture, TrilinearIsTheBlendOfItsTwoBilinearLookups) {
  Lcg next{7};
  for (auto [w, h] : {std::pair{8u, 8u}, {5u, 3u}, {1u, 4u}, {64u, 2u}}) {
    Texture t = random_texture(w, h, next);
    for (int k = 0; k < 4000; ++k) {
      scene::TextureBinding b;
      b.wrap_s = next() & 1;
      b.wrap_t = next() & 1;
      float u = static_cast<float>(static_cast<int>(next() % 4001) - 2000) / 512.0f;
      float v = static_cast<float>(static_cast<int>(next() % 4001) - 2000) / 512.0f;
      if (k % 7 == 0) u = static_cast<float>(next() % 9) / 8.0f;  // edges, centres of 4- and 8-texel rows
      float lod = static_cast<float>(next() % 1000) / 1000.0f * static_cast<float>(t.levels.size() - 1);
      auto l0 = static_cast<size_t>(lod);
      float f = lod - static_cast<float>(l0);
      if (l0 + 1 >= t.levels.size() || f <= 0.0f) continue;
      Texture a, c;
      a.levels = {t.levels[l0]};
      c.levels = {t.levels[l0 + 1]};
      glm::vec4 want = glm::mix(sample_texture(a, {u, v}, 0.0f, b), sample_texture(c, {u, v}, 0.0f, b), f);
      glm::vec4 got = sample_texture(t, {u, v}, lod, b);
      for (int i = 0; i < 4; ++i)
        ASSERT_NEAR(got[i], want[i], 2e-6f) << w << "x" << h << " uv " << u << "," << v << " lod " << lod << " wrap "
                                            << b.wrap_s << b.wrap_t;
    }
  }
}

// The eight-lane lookup gives sample_texture's floats exactly, lane by
// lane, whatever the mix of levels of detail in one call (negative, NaN,
// infinite, integer, past the last level) and UVs (huge, NaN), with every
// binding, on square, odd and 1-texel textures; short calls leave the
// lanes past n alone.
TEST(Texture, LanesGiveSampleTexturesFloats) {
  Lcg next{11};
  auto pick = [&](float a, float b) { return a + (b - a) * static_cast<float>(next() % 100000) / 100000.0f; };
  const float special[] = {0.0f, -1.0f, 1.0f, 2.0f, 3.0f, 100.0f, std::nanf(""), std::numeric_limits<float>::infinity(),
                           -std::numeric_limits<float>::infinity(), 1e30f, -1e-30f, 1.0f - 1e-7f};
  int compared = 0;
  for (auto [w, h] : {std::pair{16u, 16u}, {7u, 5u}, {1u, 1u}, {256u, 4u}, {3u, 64u}}) {
    const Texture t = random_texture(w, h, next);
    for (int call = 0; call < 600; ++call) {
      scene::TextureBinding b;
      b.wrap_s = next() & 1;
      b.wrap_t = next() & 1;
      b.mipmaps = next() % 4 != 0;
      b.linear = next() % 8 != 0;
      const int n = 1 + static_cast<int>(next() % 19);
      std::vector<glm::vec2> uv(n);
      std::vector<float> lod(n);
      for (int k = 0; k < n; ++k) {
        uv[k] = {pick(-3.0f, 3.0f), pick(-3.0f, 3.0f)};
        if (next() % 10 == 0) uv[k].x = special[next() % std::size(special)];
        if (next() % 10 == 0) uv[k].y = static_cast<float>(next() % 17) / 16.0f;
        lod[k] = next() % 4 == 0 ? special[next() % std::size(special)] : pick(-1.0f, 10.0f);
      }
      std::vector<glm::vec4> got(n + 1, glm::vec4(-7.0f));
      sample_texture_lanes(t, b, uv.data(), lod.data(), n, got.data());
      for (int k = 0; k < n; ++k) {
        glm::vec4 want = sample_texture(t, uv[k], lod[k], b);
        for (int i = 0; i < 4; ++i)
          ASSERT_EQ(std::bit_cast<uint32_t>(got[k][i]), std::bit_cast<uint32_t>(want[i]))
              << w << "x" << h << " uv " << uv[k].x << "," << uv[k].y << " lod " << lod[k] << " lane " << k << " of "
              << n << " wrap " << b.wrap_s << b.wrap_t << " mip " << b.mipmaps << " linear " << b.linear;
        ++compared;
      }
      EXPECT_EQ(got[n], glm::vec4(-7.0f));
    }
  }
  EXPECT_GT(compared, 25000);
}

TEST(Texture, LodFollowsTexelsPerFootprint) {
  // A 1x1 unit quad carrying a 256x256 texture: 256 texels per unit.
  scene::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  m.uvs = {{{0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0, 1}, {0, 0}}};
  m.indices = {0, 1, 2, 3, 4, 5, 0, 1, 6};  // the second is twice as wide, the third has no area
  MeshInfo info{&m, 1, false, false, {}};
  fill_uv_lod(info);
  Texture t;
  t.levels.push_back({256, 256, std::vector<uint8_t>(256 * 256 * 4)});
  MaterialInfo mat;
  mat.textures[0] = &t;
  mat.texel_lod[0] = 8.0f;  // 0.5 log2(256 x 256), as TraceScene sets it
  const auto base = scene::TextureSlot::Base;
  TrianglePoint tri = triangle_point(info, 0, 0.2f, 0.2f);
  EXPECT_NEAR(texture_lod(tri, lod_log2(1.0f / 256.0f), mat, base), 0.0f, 1e-4f);
  EXPECT_NEAR(texture_lod(tri, lod_log2(4.0f / 256.0f), mat, base), 2.0f, 1e-4f);
  // A placement scaled by 2 (area by 4: lod_scale -1, added to lod_base) halves texel density.
  EXPECT_NEAR(texture_lod(tri, lod_log2(4.0f / 256.0f) - 1.0f, mat, base), 1.0f, 1e-4f);
  // Stretched to twice the width: half the texels per unit of area, lod - 0.5.
  EXPECT_NEAR(texture_lod(triangle_point(info, 1, 0.2f, 0.2f), lod_log2(4.0f / 256.0f), mat, base), 1.5f, 1e-4f);
  EXPECT_TRUE(std::isnan(texture_lod(triangle_point(info, 2, 0.2f, 0.2f), lod_log2(4.0f / 256.0f), mat, base)));
}

TEST(Texture, LodLog2IsCloseToLog2) {
  for (float x : {1.0f, 1.5f, 2.0f, 3.0f, 1e-30f, 1e30f, 0.7f, 123.456f, 1.0f - 1e-7f, 65536.0f})
    EXPECT_NEAR(lod_log2(x), std::log2(x), 2e-5f) << x;
  for (int i = 0; i < 10000; ++i) {
    float x = std::ldexp(1.0f + static_cast<float>(i) / 10000.0f, i % 40 - 20);
    ASSERT_NEAR(lod_log2(x), std::log2(x), 2e-5f) << x;
  }
  EXPECT_EQ(lod_log2(0.0f), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(lod_log2(std::numeric_limits<float>::infinity()), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(lod_log2(-1.0f)));
  EXPECT_TRUE(std::isnan(lod_log2(std::nanf(""))));
}

TEST(Texture, DecoderOutputIsChecked) {
  scene::TextureData d;
  EXPECT_THROW(make_texture(d, "empty"), Error);
  d.levels.push_back({4, 4, std::vector<uint8_t>(63)});
  try {
    make_texture(d, "short.dds");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("short.dds"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("64"), std::string::npos);
  }
  d.levels[0].bytes.resize(64);
  d.levels.push_back({3, 2, std::vector<uint8_t>(24)});  // should be 2x2
  EXPECT_THROW(make_texture(d, "bad chain"), Error);
  d.levels[1] = {2, 2, std::vector<uint8_t>(16)};
  Texture t = make_texture(d, "ok");
  EXPECT_EQ(t.levels.size(), 2u);  // a supplied chain is used as it is
  d.format = scene::PixelFormat::BC1;
  EXPECT_THROW(make_texture(d, "compressed"), Error);
  scene::TextureData one;
  one.levels.push_back({4, 2, std::vector<uint8_t>(32, 9)});
  EXPECT_EQ(make_texture(one, "one").levels.size(), 3u);  // 4x2 2x1 1x1 generated
}

}  // namespace
}  // namespace lx::trace
