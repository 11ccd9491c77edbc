// Full-screen passes that make the output: the LDR final decode of the light buffer, the debug
// views of the G-buffer, and the output passes from a sampled image (the HDR resolve, FXAA).
#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {

void record_final(PassInputs& in) {
    for (const render::PassPlan& pass : in.plan.passes) {
        if (pass.id != render::PassId::Final) continue;
        in.recorder.bind_view(pass.view);
        in.recorder.bind_deferred_inputs(in.frame.final_inputs);
        in.recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::Final, false));
        for (std::size_t i = 0; i < pass.draws.size(); ++i) in.recorder.draw_fullscreen();
    }
}

void record_debug_view(PassInputs& in) {
    in.recorder.bind_deferred_inputs(in.frame.debug_inputs);
    in.recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::Debug, in.plan.hdr,
                                                           static_cast<std::uint32_t>(in.plan.debug_view)));
    in.recorder.draw_fullscreen();
}

VkPipeline Backend::Impl::shown_map_pipeline() {
    if (!show_map) show_map = &pipelines.get(*context, shaders, output_pass_desc("show_map.frag"));
    return show_map->handle();
}

VkPipeline Backend::Impl::shown_cube_pipeline(std::uint32_t slot, std::uint32_t mip) {
    const std::uint32_t key = slot << 8 | mip;
    if (auto found = shown_cubes.find(key); found != shown_cubes.end()) return found->second->handle();
    PipelineDesc desc = output_pass_desc("show_cube.frag");
    desc.fragment_constants = {slot, mip};
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    shown_cubes.emplace(key, &pipeline);
    return pipeline.handle();
}

VkPipeline Backend::Impl::fxaa_post() {
    if (!fxaa_pipeline) fxaa_pipeline = &pipelines.get(*context, shaders, output_pass_desc("fxaa.frag"));
    return fxaa_pipeline->handle();
}

void record_output_pass(Backend::Impl& backend, VkCommandBuffer cmd, VkPipeline pipeline, VkDescriptorSet set) {
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backend.post_layout, 0, 1, &set, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    ++backend.counters.pipeline_binds;
    backend.counters.add_draw(1, 3, 1);
}

} // namespace engine::vulkan
