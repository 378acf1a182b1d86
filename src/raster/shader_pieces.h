// The GLSL pieces compose_shader() puts together, one function per feature.
#pragma once

#include "raster/shader_builder.h"

namespace lx::raster::pieces {

void common(ShaderComposer& c, bool orthographic);  // transforms, world position, eye ray, normal, material
void uv_set(ShaderComposer& c, int set);           // one UV attribute passed through
void texture(ShaderComposer& c, ShaderSlot slot, int uv);  // sampler + its pipeline step
void vertex_colors(ShaderComposer& c, VertexColors mode);
void unlit(ShaderComposer& c);
void alpha_test(ShaderComposer& c, scene::CompareFunc func);
void light_struct(ShaderComposer& c);                 // one light's 48 bytes
void light_block(ShaderComposer& c, int capacity);    // the frame's lights
void attenuation(ShaderComposer& c, scene::Attenuation mode);
void light_loop(ShaderComposer& c, LightLoop loop, const ShaderLimits& limits);
void lighting(ShaderComposer& c, bool lit);
void fog(ShaderComposer& c);
void light_glow(ShaderComposer& c, bool fog);
void debug_lights(ShaderComposer& c, bool dropped, int capacity);
void opaque_output(ShaderComposer& c);

}  // namespace lx::raster::pieces
