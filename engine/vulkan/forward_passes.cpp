// The forward path (base, additive and transparent draws, the sky, the HDR post pass), and the
// forward phases that the deferred path shares: forward-only opaque objects and transparency.
#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

std::uint32_t pipeline_key(SceneShader shader, SceneBlend blend, bool hdr, VkSampleCountFlagBits samples) {
    return static_cast<std::uint32_t>(samples) << 16 | static_cast<std::uint32_t>(shader) << 8 |
           static_cast<std::uint32_t>(blend) << 1 | (hdr ? 1u : 0u);
}

SceneBlend blend_for_mode(std::uint32_t material_mode) {
    switch (material_mode) {
        case 2:
            return SceneBlend::Fade; // scene::RenderingMode::Fade
        case 3:
            return SceneBlend::Premultiplied; // scene::RenderingMode::Transparent
        default:
            return SceneBlend::Opaque;
    }
}

} // namespace

VkPipeline Backend::Impl::scene_pipeline(SceneShader shader, SceneBlend blend, bool hdr,
                                         VkSampleCountFlagBits samples) {
    const std::uint32_t key = pipeline_key(shader, blend, hdr, samples);
    if (auto found = scene_pipelines.find(key); found != scene_pipelines.end()) return found->second->handle();

    PipelineDesc desc;
    desc.samples = samples;
    desc.layout = scene_layout;
    desc.color_formats = {hdr ? kHdrColorFormat : kOutputFormat};
    desc.depth_format = context->depth_stencil_format;
    desc.stencil_format = context->depth_stencil_format;
    switch (shader) {
        case SceneShader::ForwardBase:
        case SceneShader::ForwardAdd:
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = shader == SceneShader::ForwardBase ? "forward_base.frag" : "forward_add.frag";
            break;
        case SceneShader::Skybox:
            // The sky is drawn after opaque geometry, only where the depth buffer is still clear.
            desc.vertex_shader = "fullscreen.vert";
            desc.fragment_shader = "skybox.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_write = false;
            desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
            break;
    }
    const bool additive = shader == SceneShader::ForwardAdd;
    if (additive || blend != SceneBlend::Opaque) {
        // Additive passes and blended materials test against the depth the base pass (or the
        // opaque geometry) wrote and leave it alone.
        desc.depth_write = false;
        desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
        desc.blend = true;
        desc.src_color = blend == SceneBlend::Fade ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        desc.dst_color = additive                      ? VK_BLEND_FACTOR_ONE
                         : blend == SceneBlend::Opaque ? VK_BLEND_FACTOR_ZERO
                                                       : VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    }
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    scene_pipelines.emplace(key, &pipeline);
    return pipeline.handle();
}

VkSampleCountFlagBits Backend::Impl::supported_samples(int requested) const {
    const VkPhysicalDeviceLimits& limits = context->properties.limits;
    const VkSampleCountFlags counts = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts &
                                      limits.framebufferStencilSampleCounts;
    for (int s = 64; s > 1; s /= 2) {
        if (s <= requested && (counts & static_cast<VkSampleCountFlags>(s)))
            return static_cast<VkSampleCountFlagBits>(s);
    }
    return VK_SAMPLE_COUNT_1_BIT;
}

void Backend::Impl::ensure_msaa_targets(VkFormat color_format, VkSampleCountFlagBits samples) {
    const Image& c = targets.msaa_color;
    if (c && c.desc().format == color_format && c.desc().samples == samples &&
        c.desc().extent.width == targets.extent.width && c.desc().extent.height == targets.extent.height) {
        return;
    }
    // A frame in flight may still render into the old ones.
    FrameSlot& frame = frames[frame_index];
    if (targets.msaa_color) frame.retired.retire(std::move(targets.msaa_color));
    if (targets.msaa_depth) frame.retired.retire(std::move(targets.msaa_depth));
    ImageDesc color{color_format, targets.extent, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT};
    color.samples = samples;
    targets.msaa_color = Image(*context, color);
    ImageDesc depth{context->depth_stencil_format, targets.extent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                    VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT};
    depth.samples = samples;
    targets.msaa_depth = Image(*context, depth);
    name_targets();
}

void Backend::Impl::record_forward_pass(DrawRecorder& recorder, const render::PassPlan& pass, bool hdr,
                                        VkSampleCountFlagBits samples) {
    const render::FramePlan& plan = recorder.plan();
    if (pass.id == render::PassId::Skybox) {
        recorder.bind_pipeline(scene_pipeline(SceneShader::Skybox, SceneBlend::Opaque, hdr, samples));
        for (std::size_t i = 0; i < pass.draws.size(); ++i) recorder.draw_fullscreen();
        return;
    }
    for (const render::DrawCommand& draw : pass.draws) {
        if (draw.material >= plan.materials.size()) {
            throw Error("backend: a draw uses material " + std::to_string(draw.material) + " of " +
                        std::to_string(plan.materials.size()));
        }
        // Opaque passes ignore the material's blend mode; the transparent pass uses it.
        const SceneBlend blend = pass.id == render::PassId::Transparent
                                     ? blend_for_mode(plan.materials[draw.material].mode)
                                     : SceneBlend::Opaque;
        const SceneShader shader = draw.light == render::kNoLight ? SceneShader::ForwardBase : SceneShader::ForwardAdd;
        recorder.bind_pipeline(scene_pipeline(shader, blend, hdr, samples));
        recorder.bind_material_textures(draw.material);
        recorder.draw(pass, draw);
    }
}

void Backend::Impl::record_forward(VkCommandBuffer cmd, const FrameSlot& frame, const render::FramePlan& plan) {
    const bool has_post = plan.find_pass(render::PassId::Post) != nullptr;
    if (plan.hdr && !has_post) throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    const Image& scene_color = plan.hdr ? targets.hdr_color : targets.output;
    const VkImageAspectFlags depth_aspect = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    // MSAA (forward only, per tier): draw into multisampled colour and depth, resolve the colour
    // into the scene colour at the end of the pass. The device's nearest count at or below the
    // tier's is used (lavapipe offers 1 and 4).
    const VkSampleCountFlagBits samples = supported_samples(plan.msaa_samples);
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    if (msaa) {
        ensure_msaa_targets(scene_color.desc().format, samples);
        transition_image(cmd, targets.msaa_color.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                         VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        transition_image(
            cmd, targets.msaa_depth.handle(), depth_aspect, VK_IMAGE_LAYOUT_UNDEFINED,
            VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
            VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
            VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    }

    // Contents are cleared, so the old layout is UNDEFINED; the source scope covers the previous
    // frame's use of the same (shared) targets.
    transition_image(cmd, scene_color.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    transition_image(cmd, targets.depth.handle(), depth_aspect, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

    VkRenderingAttachmentInfo color = color_attachment(msaa ? targets.msaa_color.view() : scene_color.view(),
                                                       VK_ATTACHMENT_LOAD_OP_CLEAR, {{0.0f, 0.0f, 0.0f, 1.0f}});
    if (msaa) {
        color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE; // only the resolved image is kept
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = scene_color.view();
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    const VkRenderingAttachmentInfo depth = depth_stencil_attachment(
        msaa ? targets.msaa_depth : targets.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
        VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    std::optional<PassScope> scope(std::in_place, *this, cmd, "forward");
    begin_rendering(cmd, targets.extent, {&color, 1}, &depth, &depth);
    DrawRecorder recorder(*this, cmd, frame, plan);
    for (const render::PassPlan& pass : plan.passes) {
        switch (pass.id) {
            case render::PassId::ForwardBase:
            case render::PassId::ForwardAdd:
            case render::PassId::ForwardOpaque:
            case render::PassId::Transparent:
            case render::PassId::Skybox:
                record_forward_pass(recorder, pass, plan.hdr, samples);
                break;
            case render::PassId::Post:
                break; // resolved into the output after the scene pass ends
            default:
                throw Error("backend: the forward frame plan has a '" + std::string(render::pass_name(pass.id)) +
                            "' pass, which the forward path does not execute");
        }
    }
    vkCmdEndRendering(cmd);
    scope.reset();
    // Resolve the HDR colour into the 8-bit output. No tone mapping: values are clamped, as Unity's
    // built-in path shows an HDR camera without post-processing.
    if (has_post) record_post(cmd, post->handle(), frame.post_set, targets.hdr_color);
}

VkPipeline Backend::Impl::fxaa_post() {
    if (!fxaa_pipeline) fxaa_pipeline = &pipelines.get(*context, shaders, output_pass_desc("fxaa.frag"));
    return fxaa_pipeline->handle();
}

void Backend::Impl::record_post(VkCommandBuffer cmd, VkPipeline pipeline, VkDescriptorSet set, const Image& source) {
    const PassScope scope(*this, cmd, "post");
    transition_image(cmd, source.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    const VkRenderingAttachmentInfo out = color_attachment(targets.output.view(), VK_ATTACHMENT_LOAD_OP_DONT_CARE);
    begin_rendering(cmd, targets.extent, {&out, 1}, nullptr, nullptr);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, post_layout, 0, 1, &set, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    ++counters.pipeline_binds;
    counters.add_draw(1, 3, 1);
    vkCmdEndRendering(cmd);
}

} // namespace engine::vulkan
