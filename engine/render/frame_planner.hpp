#pragma once
// plan_frame: ECS world -> FramePlan for one camera. Read-only over the registry: it extracts what
// the backend needs into the plan's own arrays and keeps nothing pointing back into the ECS.
#include <string>

#include <glm/vec3.hpp>

#include "engine/ecs/registry.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/scene/material.hpp"

namespace engine::render {

// Scene-wide lighting that is not a component (Unity's Lighting window).
struct Environment {
    glm::vec3 ambient{0.2f}; // ambient light colour times intensity
    glm::vec3 sky_zenith{0.25f, 0.45f, 0.85f};
    glm::vec3 sky_horizon{0.75f, 0.8f, 0.9f};
    glm::vec3 ground{0.3f, 0.28f, 0.25f};
};

struct PlanRequest {
    ecs::Entity camera;          // must have Camera and WorldTransform
    float aspect = 16.0f / 9.0f; // output width / height
    RenderingPath path = RenderingPath::Forward;
    bool hdr = false;
    Environment environment;
};

// Throws engine::Error when the camera entity is missing its components or a renderable names a
// material the table does not hold. WorldTransforms must be up to date (update_world_transforms).
FramePlan plan_frame(const ecs::Registry& registry, const scene::MaterialTable& materials, const PlanRequest& request);

// The GPU form of a material (linear colours, mode as a number the shaders switch on).
MaterialGpu to_gpu(const scene::Material& material);

} // namespace engine::render
