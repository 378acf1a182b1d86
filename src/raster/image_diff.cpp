#include "raster/image_diff.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace lx::raster {

std::string DiffResult::summary() const {
  char buf[256];
  if (!same_size) return "images differ in size";
  std::snprintf(buf, sizeof buf, "%s: %zu of %zu pixels differ (%.4f%%), largest channel difference %d, mean %.3f",
                passed ? "match" : "MISMATCH", differing, pixels, differing_share * 100.0, max_delta, mean_delta);
  return buf;
}

DiffResult diff_images(const Image& a, const Image& e, const DiffOptions& o) {
  DiffResult r;
  r.same_size = a.width == e.width && a.height == e.height && a.pixels.size() == e.pixels.size() &&
                a.pixels.size() == static_cast<size_t>(a.width) * a.height * 4;
  if (!r.same_size) return r;
  r.pixels = static_cast<size_t>(a.width) * a.height;
  r.diff = Image(a.width, a.height);
  int channels = o.compare_alpha ? 4 : 3;
  double sum = 0.0;
  for (size_t i = 0; i < r.pixels; ++i) {
    const uint8_t* pa = &a.pixels[i * 4];
    const uint8_t* pe = &e.pixels[i * 4];
    int worst = 0;
    for (int c = 0; c < channels; ++c) worst = std::max(worst, std::abs(int(pa[c]) - int(pe[c])));
    sum += worst;
    r.max_delta = std::max(r.max_delta, worst);
    uint8_t* pd = &r.diff.pixels[i * 4];
    if (worst > o.tolerance) {
      ++r.differing;
      pd[0] = static_cast<uint8_t>(std::min(255, 128 + worst));
      pd[1] = pd[2] = 0;
    } else {
      for (int c = 0; c < 3; ++c) pd[c] = static_cast<uint8_t>(pe[c] / 3);
    }
    pd[3] = 255;
  }
  r.differing_share = r.pixels ? static_cast<double>(r.differing) / static_cast<double>(r.pixels) : 0.0;
  r.mean_delta = r.pixels ? sum / static_cast<double>(r.pixels) : 0.0;
  r.passed = r.differing_share <= o.max_differing_share;
  return r;
}

}  // namespace lx::raster
