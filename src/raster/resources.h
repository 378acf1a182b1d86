// Internal: what a context keeps for every renderer made on it.
#pragma once

#include "raster/context.h"
#include "raster/program_cache.h"
#include "raster/texture_cache.h"

namespace lx::raster {

struct ContextResources {
  explicit ContextResources(const Capabilities& caps, ShaderLimits limits) : programs(limits), textures(caps) {}
  ProgramCache programs;
  TextureCache textures;
  // Frames drawn on this context by any renderer: programs are shared, so
  // "uniforms already set this frame" must not confuse two renderers.
  uint64_t frames = 0;
};

// The light buffer's capacity and a draw's index-list capacity for a driver.
ShaderLimits shader_limits(const Capabilities& caps);

}  // namespace lx::raster
