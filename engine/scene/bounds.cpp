#include "engine/scene/bounds.hpp"

#include <glm/common.hpp>

#include <limits>

namespace engine::scene {

Bounds Bounds::empty() noexcept {
    constexpr float infinity = std::numeric_limits<float>::infinity();
    return Bounds{glm::vec3(infinity), glm::vec3(-infinity)};
}

Bounds transform_bounds(const Bounds& local, const glm::mat4& matrix) noexcept {
    if (local.is_empty()) return Bounds::empty();
    // Transform the center, and grow the half extents by the absolute value of each axis column
    // (Arvo's method): exact for an AABB and cheaper than transforming eight corners.
    const glm::vec3 center = glm::vec3(matrix * glm::vec4(local.center(), 1.0f));
    const glm::vec3 half = local.half_extents();
    const glm::vec3 extents = glm::abs(glm::vec3(matrix[0])) * half.x + glm::abs(glm::vec3(matrix[1])) * half.y +
                              glm::abs(glm::vec3(matrix[2])) * half.z;
    return Bounds{center - extents, center + extents};
}

Bounds merge_bounds(const Bounds& a, const Bounds& b) noexcept {
    return Bounds{glm::min(a.min, b.min), glm::max(a.max, b.max)};
}

} // namespace engine::scene
