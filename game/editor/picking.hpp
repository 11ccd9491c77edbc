#pragma once
// Picking: which entity a pixel of the view shows, by a ray from the camera through the pixel
// against every mesh's triangles (its CPU copy, which an edited world keeps; a mesh whose copy
// was released is tested by its bounds). The same in both rendering paths: it reads the scene,
// not a frame.
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/ecs/entity.hpp"

namespace game {
struct SceneWorld;
}

namespace game::editor {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // unit length
};

// The ray through the centre of `pixel` (x right, y down, from the view's top-left corner) of a
// view `size` pixels large, seen by the world's camera (its WorldTransform).
Ray ray_through_pixel(const SceneWorld& world, glm::vec2 pixel, glm::vec2 size);

struct Hit {
    engine::ecs::Entity entity;
    float distance = 0.0f; // along the ray, world units
    glm::vec3 point{0.0f};
};

// The frontmost mesh the ray hits; nullopt for the sky.
std::optional<Hit> pick(const SceneWorld& world, const Ray& ray);

} // namespace game::editor
