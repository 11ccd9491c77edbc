// Depth-only draws: a depth view (a shadow cascade, a spot light's map or a point light's cube
// face) draws its casters into its layer of a depth map (features/shadow_maps.cpp); the
// camera's depth pass (features/camera_depth.cpp) draws the forward objects' depth for the screen-space shadows. Opaque
// casters have no fragment stage; cutout ones run the alpha test, so they cast the shape they
// show; point light faces store distance (depth_caster.frag).
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {
namespace {

bool is_cutout(const render::FramePlan& plan, const render::DrawCommand& draw) {
    return plan.materials[draw.material].mode == 1; // scene::RenderingMode::Cutout
}

} // namespace

void record_depth_draws(PassRecording& rec, const render::PassPlan& pass, DepthTarget target) {
    rec.draws.bind_view(pass.view);
    for (const render::DrawCommand& draw : pass.draws) {
        const bool cutout = is_cutout(rec.plan, draw);
        rec.draws.bind_pipeline(rec.backend.depth_pipeline(target, cutout));
        // depth_caster.frag declares the material textures (set 1), read only by the alpha test.
        if (cutout || target == DepthTarget::DistanceMap) rec.draws.bind_material_textures(draw.material);
        rec.draws.draw(pass, draw);
    }
}

VkPipeline Backend::Impl::depth_pipeline(DepthTarget target, bool cutout) {
    const std::size_t index = static_cast<std::size_t>(target) * 2 + (cutout ? 1 : 0);
    Pipeline*& memo = depth_pipelines.at(index);
    if (!memo) {
        const bool distance = target == DepthTarget::DistanceMap;
        PipelineDesc desc;
        desc.layout = scene_layout;
        desc.vertex_shader = "forward.vert";
        desc.fragment_shader = cutout || distance ? "depth_caster.frag" : "";
        desc.fragment_constants = {cutout ? 1u : 0u, distance ? 1u : 0u};
        if (target == DepthTarget::Camera) {
            desc.depth_format = context->depth_stencil_format;
            desc.stencil_format = context->depth_stencil_format;
        } else {
            desc.depth_format = context->depth_map_format;
        }
        desc.depth_compare = VK_COMPARE_OP_LESS;
        // A cascade keeps the casters between it and the light, flattened onto its near plane.
        desc.depth_clamp = target == DepthTarget::ClampedMap && context->depth_clamp;
        memo = &pipelines.get(*context, shaders, desc);
    }
    return memo->handle();
}

} // namespace engine::vulkan
