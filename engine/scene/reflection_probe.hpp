#pragma once

// ReflectionProbe: a captured environment used for reflections inside a box around the entity.
// The box is axis-aligned in world space, centred at the entity's world position + center_offset;
// the entity's rotation and scale do not affect it (as in Unity). Where boxes overlap, the higher
// `importance` wins, and equal ones blend.

#include "engine/scene/bounds.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace engine::scene {

struct ReflectionProbe {
    glm::vec3 box_size{10.0f};     // full size of the influence box, world units
    glm::vec3 center_offset{0.0f}; // box centre relative to the entity's position, world axes
    int importance = 1;
    float blend_distance = 1.0f; // the box grows by this on every side; the probe fades out linearly over it (deferred)
    bool box_projection = false; // parallax-correct the lookup against the box (rooms, corridors)
};

// The probe's influence box in world space.
[[nodiscard]] Bounds probe_bounds(const ReflectionProbe& probe, const glm::mat4& world) noexcept;

} // namespace engine::scene
