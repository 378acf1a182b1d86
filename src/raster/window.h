// An interactive viewer: a GLFW window showing the scene with an orbit / fly
// camera. Needs a display; everything else in the rasterizer does not.
//
//   left drag: orbit around the target     right drag / middle drag: pan
//   wheel: dolly                           W A S D, Q E: fly (Shift: faster)
//   F1: debug lights   F2: glow   F3: light mode   F4: attenuation
//   F5: MSAA on/off    Esc: quit             (frame time and modes in the title)
#pragma once

#include <string>

#include "raster/options.h"
#include "scene/scene.h"
#include "scene/texture_data.h"

namespace lx::raster {

// Returns when the window closes. The window opens at options.width x
// options.height and follows its own size afterwards. Throws lx::Error when
// no window can be opened.
void run_window(const scene::Scene& scene, scene::TextureDecoder decoder, RasterOptions options,
                const std::string& title = "lx");

}  // namespace lx::raster
