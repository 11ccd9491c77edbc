#pragma once
// A small ECS world for the planner's tests: unit cubes at chosen places, one standard material,
// lights pointing down, and a camera at (0, 0, 10) looking down -Z (60 degrees, far 1000).
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/geometry/primitives.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

namespace engine::render {

struct PlannerWorld {
    ecs::Registry registry;
    scene::MaterialTable materials;
    geometry::MeshLibrary meshes;
    ecs::Entity camera;
    scene::MeshHandle cube{meshes.add(geometry::make_cube(1.0f))};
    scene::MaterialHandle standard{materials.add(scene::Material{})};
    std::vector<glm::vec3> positions; // per object added, in creation order
    LightingMode lighting = LightingMode::Volumes;
    DeferredPasses deferred_passes = DeferredPasses::Unity;
    DebugView debug_view = DebugView::Shaded;
    float reflection_intensity = 1.0f;
    DeferredReflections deferred_reflections = DeferredReflections::BuiltIn;

    // `camera_first` false: call add_camera() later (the camera's entity after the objects').
    explicit PlannerWorld(bool camera_first = true) {
        if (camera_first) add_camera();
    }
    void add_camera() {
        camera = registry.create();
        registry.emplace<scene::Transform>(camera, scene::Transform{glm::vec3(0, 0, 10)});
        registry.emplace<scene::Camera>(camera, scene::Camera{});
    }
    ecs::Entity add_object(glm::vec3 position, scene::MaterialHandle material) {
        const ecs::Entity e = registry.create();
        registry.emplace<scene::Transform>(e, scene::Transform{position});
        const geometry::MeshData& mesh = meshes.get(cube);
        registry.emplace<scene::MeshRef>(e, scene::MeshRef{cube, {mesh.bounds_min, mesh.bounds_max}});
        registry.emplace<scene::MaterialRef>(e, scene::MaterialRef{material});
        positions.push_back(position);
        return e;
    }
    ecs::Entity add_object(glm::vec3 position) { return add_object(position, standard); }
    ecs::Entity add_light(scene::LightType type, glm::vec3 position, float range = 5.0f,
                          scene::ShadowMode shadows = scene::ShadowMode::None) {
        const ecs::Entity e = registry.create();
        registry.emplace<scene::Transform>(
            e, scene::Transform{position, glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0))});
        scene::Light light;
        light.type = type;
        light.range = range;
        light.shadows = shadows;
        registry.emplace<scene::Light>(e, light);
        return e;
    }
    FramePlan plan(RenderingPath path, bool hdr = false, BatchingSettings batching = {},
                   std::vector<DepthViewRequest> depth_views = {}, ShadowSettings shadows = {}) {
        scene::update_world_transforms(registry);
        PlanRequest request;
        request.camera = camera;
        request.view.path = path;
        request.view.hdr = hdr;
        request.view.shadows = shadows;
        request.view.lighting = lighting;
        request.view.deferred_passes = deferred_passes;
        request.view.debug_view = debug_view;
        request.view.deferred_reflections = deferred_reflections;
        request.environment.reflection_intensity = reflection_intensity;
        request.batching = batching;
        request.depth_views = std::move(depth_views);
        return plan_frame(registry, materials, meshes, request);
    }
};

} // namespace engine::render
