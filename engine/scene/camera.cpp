#include "engine/scene/camera.hpp"

#include "engine/core/assert.hpp"

#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>

namespace engine::scene {

std::optional<std::string> camera_problem(const Camera& camera) {
    const auto text = [](float value) { return std::to_string(value); };
    if (!std::isfinite(camera.near_plane) || !std::isfinite(camera.far_plane)) {
        return "its near and far planes (" + text(camera.near_plane) + ", " + text(camera.far_plane) +
               ") must be finite";
    }
    if (!(camera.far_plane > camera.near_plane)) {
        return "its far plane " + text(camera.far_plane) + " must lie beyond its near plane " + text(camera.near_plane);
    }
    if (camera.orthographic) {
        if (camera.near_plane < 0.0f) return "its near plane " + text(camera.near_plane) + " must not be negative";
        if (!(camera.ortho_size > 0.0f && std::isfinite(camera.ortho_size))) {
            return "its orthographic size " + text(camera.ortho_size) + " must be positive";
        }
    } else {
        if (!(camera.near_plane > 0.0f)) return "its near plane " + text(camera.near_plane) + " must be positive";
        if (!(camera.fov_y_degrees > 0.0f && camera.fov_y_degrees < 180.0f)) {
            return "its field of view " + text(camera.fov_y_degrees) + " degrees must lie between 0 and 180";
        }
    }
    const glm::mat4 projection = projection_matrix(camera, 1.0f);
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
            if (!std::isfinite(projection[column][row])) {
                return "its projection overflows (field of view " + text(camera.fov_y_degrees) + ", near " +
                       text(camera.near_plane) + ", far " + text(camera.far_plane) + ")";
            }
        }
    }
    return std::nullopt;
}

glm::mat4 view_matrix(const glm::mat4& camera_world) noexcept { return glm::affineInverse(camera_world); }

glm::mat4 projection_matrix(const Camera& camera, float aspect) noexcept {
    ENGINE_ASSERT(aspect > 0.0f, "aspect ratio must be positive");
    ENGINE_ASSERT(camera.far_plane > camera.near_plane, "the far plane must lie beyond the near plane");
    ENGINE_ASSERT(camera.orthographic || camera.near_plane > 0.0f, "a perspective near plane must be positive");
    glm::mat4 projection{1.0f};
    if (camera.orthographic) {
        const float half_height = camera.ortho_size;
        const float half_width = half_height * aspect;
        projection =
            glm::orthoRH_ZO(-half_width, half_width, -half_height, half_height, camera.near_plane, camera.far_plane);
    } else {
        projection =
            glm::perspectiveRH_ZO(glm::radians(camera.fov_y_degrees), aspect, camera.near_plane, camera.far_plane);
    }
    projection[1][1] *= -1.0f; // Vulkan: framebuffer y points down
    return projection;
}

} // namespace engine::scene
