// The extension module lxengine._lxengine; lxengine/__init__.py re-exports it.
// Errors first, so that every class after them raises lxengine's exceptions.
#include "py_common.h"

#ifndef LX_VERSION
#define LX_VERSION "0.1.0"
#endif

PYBIND11_MODULE(_lxengine, m) {
  m.doc() = "lxengine: Morrowind (TES3) plugins, archives, models, textures, worlds and renders";
  m.attr("__version__") = LX_VERSION;
  lx::python::bind_errors(m);
  lx::python::bind_esm(m);
  lx::python::bind_bsa(m);
  lx::python::bind_nif(m);
  lx::python::bind_image(m);
  lx::python::bind_vfs(m);
  lx::python::bind_world(m);
  lx::python::bind_render(m);
}
