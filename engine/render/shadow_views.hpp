#pragma once
// The depth views of spot and point light shadows, as Unity's built-in pipeline renders them: a
// spot light looks along its cone through one perspective map; a point light through the six faces
// of a cube map (90 degrees each, in Vulkan's cube face order +X, -X, +Y, -Y, +Z, -Z, layer = face).
// Plain data, like shadow_cascades.hpp: the planner will turn them into views of the frame.
#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

#include "engine/render/depth_view.hpp"
#include "engine/render/render_data.hpp"

namespace engine::render {

// Unity's default shadow near plane for spot and point lights, pulled in for small ranges.
inline constexpr float kShadowNearPlane = 0.2f;

// The spot light at `position` shining along `direction` (need not be unit length) with the full
// cone angle `spot_angle_degrees` (1..179) and `range` (> 0): a square perspective view whose
// frustum holds the whole cone. Throws engine::Error for a bad light.
DepthViewRequest spot_shadow_view(glm::vec3 position, glm::vec3 direction, float spot_angle_degrees, float range,
                                  std::uint32_t resolution, std::uint32_t map = 0);

// The six cube faces of a point light at `position` with `range` (> 0): 90-degree square views;
// together they see every point within the range. Throws engine::Error for a bad light.
std::array<DepthViewRequest, 6> point_shadow_views(glm::vec3 position, float range, std::uint32_t resolution,
                                                   std::uint32_t map = 0);

} // namespace engine::render
