// The G-buffer pass: opaque and cutout objects with a deferred pass write their surface into
// RT0..RT2 and their emission + ambient into RT3 (exp2(-c) in LDR), with forward.vert and the
// forward passes' material sampling, so both paths see the same surface.
#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {

void record_gbuffer(PassInputs& in) {
    for (const render::PassPlan& pass : in.plan.passes) {
        if (pass.id != render::PassId::GBuffer) continue;
        in.recorder.bind_view(pass.view);
        // Deferred reflections "no support" (FrameConstants::reflections.y): the variant that
        // reflects the sky into RT3 itself.
        const std::uint32_t reflections_here = in.plan.constants.reflections.y > 0.5f ? 1u : 0u;
        in.recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::GBuffer, in.plan.hdr, reflections_here));
        for (const render::DrawCommand& draw : pass.draws) {
            in.recorder.bind_material_textures(draw.material);
            in.recorder.draw(pass, draw);
        }
    }
}

} // namespace engine::vulkan
