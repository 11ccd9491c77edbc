#include "editor/picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "builtin_scenes.hpp"
#include "engine/scene/bounds.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"

namespace game::editor {
namespace {

// Where the ray enters the box (0 when it starts inside), or nullopt when it misses it.
std::optional<float> ray_box(const Ray& ray, const engine::scene::Bounds& box) {
    float near = 0.0f, far = std::numeric_limits<float>::max();
    for (int axis = 0; axis < 3; ++axis) {
        const float d = ray.direction[axis];
        if (std::abs(d) < 1.0e-12f) {
            if (ray.origin[axis] < box.min[axis] || ray.origin[axis] > box.max[axis]) return std::nullopt;
            continue;
        }
        float t0 = (box.min[axis] - ray.origin[axis]) / d;
        float t1 = (box.max[axis] - ray.origin[axis]) / d;
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far) return std::nullopt;
    }
    return near;
}

// Moller and Trumbore's ray-triangle test, both faces: the distance along the ray, if it hits.
std::optional<float> ray_triangle(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a,
                                  const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a;
    const glm::vec3 p = glm::cross(direction, ac);
    const float determinant = glm::dot(ab, p);
    if (std::abs(determinant) < 1.0e-12f) return std::nullopt; // parallel
    const float inverse = 1.0f / determinant;
    const glm::vec3 s = origin - a;
    const float u = glm::dot(s, p) * inverse;
    if (u < 0.0f || u > 1.0f) return std::nullopt;
    const glm::vec3 q = glm::cross(s, ab);
    const float v = glm::dot(direction, q) * inverse;
    if (v < 0.0f || u + v > 1.0f) return std::nullopt;
    const float t = glm::dot(ac, q) * inverse;
    return t > 0.0f ? std::optional<float>(t) : std::nullopt;
}

} // namespace

Ray ray_through_pixel(const SceneWorld& world, glm::vec2 pixel, glm::vec2 size) {
    const auto& registry = world.registry;
    const glm::mat4 camera_world = registry.get<engine::scene::WorldTransform>(world.camera).matrix;
    const engine::scene::Camera& camera = registry.get<engine::scene::Camera>(world.camera);
    const glm::mat4 clip_to_world = glm::inverse(engine::scene::projection_matrix(camera, size.x / size.y) *
                                                 engine::scene::view_matrix(camera_world));
    // Vulkan's clip space: x right, y down (the projection flips it), depth 0 at the near plane.
    const glm::vec2 ndc = (pixel + 0.5f) / size * 2.0f - 1.0f;
    const glm::vec4 near = clip_to_world * glm::vec4(ndc, 0.0f, 1.0f);
    const glm::vec4 far = clip_to_world * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 from = glm::vec3(near) / near.w;
    return {from, glm::normalize(glm::vec3(far) / far.w - from)};
}

std::optional<Hit> pick(const SceneWorld& world, const Ray& ray) {
    std::optional<Hit> best;
    auto& registry = const_cast<engine::ecs::Registry&>(world.registry);
    for (auto [entity, mesh, transform] :
         registry.view<const engine::scene::MeshRef, const engine::scene::WorldTransform>()) {
        const std::optional<float> box =
            ray_box(ray, engine::scene::transform_bounds(mesh.local_bounds, transform.matrix));
        if (!box || (best && *box > best->distance)) continue;
        const engine::geometry::MeshData& data = world.meshes.get(mesh.mesh);
        std::optional<float> distance;
        if (data.cpu_copy_released) {
            distance = box;
        } else {
            // In the mesh's own space, where its triangles are; distances go back to world units.
            const glm::mat4 to_local = glm::inverse(transform.matrix);
            const glm::vec3 origin = glm::vec3(to_local * glm::vec4(ray.origin, 1.0f));
            const glm::vec3 direction = glm::vec3(to_local * glm::vec4(ray.direction, 0.0f));
            for (std::size_t i = 0; i + 2 < data.indices.size(); i += 3) {
                const auto t = ray_triangle(origin, direction, data.vertices[data.indices[i]].position,
                                            data.vertices[data.indices[i + 1]].position,
                                            data.vertices[data.indices[i + 2]].position);
                if (t && (!distance || *t < *distance)) distance = t;
            }
            // The local direction is not unit length under scale; t is in units of it, and so of the world ray.
        }
        if (distance && (!best || *distance < best->distance)) {
            best = Hit{entity, *distance, ray.origin + ray.direction * *distance};
        }
    }
    return best;
}

} // namespace game::editor
