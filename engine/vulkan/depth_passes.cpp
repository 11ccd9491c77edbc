// Depth views: a shadow cascade, a spot light's map or a point light's cube face draws its casters'
// depth into its layer of a depth map (declared in frame_graph.cpp). Opaque casters have no
// fragment stage; cutout ones run the alpha test, so they cast the shape they show.
#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {

VkPipeline Backend::Impl::depth_pipeline(bool cutout) {
    Pipeline*& memo = depth_pipelines[cutout ? 1 : 0];
    if (!memo) {
        PipelineDesc desc;
        desc.layout = scene_layout;
        desc.vertex_shader = "forward.vert";
        desc.fragment_shader = cutout ? "depth_cutout.frag" : "";
        desc.depth_format = context->depth_map_format;
        desc.depth_compare = VK_COMPARE_OP_LESS;
        memo = &pipelines.get(*context, shaders, desc);
    }
    return memo->handle();
}

void record_depth_view(PassInputs& in, std::uint32_t view) {
    for (const render::PassPlan& pass : in.plan.passes) {
        if (pass.view != view) continue;
        in.recorder.bind_view(view);
        for (const render::DrawCommand& draw : pass.draws) {
            if (draw.material >= in.plan.materials.size()) {
                throw Error("backend: a depth view's draw uses material " + std::to_string(draw.material) + " of " +
                            std::to_string(in.plan.materials.size()));
            }
            const bool cutout = in.plan.materials[draw.material].mode == 1; // scene::RenderingMode::Cutout
            in.recorder.bind_pipeline(in.backend.depth_pipeline(cutout));
            if (cutout) in.recorder.bind_material_textures(draw.material);
            in.recorder.draw(pass, draw);
        }
    }
}

} // namespace engine::vulkan
