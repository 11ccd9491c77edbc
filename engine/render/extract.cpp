#include "engine/render/extract.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"

namespace engine::render {

void extract_scene(const ecs::Registry& registry, ExtractedScene& out) {
    RenderableSoa& r = out.renderables;
    r.clear();
    auto renderables = registry.view<const scene::MeshRef, const scene::MaterialRef, const scene::WorldTransform>();
    r.reserve(renderables.candidate_count());
    renderables.each([&](const scene::MeshRef& mesh, const scene::MaterialRef& material,
                         const scene::WorldTransform& world) {
        r.world.push_back(world.matrix);
        r.world_bounds.push_back(scene::transform_bounds(mesh.local_bounds, world.matrix));
        r.mesh.push_back(mesh.mesh.id);
        r.material.push_back(material.material.id);
        // A negative determinant mirrors the mesh, which flips its triangles' winding.
        r.mirrored.push_back(glm::determinant(glm::mat3(world.matrix)) < 0.0f ? 1 : 0);
    });

    out.lights.clear();
    registry.view<const scene::Light, const scene::WorldTransform>().each(
        [&](const scene::Light& light, const scene::WorldTransform& world) {
            out.lights.push_back(light.type, scene::world_position(world.matrix),
                                 scene::light_direction(world.matrix), light.color * light.intensity, light.range,
                                 light.spot_angle_degrees);
        });

    ProbeSoa& p = out.probes;
    p.clear();
    registry.view<const scene::ReflectionProbe, const scene::WorldTransform>().each(
        [&](const scene::ReflectionProbe& probe, const scene::WorldTransform& world) {
            p.box.push_back(scene::probe_bounds(probe, world.matrix));
            p.importance.push_back(probe.importance);
            p.blend_distance.push_back(probe.blend_distance);
            p.box_projection.push_back(probe.box_projection ? 1 : 0);
        });
}

ViewInfo extract_view(const ecs::Registry& registry, ecs::Entity camera_entity, float aspect) {
    const auto* camera = registry.alive(camera_entity) ? registry.try_get<scene::Camera>(camera_entity) : nullptr;
    const auto* world = registry.alive(camera_entity) ? registry.try_get<scene::WorldTransform>(camera_entity) : nullptr;
    if (!camera || !world) {
        throw Error("frame plan", "the camera entity " + ecs::to_string(camera_entity) +
                                      " needs Camera and WorldTransform components");
    }
    ViewInfo view;
    view.view = scene::view_matrix(world->matrix);
    view.projection = scene::projection_matrix(*camera, aspect);
    view.view_projection = view.projection * view.view;
    view.position = scene::world_position(world->matrix);
    view.forward = scene::world_forward(world->matrix);
    view.near_plane = camera->near_plane;
    view.far_plane = camera->far_plane;
    view.orthographic = camera->orthographic;
    return view;
}

} // namespace engine::render
