// Shared helpers for the image tests (header-only, tests only).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "formats/image/image.h"
#include "formats/image/raster_reader.h"
#include "formats/image/squish_threads.h"

namespace lx::image::test {

// Every test binary that includes this runs libsquish on one thread: its
// OpenMP pool spin-waits between the many small calls the tests make, which
// on a shared 2-core machine costs far more than it saves.
inline const bool kSquishSingleThread = set_squish_threads(1);

inline std::vector<uint8_t> read_bytes(const std::filesystem::path& p) { return lx::read_file(p); }

inline Image load_png(const std::filesystem::path& p) {
  std::vector<uint8_t> b = read_bytes(p);
  return decode_png(b, p.string());
}

// Largest per-channel difference and how many channels differ. Sizes must
// match (checked with a failure, returning 256 when they do not).
struct Diff {
  int max = 0;
  size_t channels_differing = 0;
};

inline Diff compare(const Image& a, const Image& b) {
  Diff d;
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) return {256, 0};
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    int v = std::abs(int{a.pixels[i]} - int{b.pixels[i]});
    if (v) ++d.channels_differing;
    if (v > d.max) d.max = v;
  }
  return d;
}

// A smooth picture: gradients and a soft disc, with a soft alpha ramp.
inline Image smooth_image(uint32_t w, uint32_t h) {
  Image img(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = img.at(x, y);
      double fx = (x + 0.5) / w, fy = (y + 0.5) / h;
      double dx = fx - 0.5, dy = fy - 0.5, disc = std::max(0.0, 1.0 - 4.0 * (dx * dx + dy * dy));
      p[0] = static_cast<uint8_t>(255 * fx);
      p[1] = static_cast<uint8_t>(255 * fy);
      p[2] = static_cast<uint8_t>(255 * disc);
      p[3] = static_cast<uint8_t>(255 * (0.25 + 0.75 * fx * fy));
    }
  return img;
}

// PSNR over the given channels (0..3) in dB.
inline double psnr(const Image& a, const Image& b, int first_channel, int channels) {
  double se = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4)
    for (int c = first_channel; c < first_channel + channels; ++c, ++n) {
      double d = static_cast<double>(a.pixels[i + c]) - static_cast<double>(b.pixels[i + c]);
      se += d * d;
    }
  if (se == 0) return 99.0;
  double mse = se / n;
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace lx::image::test
