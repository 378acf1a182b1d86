// One GLSL program from a vertex and a fragment shader's text, for the
// rasterizer's program cache and for the small fixed-purpose programs beside
// it (the outline, a viewer's fullscreen quad). Needs a current context.
#pragma once

#include <string>

namespace lx::raster {

// The linked program's GL name. Throws lx::Error "`what`: the vertex shader
// does not compile: LOG" (fragment, or "does not link") with the driver's
// log, and with the failing source when `with_source`; nothing is left
// allocated on the driver when it throws.
unsigned link_program(const std::string& vertex, const std::string& fragment, const std::string& what,
                      bool with_source = false);

}  // namespace lx::raster
