// Conversions shared by the binding files (see py_common.h).
#include <charconv>
#include <cmath>

#include "py_common.h"

namespace lx::python {

CodePage code_page(const std::optional<std::string>& name) {
  if (!name) return CodePage::Win1252;
  auto cp = parse_code_page(*name);
  if (!cp) throw py::value_error("unknown encoding '" + *name + "' (win1250, win1251 or win1252)");
  return *cp;
}

py::str text(std::string_view bytes, CodePage cp) {
  bool ascii = true;
  for (char c : bytes)
    if (static_cast<unsigned char>(c) >= 0x80) {
      ascii = false;
      break;
    }
  if (ascii) return py::str(bytes.data(), bytes.size());
  std::string utf8 = to_utf8(bytes, cp);
  return py::str(utf8.data(), utf8.size());
}

py::float_ num(float f) {
  if (!std::isfinite(f)) return py::float_(static_cast<double>(f));
  // to_chars without a precision gives the shortest form that round-trips
  // as a float; reading that text back as a double gives the value a
  // person (and Python's repr) would write.
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
  double d = f;
  if (ec == std::errc()) std::from_chars(buf, end, d);
  return py::float_(d);
}

bool is_buffer(const py::handle& obj) { return PyObject_CheckBuffer(obj.ptr()) && !py::isinstance<py::str>(obj); }

std::vector<uint8_t> buffer_bytes(const py::handle& obj) {
  if (py::isinstance<py::bytes>(obj)) {
    char* data = nullptr;
    Py_ssize_t size = 0;
    PyBytes_AsStringAndSize(obj.ptr(), &data, &size);
    return {reinterpret_cast<const uint8_t*>(data), reinterpret_cast<const uint8_t*>(data) + size};
  }
  if (!is_buffer(obj)) throw py::type_error("expected a bytes-like object");
  // A simple, C-contiguous view (PyBUF_SIMPLE asks for exactly that and
  // fails for strided arrays, which then need numpy.ascontiguousarray).
  Py_buffer view;
  if (PyObject_GetBuffer(obj.ptr(), &view, PyBUF_SIMPLE) != 0) throw py::error_already_set();
  const auto* p = static_cast<const uint8_t*>(view.buf);
  std::vector<uint8_t> out(p, p + view.len);
  PyBuffer_Release(&view);
  return out;
}

}  // namespace lx::python
