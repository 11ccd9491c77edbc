// Deferred reflections: the sky's reflection (the Reflections pass's first, full-screen draw) into
// RT3 from the G-buffer, blended like a light, as the forward base pass adds it. The probe boxes
// after it would blend each probe's capture over it; probes are not captured yet (they would all
// show this sky), so they are not drawn. Nothing to add when the scene reflects nothing.
#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {

void record_sky_reflection(PassInputs& in) {
    if (in.plan.constants.reflections.x <= 0.0f) return;
    for (const render::PassPlan& pass : in.plan.passes) {
        if (pass.id != render::PassId::Reflections) continue;
        in.recorder.bind_view(pass.view);
        in.recorder.bind_deferred_inputs(in.frame.light_inputs);
        for (const render::DrawCommand& draw : pass.draws) {
            if (draw.mesh != render::kFullscreenTriangle) continue;
            in.recorder.bind_pipeline(in.backend.deferred_pipeline(
                DeferredShader::SkyReflection, in.plan.hdr, static_cast<std::uint32_t>(LightTarget::LightBuffer)));
            in.recorder.draw(pass, draw);
        }
    }
}

} // namespace engine::vulkan
