#pragma once
// Procedural stand-in textures (riveted panels), for a scene whose model ships no maps: the demo's
// peer scene samples a colour map and a normal map at every G-buffer pixel, as the peer's own
// sample does, and its model's files have none. These are made at load (nothing committed),
// the same bytes every run, with full mip chains, so the G-buffer pass does the peer's texture work.
#include <cstdint>
#include <glm/vec3.hpp>

#include "engine/assets/scene_asset.hpp"

namespace engine::assets {

// A size x size sRGB colour map: `base` (linear) modulated by riveted panels and fine grain.
TextureAsset make_panel_colour_map(std::uint32_t size, glm::vec3 base, std::uint32_t panels);
// The matching tangent-space normal map (linear, z up): the panels' bevels and rivets.
TextureAsset make_panel_normal_map(std::uint32_t size, std::uint32_t panels);

} // namespace engine::assets
