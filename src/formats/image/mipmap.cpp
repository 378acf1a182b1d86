#include "formats/image/mipmap.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lx::image {
namespace {

double to_linear_exact(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

struct Tables {
  float to_linear[256];
  // midpoint[v]: the linear value halfway (in sRGB) between codes v and v+1;
  // a linear value rounds to the number of midpoints at or below it.
  float midpoint[255];
  Tables() {
    for (int v = 0; v < 256; ++v) to_linear[v] = static_cast<float>(to_linear_exact(v / 255.0));
    for (int v = 0; v < 255; ++v) midpoint[v] = static_cast<float>(to_linear_exact((v + 0.5) / 255.0));
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

// RGB in linear light, alpha as stored (0..1), 4 floats per texel.
struct Linear {
  uint32_t width = 0, height = 0;
  std::vector<float> px;
};

Linear to_linear(const Image& img) {
  const Tables& t = tables();
  Linear l{img.width, img.height, std::vector<float>(img.pixels.size())};
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    l.px[i] = t.to_linear[img.pixels[i]];
    l.px[i + 1] = t.to_linear[img.pixels[i + 1]];
    l.px[i + 2] = t.to_linear[img.pixels[i + 2]];
    l.px[i + 3] = img.pixels[i + 3] / 255.0f;
  }
  return l;
}

Image to_bytes(const Linear& l) {
  Image img(l.width, l.height);
  for (size_t i = 0; i < l.px.size(); i += 4) {
    img.pixels[i] = linear_to_srgb(l.px[i]);
    img.pixels[i + 1] = linear_to_srgb(l.px[i + 1]);
    img.pixels[i + 2] = linear_to_srgb(l.px[i + 2]);
    img.pixels[i + 3] = static_cast<uint8_t>(std::clamp(std::lround(l.px[i + 3] * 255.0f), 0L, 255L));
  }
  return img;
}

struct Tap {
  uint32_t src;
  float weight;
};

// For each destination index, the source indices it covers and how much of
// each: the box [i * s/d, (i + 1) * s/d) intersected with [j, j + 1).
std::vector<std::vector<Tap>> footprints(uint32_t s, uint32_t d) {
  std::vector<std::vector<Tap>> out(d);
  const double f = static_cast<double>(s) / d;
  for (uint32_t i = 0; i < d; ++i) {
    double lo = i * f, hi = (i + 1) * f;
    for (uint32_t j = static_cast<uint32_t>(lo); j < s && j < hi; ++j) {
      double w = std::min<double>(j + 1, hi) - std::max<double>(j, lo);
      if (w > 1e-9) out[i].push_back({j, static_cast<float>(w / f)});
    }
  }
  return out;
}

Linear half(const Linear& src) {
  const uint32_t dw = std::max(1u, src.width / 2), dh = std::max(1u, src.height / 2);
  const auto fx = footprints(src.width, dw), fy = footprints(src.height, dh);
  // Rows first (src.height rows of dw texels), then columns.
  std::vector<float> tmp(static_cast<size_t>(dw) * src.height * 4, 0.0f);
  for (uint32_t y = 0; y < src.height; ++y) {
    const float* s = &src.px[static_cast<size_t>(y) * src.width * 4];
    float* t = &tmp[static_cast<size_t>(y) * dw * 4];
    for (uint32_t x = 0; x < dw; ++x)
      for (const Tap& tap : fx[x])
        for (int c = 0; c < 4; ++c) t[x * 4 + c] += tap.weight * s[tap.src * 4 + c];
  }
  Linear dst{dw, dh, std::vector<float>(static_cast<size_t>(dw) * dh * 4, 0.0f)};
  for (uint32_t y = 0; y < dh; ++y) {
    float* d = &dst.px[static_cast<size_t>(y) * dw * 4];
    for (const Tap& tap : fy[y]) {
      const float* t = &tmp[static_cast<size_t>(tap.src) * dw * 4];
      for (size_t i = 0; i < static_cast<size_t>(dw) * 4; ++i) d[i] += tap.weight * t[i];
    }
  }
  return dst;
}

}  // namespace

float srgb_to_linear(uint8_t v) { return tables().to_linear[v]; }

uint8_t linear_to_srgb(float linear) {
  const float* m = tables().midpoint;
  return static_cast<uint8_t>(std::upper_bound(m, m + 255, linear) - m);
}

Image downsample(const Image& src) { return to_bytes(half(to_linear(src))); }

MipChain generate_mips(const Image& top, uint32_t max_levels) {
  uint32_t n = full_chain_length(top.width, top.height);
  if (max_levels != 0 && max_levels < n) n = max_levels;
  MipChain chain;
  chain.levels.push_back(top);
  if (n <= 1) return chain;
  Linear l = to_linear(top);
  for (uint32_t i = 1; i < n; ++i) {
    l = half(l);
    chain.levels.push_back(to_bytes(l));
  }
  return chain;
}

}  // namespace lx::image
