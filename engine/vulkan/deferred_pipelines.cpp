// The deferred path's pipelines (G-buffer, light volumes, the sky's reflection, final decode, debug
// views, the screen-space shadows, the tiled lighting), made on first use for the layout of the
// pass that asks (features/*.cpp).
#include <array>
#include <string_view>

#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

// What deferred_light.frag writes (its OUTPUT specialization constant).
enum LightOutput : std::uint32_t { kHdrRadiance = 0, kLdrEncoded = 1, kOverdrawCount = 2 };

std::uint64_t deferred_key(DeferredShader shader, bool hdr, std::uint32_t variant) {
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

} // namespace

VkPipeline Backend::Impl::deferred_pipeline(const PipelineFormat& format, DeferredShader shader, bool hdr,
                                            std::uint32_t variant, VkPipelineLayout layout) {
    const std::pair key{deferred_key(shader, hdr, variant) | format.key(), layout};
    if (auto found = deferred_pipelines.find(key); found != deferred_pipelines.end()) return found->second->handle();

    const VkFormat light_buffer = hdr ? format.hdr_format : kLdrLightFormat;
    const std::uint32_t brdf = format.brdf;
    const bool overdraw = (variant & 1u) == static_cast<std::uint32_t>(LightTarget::Overdraw);
    const bool shadowed = (variant & kShadowedLight) != 0;
    const std::uint32_t kernel = shadow_kernel_of(variant); // 0 unless the shadows' filter is known
    PipelineDesc desc;
    desc.layout = layout;
    desc.depth_format = context->depth_stencil_format;
    desc.stencil_format = context->depth_stencil_format;
    desc.depth_write = false;
    desc.color_formats = {overdraw ? kOverdrawFormat : light_buffer};
    auto light_blend = [&, fragment_shader = shader == DeferredShader::ReflectionsToLight ? "deferred_reflections.frag"
                                                                                          : "deferred_light.frag"] {
        desc.fragment_shader = fragment_shader;
        // deferred_light.frag's SHADOWS: directional lights read the screen-space shadows, volumes their maps.
        const std::uint32_t shadows = !shadowed ? 0u : shader == DeferredShader::LightDirectional ? 1u : 2u;
        desc.fragment_constants = {overdraw ? kOverdrawCount : hdr ? kHdrRadiance : kLdrEncoded, shadows, kernel, brdf};
        desc.blend = true;
        // LDR: RT3 holds exp2(-sum) and each light multiplies in exp2(-light); HDR adds.
        desc.src_color = !overdraw && !hdr ? VK_BLEND_FACTOR_DST_COLOR : VK_BLEND_FACTOR_ONE;
        desc.dst_color = !overdraw && !hdr ? VK_BLEND_FACTOR_ZERO : VK_BLEND_FACTOR_ONE;
    };
    // A full-screen pass that reads its inputs as textures and tests no depth (debug views, the
    // screen-space shadows): the output passes' description, with the deferred inputs' layout.
    const auto fullscreen_without_depth = [&](const char* fragment_shader, VkFormat format) {
        desc = output_pass_desc(fragment_shader, layout);
        desc.color_formats = {format};
    };
    // Volumes whose back faces pass the far plane would lose them to clipping (and leave the
    // geometry inside unlit); clamping keeps them, at depth 1.
    const bool clamp = context->depth_clamp;
    switch (shader) {
        case DeferredShader::GBuffer:
            // The forward vertex shader and material sampling, so both paths see the same surface.
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = "gbuffer.frag";
            desc.color_formats = {kAlbedoFormat, kSpecularFormat, kNormalFormat, light_buffer};
            desc.depth_write = true;
            desc.depth_compare = VK_COMPARE_OP_LESS;
            // variant: bit 0 reflections here ("no support"), bits 1-4 the material's maps.
            desc.fragment_constants = {hdr ? 0u : 1u, variant & 1u, 0u,
                                       brdf,          variant >> 1, format.ambient_harmonics ? 1u : 0u};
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
        case DeferredShader::ReflectionsToLight:
            // Full screen at the far plane: GREATER passes exactly where geometry was drawn. The
            // reflection buffer is blended into RT3 like a light; it reads no light instance.
            desc.vertex_shader = shader == DeferredShader::ReflectionsToLight ? "reflections_fullscreen.vert"
                                                                              : "deferred_light_fullscreen.vert";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_compare = VK_COMPARE_OP_GREATER;
            light_blend();
            if (shader == DeferredShader::ReflectionsToLight) desc.fragment_constants = {hdr ? 0u : 1u, 2u, 0u, brdf};
            break;
        case DeferredShader::SkyReflection:
            // The sky's map over every pixel where geometry was drawn, into the reflection buffer.
            desc.vertex_shader = "reflections_fullscreen.vert";
            desc.fragment_shader = "deferred_reflections.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_compare = VK_COMPARE_OP_GREATER;
            desc.color_formats = {kHdrColorFormat};
            desc.fragment_constants = {0u, 0u, variant}; // variant 1: the probe-weights view
            break;
        case DeferredShader::ProbeReflection:
            // A probe's box, back faces at or behind the geometry (depth clamped past the far
            // plane, as the light volumes): a camera inside the box still sees them. Blended over
            // what the sky and earlier boxes wrote by the probe's weight (its alpha).
            desc.vertex_shader = "probe_box.vert";
            desc.fragment_shader = "deferred_reflections.frag";
            desc.cull = VK_CULL_MODE_FRONT_BIT;
            desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
            desc.depth_clamp = clamp;
            desc.color_formats = {kHdrColorFormat};
            desc.blend = true;
            desc.src_color = VK_BLEND_FACTOR_SRC_ALPHA;
            desc.dst_color = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            desc.fragment_constants = {0u, 1u, variant};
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
        case DeferredShader::ScreenShadows:
            fullscreen_without_depth("screen_shadows.frag", kScreenShadowFormat);
            desc.fragment_constants = {0u, 0u, kernel};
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
            fullscreen_without_depth("deferred_debug.frag", kOutputFormat);
            desc.fragment_constants = {variant, hdr ? 0u : 1u};
            break;
    }
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    deferred_pipelines.emplace(key, &pipeline);
    return pipeline.handle();
}

VkPipeline Backend::Impl::tiled_pipeline(const PipelineFormat& format, bool hdr, bool overdraw,
                                         VkPipelineLayout layout) {
    // As the other families: remembered under a small key, so a frame builds no description.
    const std::pair key{format.key() | (overdraw ? 2u : 0u) | (hdr ? 1u : 0u), layout};
    if (auto found = tiled_pipelines.find(key); found != tiled_pipelines.end()) return found->second->handle();
    PipelineDesc desc;
    desc.compute_shader = overdraw                                             ? "tiled_lighting_overdraw.comp"
                          : hdr && format.hdr_format == kCompactHdrColorFormat ? "tiled_lighting_hdr_compact.comp"
                          : hdr                                                ? "tiled_lighting_hdr.comp"
                                                                               : "tiled_lighting_ldr.comp";
    desc.layout = layout;
    // LDR: the light volumes' blend rounds each light's product to the buffer's codes as the
    // device does, and the tiled shader rounds the same way (DeviceQuirks::blend_rounds_up).
    desc.fragment_constants = {caps.quirks.blend_rounds_up ? 1u : 0u, 0u, 0u, format.brdf};
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    tiled_pipelines.emplace(key, &pipeline);
    return pipeline.handle();
}

} // namespace engine::vulkan
