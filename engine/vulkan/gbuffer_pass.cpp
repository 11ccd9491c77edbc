// The G-buffer pass: opaque and cutout objects with a deferred pass write their surface into
// RT0..RT2 and their emission + ambient into RT3 (exp2(-c) in LDR), with forward.vert and the
// forward passes' material sampling, so both paths see the same surface.
#include <string>

#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {

void record_gbuffer(PassInputs& in) {
    for (const render::PassPlan& pass : in.plan.passes) {
        if (pass.id != render::PassId::GBuffer) continue;
        in.recorder.bind_view(pass.view);
        // Deferred reflections "no support" (FrameConstants::reflections.y): the variant that
        // reflects the sky into RT3 itself.
        const std::uint32_t reflections_here = in.plan.constants.reflections.y > 0.5f ? 1u : 0u;
        for (const render::DrawCommand& draw : pass.draws) {
            if (draw.material >= in.plan.materials.size()) {
                throw Error("backend: a G-buffer draw uses material " + std::to_string(draw.material) + " of " +
                            std::to_string(in.plan.materials.size()));
            }
            // The variant that samples only the maps the material has (repeats are not rebound).
            const std::uint32_t maps = material_maps(in.plan.materials[draw.material]);
            in.recorder.bind_pipeline(
                in.backend.deferred_pipeline(DeferredShader::GBuffer, in.plan.hdr, reflections_here | maps << 1));
            in.recorder.bind_material_textures(draw.material);
            in.recorder.draw(pass, draw);
        }
    }
}

} // namespace engine::vulkan
