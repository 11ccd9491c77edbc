// Deferred reflections (the plan's Reflections pass), Unity's way: into a reflection buffer, the
// sky's map over every pixel where geometry was drawn (the pass's full-screen draw), then each
// visible probe's box in the frontend's order (larger first, more important later), blended over
// it by the probe's weight; then, as the lighting begins, the buffer is added to RT3 like a light
// (exp2-encoded in LDR). Nothing to do when the scene reflects nothing.
#include <string>

#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {

bool reflections_drawn(const render::FramePlan& plan) {
    return plan.constants.reflections.x > 0.0f && plan.find_pass(render::PassId::Reflections) != nullptr;
}

void record_reflections(PassInputs& in) {
    const render::PassPlan* pass = in.plan.find_pass(render::PassId::Reflections);
    if (!pass) return;
    DrawRecorder& recorder = in.recorder;
    recorder.bind_view(pass->view);
    recorder.bind_deferred_inputs(in.frame.light_inputs);
    // The shader declares the draw's probe (read by the boxes, which set it): never unset.
    const std::uint32_t no_probe = 0;
    vkCmdPushConstants(recorder.cmd(), in.backend.deferred_layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(no_probe), &no_probe);
    const std::uint32_t weights = in.plan.debug_view == render::DebugView::ProbeWeights ? 1u : 0u;
    for (const render::DrawCommand& draw : pass->draws) {
        if (draw.mesh == render::kFullscreenTriangle) {
            recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::SkyReflection, in.plan.hdr, weights));
        } else {
            // The box's probe: its instance's material, the draw's push constant for the shader.
            if (draw.first_instance >= in.plan.instances.size()) {
                throw Error("backend: a reflection probe box names instance " + std::to_string(draw.first_instance) +
                            " of " + std::to_string(in.plan.instances.size()));
            }
            const std::uint32_t probe = in.plan.objects[in.plan.instances[draw.first_instance]].material;
            if (probe >= in.plan.probes.size()) {
                throw Error("backend: a reflection probe box names probe " + std::to_string(probe) + " of " +
                            std::to_string(in.plan.probes.size()));
            }
            recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::ProbeReflection, in.plan.hdr, weights));
            vkCmdPushConstants(recorder.cmd(), in.backend.deferred_layout,
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(probe), &probe);
        }
        recorder.draw(*pass, draw);
    }
}

void record_reflections_to_light(PassInputs& in) {
    in.recorder.bind_view(0);
    // The final pass's set holds the reflection buffer (the light passes' set cannot: the buffer
    // is the reflections pass's attachment while that set is bound there).
    in.recorder.bind_deferred_inputs(in.frame.final_inputs);
    const std::uint32_t no_probe = 0;
    vkCmdPushConstants(in.recorder.cmd(), in.backend.deferred_layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(no_probe), &no_probe);
    in.recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::ReflectionsToLight, in.plan.hdr,
                                                           static_cast<std::uint32_t>(LightTarget::LightBuffer)));
    in.recorder.draw_fullscreen();
}

} // namespace engine::vulkan
