// Image comparison for golden-image tests. The gate is the one the Mesa and
// Filament image tests use: a pixel differs when any channel is off by more
// than `tolerance`, and the images match when at most `max_differing_share`
// of the pixels differ. The diff image makes a failure readable: matching
// pixels are the expected image dimmed to a third, differing ones are red,
// brighter the larger the error.
#pragma once

#include <cstddef>
#include <string>

#include "raster/image.h"

namespace lx::raster {

struct DiffOptions {
  int tolerance = 3;                  // per channel, 0..255
  double max_differing_share = 0.001; // of all pixels
  bool compare_alpha = false;         // frames are opaque; goldens may carry any alpha
};

struct DiffResult {
  bool same_size = false;
  size_t pixels = 0, differing = 0;
  double differing_share = 0.0;
  int max_delta = 0;           // largest channel difference seen
  double mean_delta = 0.0;     // mean of the per-pixel largest channel difference
  bool passed = false;
  Image diff;                  // empty when the sizes differ
  std::string summary() const; // one line for a test failure message
};

DiffResult diff_images(const Image& actual, const Image& expected, const DiffOptions& options = {});

}  // namespace lx::raster
