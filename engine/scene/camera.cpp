#include "engine/scene/camera.hpp"

#include "engine/core/assert.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>

namespace engine::scene {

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
