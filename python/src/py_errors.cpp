// lxengine's C++ errors as Python exceptions.
//
//   lxengine.Error            base of the ones below (Exception)
//   lxengine.FormatError      bytes that do not follow the format (also a ValueError)
//   lxengine.IoError          the OS refused (also an OSError: `except OSError` catches it)
//   lxengine.RefusedError     asked for something lxengine refuses (also a ValueError)
//
// Each carries what lx::Error knows, as attributes: `path` (the file, or
// None), `offset` (byte offset of the failure from the start of that file,
// or None), `message` (the innermost text) and `context` (the frames, outermost
// first, as (text, offset) pairs). str() is the C++ what(): the full
// "file: CELL 'x' at 0x1A2B0: ..." line.
#include "core/error.h"
#include "py_common.h"

namespace lx::python {

namespace {

// Made once in bind_errors; the module keeps them alive.
PyObject* g_error = nullptr;
PyObject* g_format = nullptr;
PyObject* g_io = nullptr;
PyObject* g_refused = nullptr;

PyObject* new_type(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  std::string qualified = std::string("lxengine.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!t) throw py::error_already_set();
  m.attr(name) = py::handle(t);
  return t;
}

void raise(PyObject* type, const Error& e) {
  py::object exc = py::reinterpret_borrow<py::object>(type)(e.what());
  exc.attr("path") = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
  exc.attr("offset") = e.offset() ? py::object(py::int_(*e.offset())) : py::object(py::none());
  exc.attr("message") = py::str(e.message());
  py::list frames;
  for (const Error::Frame& f : e.context())
    frames.append(py::make_tuple(f.text, f.offset ? py::object(py::int_(*f.offset)) : py::object(py::none())));
  exc.attr("context") = frames;
  // OSError's own field for the file, so that tracebacks and handlers that
  // look at `filename` see it too.
  if (type == g_io && !e.file().empty()) exc.attr("filename") = py::str(e.file());
  PyErr_SetObject(type, exc.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  auto exc = [](PyObject* t) { return py::reinterpret_borrow<py::object>(t); };
  g_error = new_type(m, "Error", py::make_tuple(exc(PyExc_Exception)), "Any error lxengine reports.");
  g_format = new_type(m, "FormatError", py::make_tuple(exc(g_error), exc(PyExc_ValueError)),
                      "Bytes that do not follow the format; `path` and `offset` say where.");
  g_io = new_type(m, "IoError", py::make_tuple(exc(g_error), exc(PyExc_OSError)),
                  "The operating system refused to open or read a file.");
  g_refused = new_type(m, "RefusedError", py::make_tuple(exc(g_error), exc(PyExc_ValueError)),
                       "A request lxengine refuses on purpose (a size above a hard limit, say).");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FormatError& e) {
      raise(g_format, e);
    } catch (const IoError& e) {
      raise(g_io, e);
    } catch (const RefusedError& e) {
      raise(g_refused, e);
    } catch (const Error& e) {
      raise(g_error, e);
    }
  });
}

}  // namespace lx::python
