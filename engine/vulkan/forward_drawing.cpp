// The forward draws: forward base and additive passes, the sky, and the forward phases the
// deferred path shares (forward-only opaque objects, transparency), with the library's scene
// pipelines (pipeline_library.cpp describes them).
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {
namespace {

// What a draw's light shadows with, into its key: an additive draw's light by its kind and filter
// kernel; a base draw's main light only when it samples the cascades itself. Without the
// screen-space pass a directional light's cascades are sampled by the draw, and then only for
// materials that receive shadows (Fade and Transparent ones do not), so their draws run no taps.
void add_shadows(const render::FramePlan& plan, const render::DrawCommand& draw, ScenePipelineKey& key) {
    const bool receives = plan.materials[draw.material].mode < 2;
    if (key.shader == SceneShader::ForwardBase) {
        if (plan.screen_space_shadows || plan.main_light_shadow_kernel == 0 || !receives) return;
        key.shadows = LightShadows::Cascades;
        key.kernel = plan.main_light_shadow_kernel;
        return;
    }
    const render::LightInfo& light = plan.light_info[draw.light];
    if (light.shadow_kernel == 0) return;
    if (light.kind != render::LightKind::Directional) {
        key.shadows = LightShadows::Maps;
    } else if (plan.screen_space_shadows) {
        key.shadows = LightShadows::ScreenSpace;
    } else if (receives) {
        key.shadows = LightShadows::Cascades;
    } else {
        return;
    }
    key.kernel = light.shadow_kernel;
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

void record_forward_draws(PassRecording& rec, const render::PassPlan& pass, VkSampleCountFlagBits samples) {
    const render::FramePlan& plan = rec.plan;
    const bool hdr = plan.hdr;
    DrawRecorder& recorder = rec.draws;
    recorder.bind_view(pass.view);
    PipelineLibrary& pipelines = rec.backend.pipelines;
    if (pass.id == render::PassId::Skybox) {
        recorder.bind_pipeline(pipelines.scene({.format = rec.frame.format,
                                                .shader = SceneShader::Skybox,
                                                .hdr = hdr,
                                                .samples = samples,
                                                .sky_alone = sky_alone(plan)}));
        for (std::size_t i = 0; i < pass.draws.size(); ++i) recorder.draw_fullscreen();
        return;
    }
    for (const render::DrawCommand& draw : pass.draws) {
        // Opaque passes ignore the material's blend mode; the transparent pass uses it.
        const SceneBlend blend = pass.id == render::PassId::Transparent
                                     ? blend_for_mode(plan.materials[draw.material].mode)
                                     : SceneBlend::Opaque;
        ScenePipelineKey key{
            .format = rec.frame.format,
            .shader = draw.light == render::kNoLight ? SceneShader::ForwardBase : SceneShader::ForwardAdd,
            .blend = blend,
            .hdr = hdr,
            .samples = samples,
            .maps = material_maps(plan.materials[draw.material])};
        add_shadows(plan, draw, key);
        recorder.bind_pipeline(pipelines.scene(key));
        recorder.bind_material_textures(draw.material);
        recorder.draw(pass, draw);
    }
}

void record_output_pass(PassRecording& rec, VkPipeline pipeline) {
    rec.draws.bind_pipeline(pipeline);
    rec.draws.draw_fullscreen();
}

} // namespace engine::vulkan
