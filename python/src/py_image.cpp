// decode_image and image_info: DDS, TGA, BMP and PNG through
// image::load_image, the reader the CLI and the renderers use.
#include "core/error.h"
#include "core/mapped_file.h"
#include "formats/image/image_file.h"
#include "py_common.h"

namespace lx::python {

namespace {

struct Source {
  std::vector<uint8_t> bytes;
  std::string name;
};

// A path (str or os.PathLike) or a bytes-like object, as Nif.open takes.
Source read_source(const py::object& source, const std::optional<std::string>& name) {
  if (is_buffer(source)) return {buffer_bytes(source), name.value_or("<bytes>")};
  auto path = source.cast<std::filesystem::path>();
  return {read_file(path), name.value_or(path.string())};
}

image::LoadedImage load(const Source& s) {
  // Decoding a large DXT chain takes a while; nothing here touches Python.
  py::gil_scoped_release unlocked;
  return image::load_image(s.bytes, s.name);
}

}  // namespace

void bind_image(py::module_& m) {
  m.def(
      "decode_image",
      [](const py::object& source, size_t mip, const std::optional<std::string>& name) {
        Source s = read_source(source, name);
        image::LoadedImage img = load(s);
        if (mip >= img.chain.size())
          throw py::index_error("mip level " + std::to_string(mip) + " of " + std::to_string(img.chain.size()));
        const image::Image& level = img.chain.levels[mip];
        py::array_t<uint8_t> a({size_t{level.height}, size_t{level.width}, size_t{4}});
        std::memcpy(a.mutable_data(), level.pixels.data(), level.pixels.size());
        return a;
      },
      py::arg("source"), py::arg("mip") = 0, py::arg("name") = py::none(),
      "Decodes a texture (DDS: DXT1/3/5 and uncompressed; TGA; BMP; PNG), from bytes or a path, to an HxWx4 "
      "uint8 RGBA array, top row first. `mip` picks a DDS mip level. Raises FormatError for bad bytes.");

  m.def(
      "image_info",
      [](const py::object& source, const std::optional<std::string>& name) {
        Source s = read_source(source, name);
        image::LoadedImage img = load(s);
        py::dict d;
        d["format"] = image::image_format_name(img.format);
        d["pixel_format"] = img.pixel_format;
        d["width"] = img.chain.top().width;
        d["height"] = img.chain.top().height;
        d["mip_levels"] = img.chain.size();
        d["warnings"] = img.warnings;
        return d;
      },
      py::arg("source"), py::arg("name") = py::none(),
      "What a texture is: format ('dds', 'tga', ...), pixel_format as stored ('DXT1', 'BGRA8', 'RGB8'...), "
      "width, height, mip_levels and reader warnings");
}

}  // namespace lx::python
