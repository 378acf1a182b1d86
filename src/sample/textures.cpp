#include "sample/textures.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <numbers>
#include <thread>

#include "formats/image/dds_writer.h"
#include "formats/image/squish_threads.h"
#include "sample/noise.h"

namespace lx::sample {

namespace {

struct Rgb {
  float r, g, b;
};
Rgb operator*(Rgb c, float k) { return {c.r * k, c.g * k, c.b * k}; }
Rgb mix(Rgb a, Rgb b, float t) { return {lerp(a.r, b.r, t), lerp(a.g, b.g, t), lerp(a.b, b.b, t)}; }

uint8_t to_byte(float v) { return static_cast<uint8_t>(std::lround(clamp01(v) * 255.0f)); }

void put(image::Image& img, uint32_t x, uint32_t y, Rgb c, float alpha = 1) {
  uint8_t* p = img.at(x, y);
  p[0] = to_byte(c.r);
  p[1] = to_byte(c.g);
  p[2] = to_byte(c.b);
  p[3] = to_byte(alpha);
}

// Calls fn(x, y) -> Rgb for every texel of an opaque w x h image.
template <class Fn>
image::Image paint(uint32_t w, uint32_t h, Fn&& fn) {
  image::Image img(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) put(img, x, y, fn(static_cast<float>(x), static_cast<float>(y)));
  return img;
}

constexpr float kTau = 2 * std::numbers::pi_v<float>;

// Coursed ashlar: four courses of two blocks, every other course offset by
// half a block, with recessed mortar.
image::Image paint_stone() {
  return paint(128, 128, [](float x, float y) {
    int course = static_cast<int>(y) / 32;
    float sx = x + (course % 2 ? 32.0f : 0.0f);
    int block = static_cast<int>(sx) / 64 % 2;
    float bx = std::fmod(sx, 64.0f), by = std::fmod(y, 32.0f);
    float edge = std::min({bx, 63 - bx, by, 31 - by});
    float tone = 0.42f + 0.16f * hash01(block, course, 0, 11);
    float grain = fbm(x / 16, y / 16, 12, 4, 8);
    Rgb c = Rgb{1.0f, 0.97f, 0.92f} * (tone + 0.14f * (grain - 0.5f));
    if (edge < 2) return Rgb{0.25f, 0.24f, 0.22f} * (0.8f + 0.4f * grain);
    if (edge < 5) c = c * (0.8f + 0.04f * edge);  // a bevel: darker towards the joint
    return c;
  });
}

image::Image paint_plaster() {
  return paint(128, 128, [](float x, float y) {
    float n = fbm(x / 32, y / 32, 21, 4, 4);
    float speck = hash01(static_cast<int>(x), static_cast<int>(y), 0, 22) > 0.97f ? 0.88f : 1.0f;
    return Rgb{0.82f, 0.77f, 0.68f} * ((0.86f + 0.22f * n) * speck);
  });
}

// Four planks running along u, each with its own tone and grain phase.
image::Image paint_wood() {
  return paint(128, 128, [](float x, float y) {
    int plank = static_cast<int>(y) / 32;
    float py = std::fmod(y, 32.0f);
    float warp = 5 * fbm(x / 32, y / 8, 31, 3, 4);
    float rings = 0.5f + 0.5f * std::sin((py + warp) * 0.9f + static_cast<float>(plank) * 1.7f);
    float tone = 0.85f + 0.3f * hash01(plank, 0, 0, 32);
    Rgb c = mix(Rgb{0.40f, 0.26f, 0.14f}, Rgb{0.55f, 0.38f, 0.22f}, rings) * tone;
    if (py < 1 || py >= 31) c = c * 0.45f;  // the seam between planks, half on each
    return c;
  });
}

image::Image paint_metal() {
  return paint(64, 64, [](float x, float y) {
    float n = fbm(x / 8, y / 8, 41, 3, 8);
    float scratch = value_noise(x, y / 16, 42, 64, 4);
    Rgb c = Rgb{0.46f, 0.48f, 0.52f} * (0.78f + 0.3f * n + (scratch > 0.85f ? 0.15f : 0.0f));
    float rust = smoothstep(0.7f, 0.8f, fbm(x / 16, y / 16, 43, 3, 4));
    return mix(c, Rgb{0.45f, 0.25f, 0.12f}, rust * 0.5f);
  });
}

// 2 x 2 slabs in a checker of two tones, with grout.
image::Image paint_floor() {
  return paint(256, 256, [](float x, float y) {
    int tx = static_cast<int>(x) / 128, ty = static_cast<int>(y) / 128;
    float bx = std::fmod(x, 128.0f), by = std::fmod(y, 128.0f);
    float edge = std::min({bx, 127 - bx, by, 127 - by});
    float n = fbm(x / 32, y / 32, 51, 4, 8);
    Rgb light{0.62f, 0.58f, 0.52f}, dark{0.36f, 0.33f, 0.30f};
    Rgb c = ((tx + ty) % 2 ? dark : light) * (0.85f + 0.3f * n);
    if (edge < 3) return Rgb{0.18f, 0.17f, 0.16f};
    if (edge > 12 && edge < 15) c = c * 0.85f;  // an inlaid border line
    return c;
  });
}

image::Image paint_marble() {
  return paint(128, 128, [](float x, float y) {
    float turb = fbm(x / 32, y / 32, 61, 5, 4);
    float vein = std::abs(std::sin(kTau * 2 * (x + y) / 128 + 6 * turb));
    Rgb c = Rgb{0.92f, 0.91f, 0.88f} * (0.9f + 0.1f * turb);
    return mix(Rgb{0.45f, 0.44f, 0.46f}, c, smoothstep(0.0f, 0.25f, vein));
  });
}

// Tip (v = 0, the top) red, base white-yellow, brighter along the middle.
image::Image paint_flame() {
  return paint(64, 64, [](float x, float y) {
    float v = y / 63, u = std::abs(x - 31.5f) / 32;
    Rgb c = mix(Rgb{0.9f, 0.25f, 0.05f}, Rgb{1.0f, 0.95f, 0.7f}, v);
    return c * (1.0f - 0.5f * u * u);
  });
}

image::Image paint_flame_glow() {
  return paint(64, 64, [](float x, float y) {
    float dx = (x - 31.5f) / 32, dy = (y - 31.5f) / 32;
    float g = clamp01(1 - std::sqrt(dx * dx + dy * dy));
    return Rgb{1.0f, 0.78f, 0.42f} * (g * g);
  });
}

// A rug: a patterned body and, in the top and bottom 16 rows, a fringe of
// threads that are either fully there (alpha 255) or not (alpha 0), for an
// alpha test at 128.
image::Image paint_rug() {
  image::Image img(128, 256);
  constexpr int kFringe = 16;
  for (uint32_t y = 0; y < 256; ++y) {
    for (uint32_t x = 0; x < 128; ++x) {
      int iy = static_cast<int>(y), ix = static_cast<int>(x);
      int from_body = iy < kFringe ? kFringe - iy : (iy >= 256 - kFringe ? iy - (255 - kFringe) : 0);
      if (from_body > 0) {
        int thread = ix / 4;
        int length = 9 + static_cast<int>(hash3(thread, iy < kFringe, 0, 71) % 8);  // 9..16 rows
        bool on = ix % 4 < 2 && from_body <= length;
        put(img, x, y, Rgb{0.86f, 0.80f, 0.64f} * (0.9f + 0.1f * hash01(ix, iy, 0, 72)), on ? 1.0f : 0.0f);
        continue;
      }
      float bx = static_cast<float>(ix), by = static_cast<float>(iy - kFringe);  // body: 128 x 224
      float edge = std::min({bx, 127 - bx, by, 223 - by});
      float wool = 0.88f + 0.12f * fbm(bx / 4, by / 4, 73, 2, 0);
      Rgb c{0.50f, 0.08f, 0.07f};
      if (edge < 10) {
        c = Rgb{0.18f, 0.07f, 0.10f};
      } else {
        // Diamonds on the field, gold outlines, blue centres.
        float dx = std::abs(std::fmod(bx, 32.0f) - 16), dy = std::abs(std::fmod(by, 32.0f) - 16);
        float d = dx + dy;
        if (d > 11 && d < 14) c = Rgb{0.80f, 0.62f, 0.20f};
        else if (d < 6) c = Rgb{0.12f, 0.20f, 0.45f};
      }
      put(img, x, y, c * wool);
    }
  }
  return img;
}

// A swallow-tailed banner whose edges fade smoothly to transparent.
image::Image paint_banner() {
  image::Image img(64, 128);
  for (uint32_t y = 0; y < 128; ++y) {
    for (uint32_t x = 0; x < 64; ++x) {
      float fx = static_cast<float>(x) + 0.5f, fy = static_cast<float>(y) + 0.5f;
      float bottom = 128 - 26 * (1 - std::abs(fx - 32) / 32);  // the notch: higher in the middle
      float to_edge = std::min({fx, 64 - fx, bottom - fy});
      float alpha = smoothstep(0.0f, 5.0f, to_edge) * 0.95f;
      Rgb c = Rgb{0.10f, 0.16f, 0.42f} * (0.9f + 0.1f * fbm(fx / 8, fy / 8, 81, 2, 8));
      float ex = fx - 32, ey = fy - 48;
      float r = std::sqrt(ex * ex + ey * ey);
      if ((r > 12 && r < 16) || r < 5 || to_edge < 6) c = Rgb{0.85f, 0.66f, 0.22f};
      put(img, x, y, c, alpha);
    }
  }
  return img;
}

image::Image paint_leaves() {
  return paint(128, 128, [](float x, float y) {
    // Overlapping leaf blobs: each 16-texel cell holds one, of its own shade.
    float best = 0, shade = 0.5f;
    int cx = static_cast<int>(x) / 16, cy = static_cast<int>(y) / 16;
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        int gx = (cx + ox + 8) % 8, gy = (cy + oy + 8) % 8;
        float px = static_cast<float>((cx + ox) * 16) + 16 * hash01(gx, gy, 0, 91);
        float py = static_cast<float>((cy + oy) * 16) + 16 * hash01(gx, gy, 1, 91);
        float dx = (x - px) / 11, dy = (y - py) / 7;
        float w = 1 - (dx * dx + dy * dy);
        if (w > best) {
          best = w;
          shade = hash01(gx, gy, 2, 91);
        }
      }
    Rgb c = mix(Rgb{0.10f, 0.22f, 0.06f}, Rgb{0.30f, 0.50f, 0.14f}, shade);
    return c * (0.55f + 0.45f * clamp01(best * 2));
  });
}

image::Image paint_grass() {
  return paint(128, 128, [](float x, float y) {
    float n = fbm(x / 32, y / 32, 101, 4, 4);
    float blades = value_noise(x / 2, y / 8, 102, 64, 16);
    Rgb c = mix(Rgb{0.22f, 0.34f, 0.12f}, Rgb{0.40f, 0.52f, 0.20f}, n);
    return c * (0.85f + 0.25f * blades);
  });
}

image::Image paint_dirt() {
  return paint(128, 128, [](float x, float y) {
    float n = fbm(x / 16, y / 16, 111, 4, 8);
    float pebble = hash01(static_cast<int>(x) / 4, static_cast<int>(y) / 4, 0, 112) > 0.96f ? 1.25f : 1.0f;
    return Rgb{0.40f, 0.30f, 0.20f} * ((0.75f + 0.45f * n) * pebble);
  });
}

image::Image paint_rock() {
  return paint(128, 128, [](float x, float y) {
    float n = fbm(x / 32, y / 32, 121, 5, 4);
    float ridge = 1 - std::abs(2 * fbm(x / 16, y / 16, 122, 3, 8) - 1);
    Rgb c = Rgb{0.50f, 0.48f, 0.45f} * (0.7f + 0.5f * n);
    return ridge > 0.93f ? c * 0.55f : c;  // cracks along the ridges
  });
}

image::Image paint_sand() {
  return paint(128, 128, [](float x, float y) {
    float n = fbm(x / 16, y / 16, 131, 3, 8);
    float ripple = 0.5f + 0.5f * std::sin(kTau * 4 * y / 128 + 3 * fbm(x / 32, y / 32, 132, 2, 4));
    float grain = hash01(static_cast<int>(x), static_cast<int>(y), 0, 133);
    return Rgb{0.80f, 0.72f, 0.52f} * (0.85f + 0.1f * n + 0.06f * ripple + 0.05f * grain);
  });
}

}  // namespace

std::string_view texture_stem(Tex t) {
  switch (t) {
    case Tex::Stone: return "stone";
    case Tex::Plaster: return "plaster";
    case Tex::Wood: return "wood";
    case Tex::Metal: return "metal";
    case Tex::Floor: return "floor_tiles";
    case Tex::Marble: return "marble";
    case Tex::Flame: return "flame";
    case Tex::FlameGlow: return "flame_glow";
    case Tex::Rug: return "rug";
    case Tex::Banner: return "banner";
    case Tex::Leaves: return "leaves";
    case Tex::Grass: return "grass";
    case Tex::Dirt: return "dirt";
    case Tex::Rock: return "rock";
    case Tex::Sand: return "sand";
    case Tex::kCount: break;
  }
  return "unknown";
}

std::string texture_archive_path(Tex t) { return "textures\\lx\\" + std::string(texture_stem(t)) + ".dds"; }
std::string texture_ref(Tex t) { return "lx\\" + std::string(texture_stem(t)) + ".tga"; }
bool texture_has_alpha(Tex t) { return t == Tex::Rug || t == Tex::Banner; }

image::Image paint_texture(Tex t) {
  switch (t) {
    case Tex::Stone: return paint_stone();
    case Tex::Plaster: return paint_plaster();
    case Tex::Wood: return paint_wood();
    case Tex::Metal: return paint_metal();
    case Tex::Floor: return paint_floor();
    case Tex::Marble: return paint_marble();
    case Tex::Flame: return paint_flame();
    case Tex::FlameGlow: return paint_flame_glow();
    case Tex::Rug: return paint_rug();
    case Tex::Banner: return paint_banner();
    case Tex::Leaves: return paint_leaves();
    case Tex::Grass: return paint_grass();
    case Tex::Dirt: return paint_dirt();
    case Tex::Rock: return paint_rock();
    case Tex::Sand: return paint_sand();
    case Tex::kCount: break;
  }
  return image::Image(1, 1);
}

std::vector<TextureFile> make_textures() {
  std::vector<TextureFile> out(kTextureCount);
  // Each texture on one of a few worker threads of our own, with squish's
  // OpenMP pool set to one thread there: on a small shared machine its
  // spinning pool costs more than it gains, and the setting stays in these
  // threads instead of changing the caller's. Range fit: ten times faster
  // than cluster fit, and good enough for noise.
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(kTextureCount);
  auto work = [&] {
    image::set_squish_threads(1);
    for (size_t i = next++; i < kTextureCount; i = next++) try {
      Tex t = static_cast<Tex>(i);
      image::DdsWriteOptions opt;
      opt.format = texture_has_alpha(t) ? image::DdsWriteFormat::Dxt5 : image::DdsWriteFormat::Dxt1;
      opt.quality = image::DxtQuality::Fast;
      out[i] = {t, texture_archive_path(t), image::write_dds(paint_texture(t), opt, true)};
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  size_t threads = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 4);
  std::vector<std::thread> pool;
  for (size_t k = 0; k < threads; ++k) pool.emplace_back(work);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace lx::sample
