// Mip chains with a gamma-correct box filter: colours go from sRGB to linear
// light, are averaged there, and go back to sRGB, so a checkerboard of 0 and
// 255 becomes 188 (half the light), not 128 (which looks darker). Alpha is
// coverage, not light: it is averaged as stored.
#pragma once

#include <cstdint>

#include "formats/image/image.h"

namespace lx::image {

// The IEC 61966-2-1 transfer functions. linear_to_srgb rounds to the
// nearest 8-bit code exactly (it compares against the midpoints between
// codes instead of evaluating pow()).
float srgb_to_linear(uint8_t v);
uint8_t linear_to_srgb(float linear);

// The next level: max(1, w/2) x max(1, h/2). Each destination texel is the
// area-weighted average of the source texels it covers: 2x2 for even sizes,
// 2x1 / 1x2 where a side is 1, and 2.5-wide footprints (weights 1, 1, 0.5 /
// 0.5, 1, 1) for odd sizes, so no source column or row is dropped.
Image downsample(const Image& src);

// `top` and its levels down to 1x1 (or `max_levels` levels when non-zero).
// Each level is filtered from the previous one kept in linear floats, so
// rounding does not accumulate down the chain.
MipChain generate_mips(const Image& top, uint32_t max_levels = 0);

}  // namespace lx::image
