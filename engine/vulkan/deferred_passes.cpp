// The deferred path, as Unity's built-in deferred shading runs it (engine/vulkan/README.md,
// "Unity's deferred path: the facts we follow"), in four dynamic rendering instances:
//   1. G-buffer: RT0..RT3 + depth/stencil, cleared; opaque and cutout objects write their surface,
//      and their emission + ambient into RT3 (exp2(-c) in LDR).
//   2. Lights: RT3 + depth (read-only, also sampled for world positions) + stencil (writable).
//      Per light-volume batch one instanced draw: directional lights full screen where geometry
//      was drawn; point/spot volumes either marked first in the stencil (z-fail counting) and
//      shaded where marked, or (crossing the near plane) shaded through their back faces.
//   3. LDR: the final pass decodes RT3 into the output, then sky, forward opaque, transparent.
//      HDR: sky, forward opaque and transparent go straight into RT3 (the RGBA16F scene colour).
//   4. HDR: the post pass resolves RT3 into the output.
// A debug view replaces 3 and 4 with one full-screen pass that shows a G-buffer target.
#include <vector>

#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

constexpr VkImageAspectFlags kDepthStencil = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthStencilAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kColorAccess = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

// What deferred_light.frag writes (its OUTPUT specialization constant).
enum LightOutput : std::uint32_t { kHdrRadiance = 0, kLdrEncoded = 1, kOverdrawCount = 2 };
// Light pipelines' variant: the target they draw into.
constexpr std::uint32_t kIntoLightBuffer = 0;
constexpr std::uint32_t kIntoOverdraw = 1;

std::uint32_t deferred_key(DeferredShader shader, bool hdr, std::uint32_t variant) {
    return static_cast<std::uint32_t>(shader) << 16 | variant << 1 | (hdr ? 1u : 0u);
}

VkStencilOpState stencil_state(VkStencilOp depth_fail, VkCompareOp compare, std::uint32_t write_mask) {
    VkStencilOpState state{};
    state.failOp = VK_STENCIL_OP_KEEP;
    state.passOp = VK_STENCIL_OP_KEEP;
    state.depthFailOp = depth_fail;
    state.compareOp = compare;
    state.compareMask = 0xFF;
    state.writeMask = write_mask;
    state.reference = 0;
    return state;
}

// Image barriers of one step between rendering instances, submitted together.
class Barriers {
public:
    Barriers& image(const Image& image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                    VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                    VkAccessFlags2 dst_access) {
        barriers_.push_back(
            image_barrier(image.handle(), aspect, from, to, src_stage, src_access, dst_stage, dst_access));
        return *this;
    }
    // Colour written by one rendering instance, then read as a texture.
    Barriers& color_to_sampled(const Image& target) {
        return image(target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    // Colour written by one rendering instance and blended into by the next.
    Barriers& color_to_color(const Image& target) {
        return image(target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     kColorAccess);
    }
    // A target whose old contents are dropped (cleared or fully overwritten next).
    Barriers& discard_to(const Image& target, VkImageAspectFlags aspect, VkImageLayout to,
                         VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
        return image(target, aspect, VK_IMAGE_LAYOUT_UNDEFINED, to, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT, dst_stage, dst_access);
    }
    void submit(VkCommandBuffer cmd) {
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.imageMemoryBarrierCount = static_cast<std::uint32_t>(barriers_.size());
        dependency.pImageMemoryBarriers = barriers_.data();
        vkCmdPipelineBarrier2(cmd, &dependency);
        barriers_.clear();
    }

private:
    std::vector<VkImageMemoryBarrier2> barriers_;
};

void check_deferred_plan(const render::FramePlan& plan) {
    for (const render::PassPlan& pass : plan.passes) {
        switch (pass.id) {
            case render::PassId::GBuffer:
            case render::PassId::Reflections:
            case render::PassId::LightStencil:
            case render::PassId::Lights:
            case render::PassId::Final:
            case render::PassId::Skybox:
            case render::PassId::ForwardOpaque:
            case render::PassId::Transparent:
            case render::PassId::Post:
                break;
            default:
                throw Error("backend: the deferred frame plan has a '" + std::string(render::pass_name(pass.id)) +
                            "' pass, which the deferred path does not execute");
        }
    }
    if (plan.hdr && !plan.find_pass(render::PassId::Post)) {
        throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    }
    if (!plan.hdr && !plan.find_pass(render::PassId::Final)) {
        throw Error("backend: an LDR deferred frame plan needs a final pass to decode the light buffer");
    }
    // The light shader rebuilds positions along camera rays (deferred_light.frag), which needs a
    // perspective projection: clip w = -view z. The frontend draws orthographic cameras forward.
    const glm::mat4& projection = plan.camera().constants.projection;
    if (projection[2][3] != -1.0f || projection[3][3] != 0.0f) {
        throw Error(
            "backend: a deferred frame plan needs a perspective projection (the camera view's projection "
            "is not one; orthographic cameras take the forward path)");
    }
}

// Light-volume instances carry their light's index in `material`; the shaders index the lights
// with it, so a bad one is an Error here rather than a read past the buffer.
void check_volume_lights(const render::FramePlan& plan, const render::PassPlan& pass, const render::DrawCommand& draw) {
    if (std::size_t(draw.first_instance) + draw.instance_count > plan.instances.size()) return; // the recorder says so
    for (std::uint32_t i = draw.first_instance; i < draw.first_instance + draw.instance_count; ++i) {
        const std::uint32_t light = plan.objects[plan.instances[i]].material; // instances checked on upload
        if (light >= plan.lights.size()) {
            throw Error("backend: a light volume in pass " + std::string(render::pass_name(pass.id)) + " names light " +
                        std::to_string(light) + " of " + std::to_string(plan.lights.size()));
        }
    }
}

} // namespace

VkPipeline Backend::Impl::deferred_pipeline(DeferredShader shader, bool hdr, std::uint32_t variant) {
    const std::uint32_t key = deferred_key(shader, hdr, variant);
    if (auto found = deferred_pipelines.find(key); found != deferred_pipelines.end()) return found->second->handle();

    const VkFormat light_buffer = hdr ? kHdrColorFormat : kLdrLightFormat;
    const bool overdraw = variant == kIntoOverdraw;
    PipelineDesc desc;
    desc.layout = deferred_layout;
    desc.depth_format = context->depth_stencil_format;
    desc.stencil_format = context->depth_stencil_format;
    desc.depth_write = false;
    desc.color_formats = {overdraw ? kOverdrawFormat : light_buffer};
    auto light_blend = [&, fragment_shader = shader == DeferredShader::SkyReflection ? "deferred_reflections.frag"
                                                                                     : "deferred_light.frag"] {
        desc.fragment_shader = fragment_shader;
        desc.fragment_constants = {overdraw ? kOverdrawCount : hdr ? kHdrRadiance : kLdrEncoded};
        desc.blend = true;
        // LDR: RT3 holds exp2(-sum) and each light multiplies in exp2(-light); HDR adds.
        desc.src_color = !overdraw && !hdr ? VK_BLEND_FACTOR_DST_COLOR : VK_BLEND_FACTOR_ONE;
        desc.dst_color = !overdraw && !hdr ? VK_BLEND_FACTOR_ZERO : VK_BLEND_FACTOR_ONE;
    };
    // Volumes whose back faces pass the far plane would lose them to clipping (and leave the
    // geometry inside unlit); clamping keeps them, at depth 1.
    const bool clamp = context->depth_clamp;
    switch (shader) {
        case DeferredShader::GBuffer:
            // The forward vertex shader and material sampling, so both paths see the same surface.
            desc.layout = scene_layout;
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = "gbuffer.frag";
            desc.color_formats = {kAlbedoFormat, kSpecularFormat, kNormalFormat, light_buffer};
            desc.depth_write = true;
            desc.depth_compare = VK_COMPARE_OP_LESS;
            desc.fragment_constants = {hdr ? 0u : 1u};
            break;
        case DeferredShader::LightStencil:
            // Z-fail counting, so one instanced draw can mark many volumes: a back face behind the
            // geometry adds one, a front face behind it takes one away; what is left is the number
            // of volumes the geometry lies inside (front <= depth < back).
            desc.vertex_shader = "deferred_light_volume.vert";
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
            desc.depth_clamp = clamp;
            desc.color_write_mask = 0;
            desc.stencil_test = true;
            desc.stencil_front = stencil_state(VK_STENCIL_OP_DECREMENT_AND_WRAP, VK_COMPARE_OP_ALWAYS, 0xFF);
            desc.stencil_back = stencil_state(VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_COMPARE_OP_ALWAYS, 0xFF);
            break;
        case DeferredShader::LightDirectional:
        case DeferredShader::SkyReflection:
            // Full screen at the far plane: GREATER passes exactly where geometry was drawn. The
            // sky's reflection is blended into RT3 like a light; it reads no light instance.
            desc.vertex_shader =
                shader == DeferredShader::SkyReflection ? "fullscreen.vert" : "deferred_light_fullscreen.vert";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_compare = VK_COMPARE_OP_GREATER;
            light_blend();
            break;
        case DeferredShader::LightVolume:
        case DeferredShader::LightVolumeMarked:
            // Back faces at or behind the geometry; the marked variant also needs a stencil mark.
            desc.vertex_shader = "deferred_light_volume.vert";
            desc.cull = VK_CULL_MODE_FRONT_BIT;
            desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
            desc.depth_clamp = clamp;
            if (shader == DeferredShader::LightVolumeMarked) {
                desc.stencil_test = true;
                desc.stencil_front = desc.stencil_back = stencil_state(VK_STENCIL_OP_KEEP, VK_COMPARE_OP_NOT_EQUAL, 0);
            }
            light_blend();
            break;
        case DeferredShader::Final:
            desc.vertex_shader = "fullscreen.vert";
            desc.fragment_shader = "deferred_final.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.color_formats = {kOutputFormat};
            desc.depth_compare = VK_COMPARE_OP_GREATER; // where geometry was drawn
            break;
        case DeferredShader::Debug:
            desc.vertex_shader = "fullscreen.vert";
            desc.fragment_shader = "deferred_debug.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.color_formats = {kOutputFormat};
            desc.depth_format = VK_FORMAT_UNDEFINED;
            desc.stencil_format = VK_FORMAT_UNDEFINED;
            desc.depth_test = false;
            desc.fragment_constants = {variant, hdr ? 0u : 1u};
            break;
    }
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    deferred_pipelines.emplace(key, &pipeline);
    return pipeline.handle();
}

void Backend::Impl::write_deferred_descriptors(FrameSlot& frame, bool hdr) {
    // One set per reader, each naming the layouts its images are in while it runs; bindings a
    // reader does not use get the dummy texture (never an image that is an attachment right then).
    const VkDescriptorImageInfo dummy{nearest_sampler, dummy_texture.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const auto sampled = [&](const Image& image) {
        return VkDescriptorImageInfo{nearest_sampler, image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    };
    // The depth is read through its depth-only view while it is also the (read-only) depth attachment.
    const VkDescriptorImageInfo depth{nearest_sampler, targets.depth.sampled_view(),
                                      VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL};
    const Image& light_buffer = hdr ? targets.hdr_color : targets.ldr_light;
    using Inputs = std::array<VkDescriptorImageInfo, kDeferredInputCount>;
    const std::array<Inputs, 3> inputs = {{
        {depth, sampled(targets.albedo), sampled(targets.specular), sampled(targets.normal), dummy, dummy},
        {dummy, dummy, dummy, dummy, sampled(light_buffer), dummy},
        {depth, sampled(targets.albedo), sampled(targets.specular), sampled(targets.normal), sampled(light_buffer),
         sampled(targets.overdraw)},
    }};
    const std::array<VkDescriptorSet, 3> sets = {frame.light_inputs, frame.final_inputs, frame.debug_inputs};
    std::array<VkWriteDescriptorSet, 3 * kDeferredInputCount> writes{};
    for (std::size_t s = 0; s < sets.size(); ++s) {
        for (std::uint32_t b = 0; b < kDeferredInputCount; ++b) {
            VkWriteDescriptorSet& w = writes[s * kDeferredInputCount + b];
            w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            w.dstSet = sets[s];
            w.dstBinding = b;
            w.descriptorCount = 1;
            w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            w.pImageInfo = &inputs[s][b];
        }
    }
    vkUpdateDescriptorSets(context->device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);

    // FXAA filters between texels, hence the linear sampler.
    const VkDescriptorImageInfo ldr{linear_sampler, targets.ldr_color.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = frame.ldr_set;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &ldr;
    vkUpdateDescriptorSets(context->device, 1, &write, 0, nullptr);
}

void Backend::Impl::record_deferred(VkCommandBuffer cmd, const FrameSlot& frame, const render::FramePlan& plan) {
    check_deferred_plan(plan);
    DrawRecorder recorder(*this, cmd, frame, plan);
    record_gbuffer(recorder);
    record_lights(recorder, frame);
    if (debug_view != DebugView::Shaded) {
        // The view replaces the image: the forward phases and the final decode would be drawn over.
        record_debug_view(recorder, frame);
        return;
    }
    // Without FXAA, LDR draws straight into the output; with it, into ldr_color first.
    record_deferred_forward_phases(recorder, frame, fxaa ? targets.ldr_color : targets.output);
    if (plan.hdr) {
        record_post(cmd, fxaa ? fxaa_post() : post->handle(), frame.post_set, targets.hdr_color);
    } else if (fxaa) {
        record_post(cmd, fxaa_post(), frame.ldr_set, targets.ldr_color);
    }
}

void Backend::Impl::record_gbuffer(DrawRecorder& recorder) {
    VkCommandBuffer cmd = recorder.cmd();
    const PassScope scope(*this, cmd, "gbuffer");
    const render::FramePlan& plan = recorder.plan();
    const bool hdr = plan.hdr;
    const Image& light_buffer = hdr ? targets.hdr_color : targets.ldr_light;
    // Everything is cleared, so old contents are dropped. The overdraw target is cleared by the
    // lights when it is drawn; otherwise it only has to be in the layout the debug set names.
    Barriers barriers;
    const std::array<const Image*, 4> gbuffer_targets = {&targets.albedo, &targets.specular, &targets.normal,
                                                         &light_buffer};
    for (const Image* target : gbuffer_targets) {
        barriers.discard_to(*target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorAccess);
    }
    barriers.discard_to(targets.depth, kDepthStencil, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests,
                        kDepthStencilAccess);
    if (debug_view == DebugView::LightOverdraw) {
        barriers.discard_to(targets.overdraw, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorAccess);
    } else {
        barriers.discard_to(targets.overdraw, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    barriers.submit(cmd);

    // RT3 starts as no light: 0, or exp2(-0) = 1 in LDR.
    const VkClearColorValue no_light =
        hdr ? VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}} : VkClearColorValue{{1.0f, 1.0f, 1.0f, 1.0f}};
    const std::array<VkRenderingAttachmentInfo, 4> gbuffer = {
        color_attachment(targets.albedo.view(), VK_ATTACHMENT_LOAD_OP_CLEAR),
        color_attachment(targets.specular.view(), VK_ATTACHMENT_LOAD_OP_CLEAR),
        color_attachment(targets.normal.view(), VK_ATTACHMENT_LOAD_OP_CLEAR),
        color_attachment(light_buffer.view(), VK_ATTACHMENT_LOAD_OP_CLEAR, no_light),
    };
    const VkRenderingAttachmentInfo depth =
        depth_stencil_attachment(targets.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
    begin_rendering(cmd, targets.extent, gbuffer, &depth, &depth);
    for (const render::PassPlan& pass : plan.passes) {
        if (pass.id != render::PassId::GBuffer) continue;
        recorder.bind_pipeline(deferred_pipeline(DeferredShader::GBuffer, hdr));
        for (const render::DrawCommand& draw : pass.draws) {
            recorder.bind_material_textures(draw.material);
            recorder.draw(pass, draw);
        }
    }
    vkCmdEndRendering(cmd);
}

void Backend::Impl::record_lights(DrawRecorder& recorder, const FrameSlot& frame) {
    VkCommandBuffer cmd = recorder.cmd();
    const PassScope scope(*this, cmd, "lighting"); // reflections, light stencil and lights
    const render::FramePlan& plan = recorder.plan();
    const bool hdr = plan.hdr;
    const bool overdraw = debug_view == DebugView::LightOverdraw;
    const Image& light_buffer = hdr ? targets.hdr_color : targets.ldr_light;
    // The depth becomes read-only (the light shaders sample it for world positions) while its
    // stencil stays writable for the volume marks.
    Barriers barriers;
    barriers.color_to_sampled(targets.albedo).color_to_sampled(targets.specular).color_to_sampled(targets.normal);
    barriers.image(targets.depth, kDepthStencil, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   kFragmentTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   kDepthStencilAccess | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    if (!overdraw) barriers.color_to_color(light_buffer);
    barriers.submit(cmd);
    const VkRenderingAttachmentInfo target =
        overdraw ? color_attachment(targets.overdraw.view(), VK_ATTACHMENT_LOAD_OP_CLEAR)
                 : color_attachment(light_buffer.view(), VK_ATTACHMENT_LOAD_OP_LOAD);
    const VkRenderingAttachmentInfo depth =
        depth_stencil_attachment(targets.depth, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_NONE);
    const VkRenderingAttachmentInfo stencil =
        depth_stencil_attachment(targets.depth, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    begin_rendering(cmd, targets.extent, {&target, 1}, &depth, &stencil);
    // The emission view shows RT3 before any light.
    if (debug_view != DebugView::Emission) {
        recorder.bind_deferred_inputs(frame.light_inputs);
        const std::uint32_t variant = overdraw ? kIntoOverdraw : kIntoLightBuffer;
        bool stencil_marked = false; // the stencil holds an earlier batch's marks
        const render::PassPlan* previous = nullptr;
        for (const render::PassPlan& pass : plan.passes) {
            switch (pass.id) {
                case render::PassId::Reflections:
                    // The sky's reflection (the pass's first, full-screen draw) into RT3, as the
                    // forward base pass adds it. The probe boxes after it would blend each probe's
                    // capture over it; probes are not captured yet (they would all show this sky),
                    // so they are not drawn. Nothing to add when the scene reflects nothing, and
                    // reflections are not lights: the overdraw view leaves them out.
                    if (overdraw || plan.constants.reflections.x <= 0.0f) break;
                    for (const render::DrawCommand& draw : pass.draws) {
                        if (draw.mesh != render::kFullscreenTriangle) continue;
                        recorder.bind_pipeline(deferred_pipeline(DeferredShader::SkyReflection, hdr, variant));
                        recorder.draw(pass, draw);
                    }
                    break;
                case render::PassId::LightStencil:
                    if (stencil_marked) {
                        // The previous batch's marks would let its pixels pass this batch's test.
                        const VkClearAttachment clear{VK_IMAGE_ASPECT_STENCIL_BIT, 0, {.depthStencil = {1.0f, 0}}};
                        const VkClearRect rect{{{0, 0}, targets.extent}, 0, 1};
                        vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
                    }
                    recorder.bind_pipeline(deferred_pipeline(DeferredShader::LightStencil, hdr, variant));
                    for (const render::DrawCommand& draw : pass.draws) {
                        check_volume_lights(plan, pass, draw);
                        recorder.draw(pass, draw);
                    }
                    stencil_marked = true;
                    break;
                case render::PassId::Lights: {
                    // A lights entry right after a stencil entry shades that batch's marked pixels.
                    const bool marked = previous && previous->id == render::PassId::LightStencil;
                    for (const render::DrawCommand& draw : pass.draws) {
                        const DeferredShader shader = draw.mesh == render::kFullscreenTriangle
                                                          ? DeferredShader::LightDirectional
                                                      : marked ? DeferredShader::LightVolumeMarked
                                                               : DeferredShader::LightVolume;
                        recorder.bind_pipeline(deferred_pipeline(shader, hdr, variant));
                        check_volume_lights(plan, pass, draw);
                        recorder.draw(pass, draw);
                    }
                    break;
                }
                default:
                    break;
            }
            previous = &pass;
        }
    }
    vkCmdEndRendering(cmd);
}

void Backend::Impl::record_deferred_forward_phases(DrawRecorder& recorder, const FrameSlot& frame,
                                                   const Image& ldr_target) {
    // The forward phases over the lit image, with the G-buffer's depth (writable again: forward
    // opaque objects write it). LDR decodes RT3 into the output first; HDR keeps drawing into RT3.
    VkCommandBuffer cmd = recorder.cmd();
    const PassScope scope(*this, cmd, "forward phases"); // final, skybox, forward opaque, transparent
    const render::FramePlan& plan = recorder.plan();
    const bool hdr = plan.hdr;
    const Image& light_buffer = hdr ? targets.hdr_color : targets.ldr_light;
    Barriers barriers;
    barriers.image(targets.depth, kDepthStencil, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                   kFragmentTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   kDepthStencilAccess | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, kFragmentTests, kDepthStencilAccess);
    if (hdr) {
        barriers.color_to_color(light_buffer);
    } else {
        barriers.color_to_sampled(light_buffer);
        barriers.discard_to(ldr_target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorAccess);
    }
    barriers.submit(cmd);
    const VkRenderingAttachmentInfo color =
        hdr ? color_attachment(light_buffer.view(), VK_ATTACHMENT_LOAD_OP_LOAD)
            : color_attachment(ldr_target.view(), VK_ATTACHMENT_LOAD_OP_CLEAR, {{0.0f, 0.0f, 0.0f, 1.0f}});
    // The depth is not needed after this frame's last draw; neither is the stencil.
    const VkRenderingAttachmentInfo depth =
        depth_stencil_attachment(targets.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    const VkRenderingAttachmentInfo stencil =
        depth_stencil_attachment(targets.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    begin_rendering(cmd, targets.extent, {&color, 1}, &depth, &stencil);
    for (const render::PassPlan& pass : plan.passes) {
        switch (pass.id) {
            case render::PassId::Final:
                recorder.bind_deferred_inputs(frame.final_inputs);
                recorder.bind_pipeline(deferred_pipeline(DeferredShader::Final, false));
                for (std::size_t i = 0; i < pass.draws.size(); ++i) recorder.draw_fullscreen();
                break;
            case render::PassId::Skybox:
            case render::PassId::ForwardOpaque:
            case render::PassId::Transparent:
                record_forward_pass(recorder, pass, hdr);
                break;
            default:
                break;
        }
    }
    vkCmdEndRendering(cmd);
}

void Backend::Impl::record_debug_view(DrawRecorder& recorder, const FrameSlot& frame) {
    VkCommandBuffer cmd = recorder.cmd();
    const PassScope scope(*this, cmd, "debug view");
    const bool hdr = recorder.plan().hdr;
    const Image& light_buffer = hdr ? targets.hdr_color : targets.ldr_light;
    // The depth stays read-only (the layout the debug set names); the stencil marks are done.
    Barriers barriers;
    barriers.image(targets.depth, kDepthStencil, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    barriers.color_to_sampled(light_buffer);
    if (debug_view == DebugView::LightOverdraw) barriers.color_to_sampled(targets.overdraw);
    barriers.discard_to(targets.output, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorAccess);
    barriers.submit(cmd);
    const VkRenderingAttachmentInfo out = color_attachment(targets.output.view(), VK_ATTACHMENT_LOAD_OP_DONT_CARE);
    begin_rendering(cmd, targets.extent, {&out, 1}, nullptr, nullptr);
    recorder.bind_deferred_inputs(frame.debug_inputs);
    recorder.bind_pipeline(deferred_pipeline(DeferredShader::Debug, hdr, static_cast<std::uint32_t>(debug_view)));
    recorder.draw_fullscreen();
    vkCmdEndRendering(cmd);
}

} // namespace engine::vulkan
