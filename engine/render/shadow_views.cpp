#include "engine/render/shadow_views.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/core/error.hpp"

namespace engine::render {
namespace {

// A square perspective view from `eye` along `forward` with the full field of view `fov_degrees`,
// in Vulkan's clip space (depth 0..1, y down), near..far.
DepthViewRequest perspective_view(glm::vec3 eye, glm::vec3 forward, glm::vec3 up, float fov_degrees, float near,
                                  float far, std::uint32_t resolution, std::uint32_t layer, std::uint32_t map) {
    DepthViewRequest view;
    view.view = glm::lookAt(eye, eye + forward, up);
    view.projection = glm::perspectiveRH_ZO(glm::radians(fov_degrees), 1.0f, near, far);
    view.projection[1][1] *= -1.0f; // a symmetric frustum: flipping the scale flips y
    view.near_plane = near;
    view.far_plane = far;
    view.orthographic = false;
    view.size = resolution;
    view.layer = layer;
    view.map = map;
    return view;
}

void check_light(glm::vec3 position, float range, std::uint32_t resolution, const char* kind) {
    if (!(range > 0.0f) || !std::isfinite(range)) {
        throw Error("shadow views",
                    std::string("a ") + kind + " light's range must be > 0 (got " + std::to_string(range) + ")");
    }
    if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z)) {
        throw Error("shadow views", std::string("a ") + kind + " light's position is not finite");
    }
    if (resolution == 0) throw Error("shadow views", std::string("a ") + kind + " light's shadow map has no texels");
}

float near_plane_for(float range) { return std::min(kShadowNearPlane, range * 0.25f); }

} // namespace

DepthViewRequest spot_shadow_view(glm::vec3 position, glm::vec3 direction, float spot_angle_degrees, float range,
                                  std::uint32_t resolution, std::uint32_t map) {
    check_light(position, range, resolution, "spot");
    if (!(glm::length(direction) > 0.0f)) throw Error("shadow views", "a spot light has no direction");
    if (!(spot_angle_degrees >= 1.0f && spot_angle_degrees <= 179.0f)) {
        throw Error("shadow views",
                    "a spot light's angle must be 1..179 degrees (got " + std::to_string(spot_angle_degrees) + ")");
    }
    const glm::vec3 forward = glm::normalize(direction);
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    // The square's half angle equals the cone's: the cone's circle is inscribed in it.
    return perspective_view(position, forward, up, spot_angle_degrees, near_plane_for(range), range, resolution, 0,
                            map);
}

std::array<DepthViewRequest, 6> point_shadow_views(glm::vec3 position, float range, std::uint32_t resolution,
                                                   std::uint32_t map) {
    check_light(position, range, resolution, "point");
    // Vulkan's cube faces and their up vectors (the cube map convention's -y up in image space).
    const glm::vec3 forwards[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    std::array<DepthViewRequest, 6> faces;
    for (std::uint32_t face = 0; face < 6; ++face) {
        faces[face] = perspective_view(position, forwards[face], ups[face], 90.0f, near_plane_for(range), range,
                                       resolution, face, map);
    }
    return faces;
}

} // namespace engine::render
