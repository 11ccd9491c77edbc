#pragma once

// Transform: where an entity is, relative to its parent (or to the world when it has none).
// WorldTransform: the derived world matrix, written by update_world_transforms()
// (transform_system.hpp); read it, do not write it.
//
// Conventions: right-handed, +Y up, and an entity "looks" down its local -Z axis (cameras, lights,
// as in glTF). Local matrix = translate(position) * rotate(rotation) * scale(scale).

#include "engine/ecs/entity.hpp"

#include <glm/ext/quaternion_float.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace engine::scene {

struct Transform {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // identity; glm's constructor takes w first
    glm::vec3 scale{1.0f};
    ecs::Entity parent = ecs::Entity::null(); // null: a root
};

struct WorldTransform {
    glm::mat4 matrix{1.0f};
};

// translate(position) * rotate(rotation) * scale(scale).
[[nodiscard]] glm::mat4 local_matrix(const Transform& transform) noexcept;

// The world-space direction an entity faces: its -Z axis, normalised.
[[nodiscard]] glm::vec3 world_forward(const glm::mat4& world) noexcept;

// The world-space position: the matrix's translation column.
[[nodiscard]] inline glm::vec3 world_position(const glm::mat4& world) noexcept { return glm::vec3(world[3]); }

} // namespace engine::scene
