// The forward pipelines and their draws: forward base and additive passes, the sky, and the forward
// phases the deferred path shares (forward-only opaque objects, transparency).
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {
namespace {

std::uint64_t pipeline_key(SceneShader shader, SceneBlend blend, bool hdr, VkSampleCountFlagBits samples,
                           std::uint32_t shadows) {
    return shadows << 24 | static_cast<std::uint32_t>(samples) << 16 | static_cast<std::uint32_t>(shader) << 8 |
           static_cast<std::uint32_t>(blend) << 1 | (hdr ? 1u : 0u);
}

// What an additive draw's light shadows with: its kind and kernel (scene_pipeline's `shadows`).
std::uint32_t add_shadows(const render::FramePlan& plan, const render::DrawCommand& draw) {
    const render::LightInfo& light = plan.light_info[draw.light];
    if (light.shadow_kernel == 0) return 0;
    // A directional light reads the screen-space texture, the others their maps.
    const std::uint32_t kind = light.kind == render::LightKind::Directional ? 1u : 2u;
    return kind | shadow_kernel_variant(light.shadow_kernel);
}

// Whether the camera's passes before the sky drew nothing (an empty scene): its every pixel is sky.
bool sky_alone(const render::FramePlan& plan) {
    for (const render::PassPlan& pass : plan.passes) {
        if (pass.view != 0) continue;
        if (pass.id == render::PassId::Skybox) return true;
        const bool writes_depth = pass.id == render::PassId::GBuffer || pass.id == render::PassId::Depth ||
                                  pass.id == render::PassId::ForwardBase || pass.id == render::PassId::ForwardAdd;
        if (writes_depth && !pass.draws.empty()) return false;
    }
    return true;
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

std::uint32_t material_maps(const render::MaterialGpu& material) {
    return (material.albedo_texture != render::kWhiteTexture ? 1u : 0u) |
           (material.normal_texture != render::kFlatNormalTexture ? 2u : 0u) |
           (material.occlusion_texture != render::kWhiteTexture ? 4u : 0u) |
           (material.emission_texture != render::kWhiteTexture ? 8u : 0u);
}

VkPipeline Backend::Impl::scene_pipeline(const PipelineFormat& format, SceneShader shader, SceneBlend blend, bool hdr,
                                         VkSampleCountFlagBits samples, std::uint32_t shadows, std::uint32_t maps) {
    const std::uint64_t key =
        pipeline_key(shader, blend, hdr, samples, shadows) | format.key() | std::uint64_t(maps & 0xF) << 36;
    if (auto found = scene_pipelines.find(key); found != scene_pipelines.end()) return found->second->handle();

    PipelineDesc desc;
    desc.samples = samples;
    desc.layout = scene_layout;
    desc.color_formats = {hdr ? format.hdr_format : kOutputFormat};
    desc.depth_format = context->depth_stencil_format;
    desc.stencil_format = context->depth_stencil_format;
    // Unity's default ZTest, LEqual: the deferred path's forward-only objects meet the depths their
    // own depth pass wrote (for the screen-space shadows) and still draw.
    desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    switch (shader) {
        case SceneShader::ForwardBase:
        case SceneShader::ForwardAdd:
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = shader == SceneShader::ForwardBase ? "forward_base.frag" : "forward_add.frag";
            // forward_add.frag's SHADOWS and shadows.glsl's SHADOW_KERNEL, as the light needs.
            desc.fragment_constants = {0u,
                                       shader == SceneShader::ForwardAdd ? shadows & 3u : 0u,
                                       shader == SceneShader::ForwardAdd ? shadow_kernel_of(shadows) : 0u,
                                       format.brdf,
                                       maps & 0xF,
                                       format.ambient_harmonics ? 1u : 0u};
            break;
        case SceneShader::Skybox:
            // The sky is drawn after opaque geometry, only where the depth buffer is still clear.
            desc.vertex_shader = "skybox.vert";
            desc.fragment_shader = "skybox.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_write = false;
            desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
            // `shadows` 1: nothing was drawn before the sky (sky_alone): no depth to test, and
            // lavapipe's depth test alone costs 1.5 ms a 1280x720 frame.
            desc.depth_test = shadows != 1u;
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

void record_forward_draws(PassRecording& rec, const render::PassPlan& pass, VkSampleCountFlagBits samples) {
    const render::FramePlan& plan = rec.plan;
    const bool hdr = plan.hdr;
    DrawRecorder& recorder = rec.draws;
    recorder.bind_view(pass.view);
    if (pass.id == render::PassId::Skybox) {
        recorder.bind_pipeline(rec.backend.scene_pipeline(rec.frame.format, SceneShader::Skybox, SceneBlend::Opaque,
                                                          hdr, samples, sky_alone(plan) ? 1u : 0u));
        for (std::size_t i = 0; i < pass.draws.size(); ++i) recorder.draw_fullscreen();
        return;
    }
    for (const render::DrawCommand& draw : pass.draws) {
        // Opaque passes ignore the material's blend mode; the transparent pass uses it.
        const SceneBlend blend = pass.id == render::PassId::Transparent
                                     ? blend_for_mode(plan.materials[draw.material].mode)
                                     : SceneBlend::Opaque;
        const SceneShader shader = draw.light == render::kNoLight ? SceneShader::ForwardBase : SceneShader::ForwardAdd;
        const std::uint32_t shadows = shader == SceneShader::ForwardAdd ? add_shadows(plan, draw) : 0u;
        recorder.bind_pipeline(rec.backend.scene_pipeline(rec.frame.format, shader, blend, hdr, samples, shadows,
                                                          material_maps(plan.materials[draw.material])));
        recorder.bind_material_textures(draw.material);
        recorder.draw(pass, draw);
    }
}

void record_output_pass(PassRecording& rec, VkPipeline pipeline) {
    rec.draws.bind_pipeline(pipeline);
    rec.draws.draw_fullscreen();
}

} // namespace engine::vulkan
