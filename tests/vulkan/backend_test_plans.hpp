#pragma once
// Small frame plans the backend tests render without the frontend, and the headless options
// they render with (validation on; $ENGINE_DEVICE picks the device).
#include <cstdlib>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "engine/geometry/primitives.hpp"
#include "engine/render/batching.hpp"
#include "engine/render/sky_ambient.hpp"
#include "engine/scene/camera.hpp"
#include "engine/vulkan/backend.hpp"
#include "headless_runs.hpp"

namespace engine::vulkan {

inline BackendOptions headless(std::uint32_t width, std::uint32_t height) {
    return testing::headless_backend(width, height);
}

// Mesh 0 of the backend: a cube of side 2 at the origin, which the plans below draw.
inline void upload_cube(Backend& backend) {
    geometry::MeshLibrary library;
    library.add(geometry::make_cube(2.0f));
    backend.upload_meshes(library);
}

// A view-projection that maps upload_cube()'s cube to the middle half of the screen, inside the
// depth range.
inline glm::mat4 cube_in_the_middle() {
    glm::mat4 view_projection(0.5f);
    view_projection[3][3] = 1.0f;
    view_projection[2][2] = 0.25f;
    view_projection[3][2] = 0.5f;
    return view_projection;
}

// A perspective camera (as the deferred path needs) 5 units in front of upload_cube()'s cube,
// which then fills about the middle half of the screen.
inline void look_at_the_cube(render::FramePlan& plan) {
    const glm::vec3 eye(0.0f, 0.0f, -5.0f);
    render::ViewConstants& view = plan.views.at(0).constants;
    view.view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    view.projection = scene::projection_matrix({.fov_y_degrees = 50.0f, .near_plane = 0.5f, .far_plane = 20.0f}, 1.0f);
    view.view_projection = view.projection * view.view;
    view.inverse_view_projection = glm::inverse(view.view_projection);
    view.eye_position = glm::vec4(eye, 1.0f);
}

// Appends an object and the instance that draws it (instance i of the plan = object i here).
inline void add_instance(render::FramePlan& plan, const render::ObjectGpu& object) {
    plan.instances.push_back(static_cast<std::uint32_t>(plan.objects.size()));
    plan.objects.push_back(object);
}

// A plain ambient colour, as the planner writes it (render::uniform_ambient_sh).
inline void set_ambient(render::FramePlan& plan, const glm::vec3& colour) {
    plan.constants.ambient_sh = render::pack_ambient_sh(render::uniform_ambient_sh(colour));
}

// A sky-only frame: the smallest plan that touches the whole output.
inline render::FramePlan sky_plan(bool hdr) {
    render::FramePlan plan;
    plan.hdr = hdr;
    // One camera view, every matrix the identity.
    plan.views.push_back(render::ViewPlan{
        .constants = {glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::vec4(0.0f)}});
    plan.constants.sky_zenith = glm::vec4(0.2f, 0.4f, 0.8f, 1.0f);
    plan.constants.sky_horizon = glm::vec4(0.2f, 0.4f, 0.8f, 1.0f);
    plan.constants.ground = glm::vec4(0.2f, 0.4f, 0.8f, 1.0f);
    plan.passes.push_back({render::PassId::Skybox, {render::DrawCommand{render::kFullscreenTriangle}}});
    if (hdr) plan.passes.push_back({render::PassId::Post, {render::DrawCommand{render::kFullscreenTriangle}}});
    return plan;
}

// A red cube in the middle of the screen under ambient light and one directional light, drawn
// forward (base pass, main light) or deferred (G-buffer, one full-screen light, final/post).
inline render::FramePlan lit_cube_plan(render::RenderingPath path, bool hdr) {
    render::FramePlan plan = sky_plan(hdr);
    plan.path = path;
    add_instance(plan, render::make_object_gpu(glm::mat4(1.0f), 0));
    plan.materials.push_back({glm::vec4(0.8f, 0.1f, 0.1f, 1), glm::vec4(0), 0.0f, 0.6f, 0.5f, 0});
    set_ambient(plan, glm::vec3(0.2f));
    look_at_the_cube(plan);
    const glm::vec3 travel = glm::normalize(glm::vec3(0.3f, 0.4f, 1.0f));
    plan.lights.push_back({glm::vec4(0.0f), glm::vec4(travel, 1.0f), glm::vec4(0.9f, 0.9f, 0.8f, 0.0f)});
    plan.light_info.push_back({render::LightKind::Directional, 0}); // unshadowed
    const render::DrawCommand cube{0, 0, 0, 1, 1};
    if (path == render::RenderingPath::Forward) {
        plan.constants.main_light_direction = glm::vec4(-travel, 1.0f);
        plan.constants.main_light_color = glm::vec4(0.9f, 0.9f, 0.8f, 0.0f);
        plan.passes.insert(plan.passes.begin(), {render::PassId::ForwardBase, {cube}});
        return plan;
    }
    // The light's instance: model unused, `material` = its index in plan.lights (for the shaders;
    // volume_lights says the same for the CPU).
    add_instance(plan, render::make_object_gpu(glm::mat4(1.0f), 0));
    plan.volume_lights.push_back(0);
    render::DrawCommand light{render::kFullscreenTriangle, 0, 1, 1, 1};
    light.first_volume_light = 0;
    std::vector<render::PassPlan> deferred = {{render::PassId::GBuffer, {cube}}, {render::PassId::Lights, {light}}};
    if (!hdr) deferred.push_back({render::PassId::Final, {render::DrawCommand{render::kFullscreenTriangle}}});
    plan.passes.insert(plan.passes.begin(), deferred.begin(), deferred.end());
    return plan;
}

} // namespace engine::vulkan
