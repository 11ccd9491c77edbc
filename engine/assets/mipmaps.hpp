#pragma once
// Mip chains for textures the loader reads (the backend uploads every level as given).
#include <vector>

#include "engine/assets/image_io.hpp"

namespace engine::assets {

// The full chain down to 1x1, level 0 = `base`; level n+1 is max(1, size / 2) on each axis.
// Every destination texel averages the source area it covers, weighted by how much of each source
// texel falls inside it, so odd sizes lose nothing: a 5-wide row halves to 2 texels that cover
// 2.5 source texels each (the middle one shared), and the mean of every level equals the base's.
// Colour (srgb = true) is averaged in linear light and stored back as sRGB; alpha and linear data
// (normal maps, occlusion) are averaged as stored.
std::vector<RgbaImage> build_mips(RgbaImage base, bool srgb);

} // namespace engine::assets
