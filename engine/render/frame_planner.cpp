#include "engine/render/frame_planner.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"

namespace engine::render {
namespace {

ObjectGpu make_object(const glm::mat4& model, std::uint32_t material) {
    ObjectGpu object{};
    object.model = model;
    const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(model)));
    for (int c = 0; c < 3; ++c) object.normal_matrix[c] = glm::vec4(normal[c], 0.0f);
    object.material = material;
    return object;
}

std::string entity_name(ecs::Entity entity) {
    return "entity " + std::to_string(entity.index) + " (generation " + std::to_string(entity.generation) + ")";
}

} // namespace

MaterialGpu to_gpu(const scene::Material& material) {
    MaterialGpu gpu{};
    gpu.albedo = material.albedo;
    gpu.emission = glm::vec4(material.emission, 0.0f);
    gpu.metallic = material.metallic;
    gpu.smoothness = material.smoothness;
    gpu.alpha_cutoff = material.alpha_cutoff;
    gpu.mode = static_cast<std::uint32_t>(material.mode);
    return gpu;
}

FramePlan plan_frame(const ecs::Registry& registry, const scene::MaterialTable& materials, const PlanRequest& request) {
    const auto* camera = registry.try_get<scene::Camera>(request.camera);
    const auto* camera_world = registry.try_get<scene::WorldTransform>(request.camera);
    if (!registry.alive(request.camera) || !camera || !camera_world) {
        throw Error("frame plan",
                    "the camera " + entity_name(request.camera) + " needs Camera and WorldTransform components");
    }

    FramePlan plan;
    plan.path = RenderingPath::Forward;
    plan.hdr = request.hdr;
    if (request.path == RenderingPath::Deferred) {
        plan.path_fallback_reason = "the deferred path is not in this build yet; drawing the forward path";
    }

    FrameConstants& constants = plan.constants;
    constants.view = scene::view_matrix(camera_world->matrix);
    constants.projection = scene::projection_matrix(*camera, request.aspect);
    constants.view_projection = constants.projection * constants.view;
    constants.inverse_view_projection = glm::inverse(constants.view_projection);
    constants.camera_position = glm::vec4(scene::world_position(camera_world->matrix), 1.0f);
    constants.ambient = glm::vec4(request.environment.ambient, 0.0f);
    constants.sky_zenith = glm::vec4(request.environment.sky_zenith, 0.0f);
    constants.sky_horizon = glm::vec4(request.environment.sky_horizon, 0.0f);
    constants.ground = glm::vec4(request.environment.ground, 0.0f);

    // The forward base pass's main light: the brightest directional light (as Unity picks it).
    float brightest = -1.0f;
    registry.view<const scene::Light, const scene::WorldTransform>().each(
        [&](ecs::Entity, const scene::Light& light, const scene::WorldTransform& world) {
            if (light.type != scene::LightType::Directional) return;
            const float brightness = light.intensity * glm::dot(light.color, glm::vec3(0.2126f, 0.7152f, 0.0722f));
            if (brightness <= brightest) return;
            brightest = brightness;
            constants.main_light_direction = glm::vec4(-scene::light_direction(world.matrix), 1.0f);
            constants.main_light_color = glm::vec4(light.color * light.intensity, 0.0f);
        });

    plan.materials.reserve(materials.size());
    for (const scene::Material& material : materials.materials()) plan.materials.push_back(to_gpu(material));

    PassPlan base{PassId::ForwardBase, {}};
    registry.view<const scene::MeshRef, const scene::MaterialRef, const scene::WorldTransform>().each(
        [&](ecs::Entity entity, const scene::MeshRef& mesh, const scene::MaterialRef& material,
            const scene::WorldTransform& world) {
            if (!materials.contains(material.material)) {
                throw Error("frame plan", entity_name(entity) + " uses material " +
                                              std::to_string(material.material.id) + ", but the table holds " +
                                              std::to_string(materials.size()));
            }
            DrawCommand draw;
            draw.mesh = mesh.mesh.id;
            draw.material = material.material.id;
            draw.first_object = static_cast<std::uint32_t>(plan.objects.size());
            // Each object is its own draw until the batching frontend lands.
            draw.break_reason = base.draws.empty() ? BreakReason::FirstInPass : BreakReason::BatchingDisabled;
            plan.objects.push_back(make_object(world.matrix, material.material.id));
            base.draws.push_back(draw);
        });

    plan.passes.push_back(std::move(base));
    plan.passes.push_back({PassId::Skybox, {DrawCommand{kFullscreenTriangle}}});
    if (plan.hdr) plan.passes.push_back({PassId::Post, {DrawCommand{kFullscreenTriangle}}});
    return plan;
}

} // namespace engine::render
