// The deferred path's pipelines (G-buffer, light volumes, the sky's reflection, final decode, debug
// views, the screen-space shadows) as descriptions of their keys (pipeline_library.hpp), made on
// first use for the layout of the pass that asks (features/*.cpp).
#include "engine/vulkan/pipeline_library.hpp"

namespace engine::vulkan {
namespace {

// What deferred_light.frag writes (its OUTPUT specialization constant).
enum LightOutput : std::uint32_t { kHdrRadiance = 0, kLdrEncoded = 1, kOverdrawCount = 2 };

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

PipelineDesc describe(const DeferredPipelineKey& key, const PipelineDevice& device) {
    const DeferredShader shader = key.shader;
    const bool hdr = key.hdr;
    const VkPipelineLayout layout = key.layout;
    const VkFormat light_buffer = hdr ? key.format.hdr_format : kLdrLightFormat;
    const std::uint32_t brdf = key.format.brdf;
    const bool overdraw = key.target == LightTarget::Overdraw;
    const std::uint32_t kernel = key.kernel; // 0 unless the shadows' filter is known
    PipelineDesc desc;
    desc.layout = layout;
    desc.depth_format = device.depth_stencil_format;
    desc.stencil_format = device.depth_stencil_format;
    desc.depth_write = false;
    desc.color_formats = {overdraw ? kOverdrawFormat : light_buffer};
    auto light_blend = [&, fragment_shader = shader == DeferredShader::ReflectionsToLight ? "deferred_reflections.frag"
                                                                                          : "deferred_light.frag"] {
        desc.fragment_shader = fragment_shader;
        // deferred_light.frag's SHADOWS: directional lights read the screen-space shadows (or
        // sample their cascades where the plan has none), volumes their maps.
        const LightShadows directional = key.cascades_here ? LightShadows::Cascades : LightShadows::ScreenSpace;
        const LightShadows shadows = !key.shadowed                                ? LightShadows::None
                                     : shader == DeferredShader::LightDirectional ? directional
                                                                                  : LightShadows::Maps;
        desc.constants.set(SpecConstant::OUTPUT, overdraw ? kOverdrawCount
                                                 : hdr    ? kHdrRadiance
                                                          : kLdrEncoded)
            .set(SpecConstant::SHADOWS, static_cast<std::uint32_t>(shadows))
            .set(SpecConstant::SHADOW_KERNEL, kernel)
            .set(SpecConstant::BRDF, brdf);
        desc.blend = true;
        // LDR: RT3 holds exp2(-sum) and each light multiplies in exp2(-light); HDR adds.
        desc.src_color = !overdraw && !hdr ? VK_BLEND_FACTOR_DST_COLOR : VK_BLEND_FACTOR_ONE;
        desc.dst_color = !overdraw && !hdr ? VK_BLEND_FACTOR_ZERO : VK_BLEND_FACTOR_ONE;
    };
    // A full-screen pass that reads its inputs as textures and tests no depth (debug views, the
    // screen-space shadows): the output passes' description, with the deferred inputs' layout.
    const auto fullscreen_without_depth = [&](const char* fragment_shader, VkFormat format) {
        desc = fullscreen_output_desc(fragment_shader, layout);
        desc.color_formats = {format};
    };
    // A full-screen triangle at the far plane: GREATER passes exactly where geometry was drawn.
    const auto where_drawn = [&](const char* vertex_shader, const char* fragment_shader) {
        desc.vertex_shader = vertex_shader;
        desc.fragment_shader = fragment_shader;
        desc.mesh_vertices = false;
        desc.cull = VK_CULL_MODE_NONE;
        desc.depth_compare = VK_COMPARE_OP_GREATER;
    };
    // Volumes whose back faces pass the far plane would lose them to clipping (and leave the
    // geometry inside unlit); clamping keeps them, at depth 1.
    const bool clamp = device.depth_clamp;
    switch (shader) {
        case DeferredShader::GBuffer:
            // The forward vertex shader and material sampling, so both paths see the same surface.
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = "gbuffer.frag";
            desc.color_formats = {kAlbedoFormat, kSpecularFormat, kNormalFormat, light_buffer};
            desc.depth_write = true;
            desc.depth_compare = VK_COMPARE_OP_LESS;
            desc.constants.set(SpecConstant::LDR_ENCODED, !hdr)
                .set(SpecConstant::REFLECTIONS_HERE, key.reflections_here)
                .set(SpecConstant::BRDF, brdf)
                .set(SpecConstant::MATERIAL_MAPS, key.maps & kAllMaterialMaps)
                .set(SpecConstant::AMBIENT_HARMONICS, key.format.ambient_harmonics);
            break;
        case DeferredShader::LightStencil:
        case DeferredShader::LightStencilReset:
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
            // The reset: the same fragments fail the same depth test, and each zeroes what it counted.
            if (shader == DeferredShader::LightStencilReset)
                desc.stencil_front = desc.stencil_back = stencil_state(VK_STENCIL_OP_ZERO, VK_COMPARE_OP_ALWAYS, 0xFF);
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
            if (shader == DeferredShader::ReflectionsToLight) {
                desc.constants = SpecConstants{}
                                     .set(SpecConstant::OUTPUT, hdr ? kHdrRadiance : kLdrEncoded)
                                     .set(SpecConstant::STAGE, 2u)
                                     .set(SpecConstant::WEIGHTS, false)
                                     .set(SpecConstant::BRDF, brdf);
            }
            break;
        case DeferredShader::SkyReflection:
            // The sky's map over every pixel where geometry was drawn, into the reflection buffer.
            where_drawn("reflections_fullscreen.vert", "deferred_reflections.frag");
            desc.color_formats = {kHdrColorFormat};
            desc.constants.set(SpecConstant::OUTPUT, kHdrRadiance)
                .set(SpecConstant::STAGE, 0u)
                .set(SpecConstant::WEIGHTS, key.probe_weights);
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
            // The alpha gathers what the boxes cover, 1 - prod(1 - weight): the composite reflects
            // the sky in the rest (Unity's layout draws the sky first, at alpha 1, and reads no alpha).
            desc.attachment_blends = {{.blend = true,
                                       .src_color = VK_BLEND_FACTOR_SRC_ALPHA,
                                       .dst_color = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                       .src_alpha = VK_BLEND_FACTOR_ONE,
                                       .dst_alpha = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA}};
            desc.constants.set(SpecConstant::OUTPUT, kHdrRadiance)
                .set(SpecConstant::STAGE, 1u)
                .set(SpecConstant::WEIGHTS, key.probe_weights);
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
            desc.constants.set(SpecConstant::SHADOW_KERNEL, kernel);
            break;
        case DeferredShader::Final:
            where_drawn("fullscreen.vert", "deferred_final.frag");
            desc.color_formats = {kOutputFormat};
            break;
        case DeferredShader::Composite:
            // Full screen where geometry was drawn: HDR in the light pass, added to RT3 like a
            // light; LDR in a pass of its own, into the output, RT3 decoded.
            where_drawn("deferred_composite.vert", "deferred_composite.frag");
            desc.color_formats = {hdr ? light_buffer : kOutputFormat};
            desc.blend = hdr;
            desc.dst_color = hdr ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_ZERO;
            desc.constants.set(SpecConstant::OUTPUT, hdr ? kHdrRadiance : kLdrEncoded)
                .set(SpecConstant::STAGE, static_cast<std::uint32_t>(key.reflections))
                .set(SpecConstant::LIGHTS, key.lights)
                .set(SpecConstant::SHADOWS, static_cast<std::uint32_t>(!key.shadowed       ? LightShadows::None
                                                                       : key.cascades_here ? LightShadows::Cascades
                                                                                           : LightShadows::ScreenSpace))
                .set(SpecConstant::SHADOW_KERNEL, kernel)
                .set(SpecConstant::BRDF, brdf);
            break;
        case DeferredShader::Debug:
            fullscreen_without_depth("deferred_debug.frag", kOutputFormat);
            desc.constants.set(SpecConstant::VIEW, key.view).set(SpecConstant::LDR_ENCODED, !hdr);
            break;
    }
    return desc;
}

} // namespace engine::vulkan
