#include "editor/gizmo.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "builtin_scenes.hpp"
#include "engine/scene/transform.hpp"

namespace game::editor {

std::optional<float> along_axis(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis) {
    // Closest points of two lines: origin + t axis and ray.origin + s ray.direction.
    const glm::vec3 w = origin - ray.origin;
    const float b = glm::dot(axis, ray.direction);
    const float denominator = 1.0f - b * b; // both unit length
    if (denominator < 1.0e-6f) return std::nullopt;
    const float d = glm::dot(axis, w), e = glm::dot(ray.direction, w);
    return (b * e - d) / denominator;
}

std::optional<glm::vec3> axis_named(const std::string& name) {
    if (name == "x") return glm::vec3(1.0f, 0.0f, 0.0f);
    if (name == "y") return glm::vec3(0.0f, 1.0f, 0.0f);
    if (name == "z") return glm::vec3(0.0f, 0.0f, 1.0f);
    return std::nullopt;
}

std::optional<float> angle_on_plane(const Ray& from, const Ray& to, const glm::vec3& centre, const glm::vec3& axis) {
    const auto on_plane = [&](const Ray& ray) -> std::optional<glm::vec3> {
        const float facing = glm::dot(ray.direction, axis);
        if (std::abs(facing) < 1.0e-4f) return std::nullopt;
        return ray.origin + ray.direction * (glm::dot(centre - ray.origin, axis) / facing) - centre;
    };
    const auto a = on_plane(from), b = on_plane(to);
    if (!a || !b || glm::length(*a) < 1.0e-6f || glm::length(*b) < 1.0e-6f) return std::nullopt;
    return std::atan2(glm::dot(axis, glm::cross(*a, *b)), glm::dot(*a, *b));
}

EditResult rotate_selection(SceneEditor& editor, SceneWorld& world, int axis, bool local, float radians) {
    const engine::ecs::Entity entity = editor.selected();
    if (entity.is_null()) return {false, "nothing is selected"};
    const engine::scene::Transform& transform = world.registry.get<engine::scene::Transform>(entity);
    glm::vec3 direction(0.0f);
    direction[axis] = 1.0f;
    glm::quat rotation;
    if (local) {
        rotation = transform.rotation * glm::angleAxis(radians, direction);
    } else {
        // A world turn in the parent's space: parent^-1 * turn * parent, then the local rotation.
        glm::quat parent(1.0f, 0.0f, 0.0f, 0.0f);
        if (const auto* p = transform.parent.is_null()
                                ? nullptr
                                : world.registry.try_get<engine::scene::WorldTransform>(transform.parent)) {
            parent = glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(p->matrix[0])),
                                              glm::normalize(glm::vec3(p->matrix[1])),
                                              glm::normalize(glm::vec3(p->matrix[2]))));
        }
        rotation = glm::inverse(parent) * glm::angleAxis(radians, direction) * parent * transform.rotation;
    }
    rotation = glm::normalize(rotation);
    return editor.set("Transform", "rotation", {rotation.x, rotation.y, rotation.z, rotation.w}, true);
}

EditResult scale_selection(SceneEditor& editor, int axis, float factor, SceneWorld& world) {
    const engine::ecs::Entity entity = editor.selected();
    if (entity.is_null()) return {false, "nothing is selected"};
    if (!(factor > 0.0f) || !std::isfinite(factor)) return {false, "a scale factor must be > 0"};
    glm::vec3 scale = world.registry.get<engine::scene::Transform>(entity).scale;
    scale[axis] *= factor;
    return editor.set("Transform", "scale", {scale.x, scale.y, scale.z}, true);
}

EditResult drag_along_axis(SceneEditor& editor, SceneWorld& world, const glm::vec3& axis, glm::vec2 from, glm::vec2 to,
                           glm::vec2 view_size, float snap) {
    const engine::ecs::Entity entity = editor.selected();
    if (entity.is_null()) return {false, "nothing is selected"};
    const auto* world_transform = world.registry.try_get<engine::scene::WorldTransform>(entity);
    if (world_transform == nullptr) return {false, "the selection has no world transform yet"};
    const glm::vec3 origin = engine::scene::world_position(world_transform->matrix);
    const std::optional<float> start = along_axis(ray_through_pixel(world, from, view_size), origin, axis);
    const std::optional<float> end = along_axis(ray_through_pixel(world, to, view_size), origin, axis);
    if (!start || !end) return {false, "the view looks along that axis: the drag cannot follow it"};
    float distance = *end - *start;
    if (snap > 0.0f) distance = std::round(distance / snap) * snap;
    // The world move in the parent's space, where Transform.position lives.
    glm::vec3 move = axis * distance;
    const engine::scene::Transform& transform = world.registry.get<engine::scene::Transform>(entity);
    if (const auto* parent = transform.parent.is_null()
                                 ? nullptr
                                 : world.registry.try_get<engine::scene::WorldTransform>(transform.parent)) {
        move = glm::inverse(glm::mat3(parent->matrix)) * move;
    }
    const glm::vec3 position = transform.position + move;
    return editor.set("Transform", "position", {position.x, position.y, position.z}, true);
}

} // namespace game::editor
