#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include "core/error.h"
#include "core/test_support.h"
#include "trace/trace.h"

namespace lx::trace {
namespace {

TEST(Exr, WritesFloatRgbaThatReadsBack) {
  lx::test::TempDir dir;
  FloatImage img;
  img.width = 5;
  img.height = 3;
  for (int i = 0; i < 15; ++i) img.rgba.insert(img.rgba.end(), {i * 0.1f, 2.5f, -0.25f, 1.0f});
  std::string path = (dir / "out.exr").string();
  write_exr(path, img);

  Imf::InputFile in(path.c_str());
  Imath::Box2i dw = in.header().dataWindow();
  ASSERT_EQ(dw.max.x - dw.min.x + 1, 5);
  ASSERT_EQ(dw.max.y - dw.min.y + 1, 3);
  EXPECT_EQ(in.header().channels().findChannel("R")->type, Imf::FLOAT);
  std::vector<float> back(img.rgba.size());
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data() + c), 16, 16 * 5));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  EXPECT_EQ(back, img.rgba);
}

TEST(Exr, ErrorsNameTheFile) {
  FloatImage img;
  img.width = 1;
  img.height = 1;
  img.rgba = {0, 0, 0, 1};
  try {
    write_exr("/nonexistent-dir/x.exr", img);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(e.file(), "/nonexistent-dir/x.exr");
  }
  img.rgba.pop_back();
  EXPECT_THROW(write_exr("x.exr", img), Error);
}

}  // namespace
}  // namespace lx::trace
