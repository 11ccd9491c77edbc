#include "engine/scene/transform.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace engine::scene {

glm::mat4 local_matrix(const Transform& transform) noexcept {
    // Written out instead of three matrix products: rotation columns scaled, translation last.
    const glm::mat3 rotation = glm::mat3_cast(transform.rotation);
    return glm::mat4(glm::vec4(rotation[0] * transform.scale.x, 0.0f), glm::vec4(rotation[1] * transform.scale.y, 0.0f),
                     glm::vec4(rotation[2] * transform.scale.z, 0.0f), glm::vec4(transform.position, 1.0f));
}

glm::vec3 world_forward(const glm::mat4& world) noexcept { return glm::normalize(-glm::vec3(world[2])); }

} // namespace engine::scene
