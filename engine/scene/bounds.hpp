#pragma once

// Bounds: an axis-aligned box (AABB), min and max corners. Meshes carry theirs in local space; the
// renderer transforms them to world space with transform_bounds() for culling.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace engine::scene {

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    // The box that contains nothing (min = +inf, max = -inf): the identity of merge_bounds().
    [[nodiscard]] static Bounds empty() noexcept;
    [[nodiscard]] bool is_empty() const noexcept { return min.x > max.x || min.y > max.y || min.z > max.z; }
    [[nodiscard]] glm::vec3 center() const noexcept { return (min + max) * 0.5f; }
    [[nodiscard]] glm::vec3 half_extents() const noexcept { return (max - min) * 0.5f; }
};

// The smallest AABB that contains `local` transformed by the affine matrix `matrix`
// (rotation, scale, shear, translation; no projection). An empty box stays empty.
[[nodiscard]] Bounds transform_bounds(const Bounds& local, const glm::mat4& matrix) noexcept;

// The smallest AABB that contains both.
[[nodiscard]] Bounds merge_bounds(const Bounds& a, const Bounds& b) noexcept;

} // namespace engine::scene
