#include "engine/scene/framing_camera.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vector_relational.hpp>

#include "engine/core/error.hpp"
#include "engine/scene/bounds.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

namespace engine::scene {

ecs::Entity add_framing_camera(ecs::Registry& registry, const std::string& what) {
    update_world_transforms(registry);
    Bounds bounds = Bounds::empty();
    registry.view<const MeshRef, const WorldTransform>().each([&](const MeshRef& mesh,
                                                                  const WorldTransform& transform) {
        const Bounds box = transform_bounds(mesh.local_bounds, transform.matrix);
        // A box at infinity (a scale of 1e30 twice over) cannot be framed; the renderer culls it.
        const auto finite_vec = [](const glm::vec3& v) { return !glm::any(glm::isnan(v)) && !glm::any(glm::isinf(v)); };
        const bool finite = finite_vec(box.min) && finite_vec(box.max);
        if (finite) bounds = merge_bounds(bounds, box);
    });
    if (bounds.is_empty()) bounds = {glm::vec3(-1.0f), glm::vec3(1.0f)};
    const float radius = std::max(glm::length(bounds.half_extents()), 0.5f);
    Camera camera;
    camera.fov_y_degrees = 60.0f;
    const float distance = radius / std::sin(glm::radians(camera.fov_y_degrees * 0.5f));
    camera.near_plane = distance * 0.01f;
    camera.far_plane = (distance + radius) * 2.0f;
    const glm::vec3 direction = glm::normalize(glm::vec3(0.0f, 0.4f, 1.0f));
    const glm::vec3 position = bounds.center() + direction * distance;
    if (const std::optional<std::string> problem = camera_problem(camera)) {
        throw Error(what, "has no camera, and one that frames it cannot be made: " + *problem);
    }
    // Looking back along `direction` (cameras look down -Z), +Y up.
    const glm::vec3 forward = glm::normalize(-direction);
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const ecs::Entity entity = registry.create();
    registry.emplace<Transform>(entity, Transform{position, glm::quatLookAtRH(forward, up)});
    registry.emplace<Camera>(entity, camera);
    registry.emplace<Name>(entity, Name{"Camera"});
    return entity;
}

} // namespace engine::scene
