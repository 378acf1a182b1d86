// Test-only: golden-image comparison for rendered frames. A golden is a PNG
// beside the test data; on a mismatch the actual frame and the diff image
// are written to $LX_TEST_ARTIFACTS (or the system temp folder) so that CI
// can keep them. LX_UPDATE_GOLDENS=1 rewrites the goldens instead.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/mapped_file.h"
#include "formats/image/raster_reader.h"
#include "formats/image/raster_writer.h"
#include "raster/image.h"
#include "raster/image_diff.h"

namespace lx::raster::test {

inline image::Image to_codec_image(const Image& img) {
  image::Image out(img.width, img.height);
  out.pixels = img.pixels;
  return out;
}

inline void save_png(const Image& img, const std::filesystem::path& path) {
  lx::write_file(path, image::encode_png(to_codec_image(img)));
}

inline Image load_png(const std::filesystem::path& path) {
  auto file = lx::MappedFile::open(path);
  image::Image decoded = image::decode_png(file.bytes(), path.string());
  Image out(decoded.width, decoded.height);
  out.pixels = decoded.pixels;
  return out;
}

inline std::filesystem::path artifact_dir() {
  if (const char* d = std::getenv("LX_TEST_ARTIFACTS"); d && *d) return d;
  return std::filesystem::temp_directory_path();
}

// Passes when `actual` matches the golden PNG under `options`.
inline ::testing::AssertionResult matches_golden(const Image& actual, const std::filesystem::path& golden,
                                                 const DiffOptions& options = {}) {
  if (const char* u = std::getenv("LX_UPDATE_GOLDENS"); u && std::string(u) == "1") {
    save_png(actual, golden);
    return ::testing::AssertionSuccess() << "golden rewritten: " << golden;
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure() << "no golden " << golden << " (run with LX_UPDATE_GOLDENS=1 to make it)";
  DiffResult r = diff_images(actual, load_png(golden), options);
  if (r.passed) return ::testing::AssertionSuccess() << r.summary();
  std::filesystem::path stem = artifact_dir() / golden.stem();
  save_png(actual, stem.string() + ".actual.png");
  if (r.same_size) save_png(r.diff, stem.string() + ".diff.png");
  return ::testing::AssertionFailure() << golden.filename() << ": " << r.summary() << "; actual and diff written to "
                                       << stem.string() << ".{actual,diff}.png";
}

}  // namespace lx::raster::test
