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
        rec.draws.bind_pipeline(rec.backend.pipelines.depth(
            {target, cutout, rec.backend.context->depth_map_format_for(rec.plan.shadow_maps_32bit)}));
        // depth_caster.frag declares the material textures (set 1), read only by the alpha test.
        if (cutout || target == DepthTarget::DistanceMap) rec.draws.bind_material_textures(draw.material);
        rec.draws.draw(pass, draw);
    }
}

} // namespace engine::vulkan
