#include <exception>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include "core/error.h"
#include "trace/trace.h"

namespace lx::trace {

void write_exr(const std::string& path, const FloatImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4)
    throw Error("write_exr: image of " + std::to_string(image.width) + "x" + std::to_string(image.height) + " holds " +
                std::to_string(image.rgba.size()) + " floats");
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    const char* names[4] = {"R", "G", "B", "A"};
    for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer fb;
    const size_t xs = 4 * sizeof(float), ys = xs * static_cast<size_t>(image.width);
    // OpenEXR wants non-const base pointers but only reads through them.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.rgba.data()));
    for (int c = 0; c < 4; ++c) fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(image.height);
  } catch (const std::exception& e) {
    IoError err(std::string("cannot write EXR: ") + e.what());
    err.set_file(path);
    throw err;
  }
}

}  // namespace lx::trace
