// What every binding file shares: the pybind11 headers, the bind_* entry
// points that py_module.cpp calls in turn, and the conversions from lxengine's
// plain data (code-page strings, float32 fields, vertex vectors) to Python.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/byte_reader.h"
#include "core/encoding.h"

namespace py = pybind11;

namespace lx::python {

void bind_errors(py::module_& m);
void bind_esm(py::module_& m);
void bind_bsa(py::module_& m);
void bind_nif(py::module_& m);
void bind_image(py::module_& m);
void bind_vfs(py::module_& m);
void bind_world(py::module_& m);
void bind_render(py::module_& m);

// "win1252" and its spellings; None means win1252. Raises ValueError for
// other names (before any file is touched).
CodePage code_page(const std::optional<std::string>& name);

// Code-page bytes as a Python str (UTF-8 inside); ASCII, nearly every string
// in game data, skips the table walk.
py::str text(std::string_view bytes, CodePage cp);

// A float32 field as the shortest decimal that reads back as it (1.3, not
// 1.2999999523), which is also what `lx ... --json` prints; NaN and inf stay
// as they are.
py::float_ num(float f);

// The bytes of any buffer-protocol object (bytes, bytearray, memoryview,
// a NumPy array), copied: the C++ side then owns what it parses.
std::vector<uint8_t> buffer_bytes(const py::handle& obj);
// True for objects buffer_bytes takes; str and os.PathLike are not buffers.
bool is_buffer(const py::handle& obj);

inline py::bytes as_bytes(Bytes b) { return py::bytes(reinterpret_cast<const char*>(b.data()), b.size()); }

// A C-contiguous NumPy array of `shape`, filled from `count` elements of
// `cols` values each laid out flat at `src` (glm::vec3, nif::Vec3 and the
// like are tightly packed floats). Empty input gives a (0, cols) array.
template <class T>
py::array_t<T> array2d(const void* src, size_t count, size_t cols) {
  py::array_t<T> a({count, cols});
  if (count) std::memcpy(a.mutable_data(), src, count * cols * sizeof(T));
  return a;
}

template <class T, class V>
py::array_t<T> array2d(const std::vector<V>& v, size_t cols) {
  static_assert(sizeof(V) % sizeof(T) == 0);
  return array2d<T>(v.data(), v.size() * sizeof(V) / sizeof(T) / cols, cols);
}

}  // namespace lx::python
