// The pipeline library (pipeline_library.hpp): its families' lookups and hashes, and the
// descriptions of the forward, depth, tiled, output and environment pipelines (the deferred ones:
// deferred_pipelines.cpp).
#include "engine/vulkan/pipeline_library.hpp"

#include <array>
#include <atomic>
#include <type_traits>
#include <utility>

namespace engine::vulkan {
namespace {

// One odd constant per field position, the products summed, then mixed: the products are
// independent, so a key's fields hash side by side rather than one after another. A draw whose
// key is not the last one's pays the hash, and a chain of hash_combine steps over a scene key's
// eleven fields made that three times the old packed key's lookup.
constexpr std::array<std::uint64_t, 16> kFieldFactors = {
    0x9e3779b97f4a7c15ull, 0xc2b2ae3d27d4eb4full, 0x165667b19e3779f9ull, 0xd6e8feb86659fd93ull,
    0xa0761d6478bd642full, 0xe7037ed1a0b428dbull, 0x8ebc6af09c88c6e3ull, 0x589965cc75374cc3ull,
    0x1d8e4e27c47d124full, 0xbf58476d1ce4e5b9ull, 0x94d049bb133111ebull, 0x2545f4914f6cdd1dull,
    0xff51afd7ed558ccdull, 0xc4ceb9fe1a85ec53ull, 0x87c37b91114253d5ull, 0x4cf5ad432745937full};

template <class T>
std::uint64_t field_value(const T& field) {
    if constexpr (std::is_pointer_v<T>) {
        return reinterpret_cast<std::uintptr_t>(field);
    } else {
        return static_cast<std::uint64_t>(field);
    }
}

template <std::size_t... I, class... Fields>
std::size_t weighted_hash(std::index_sequence<I...>, const Fields&... fields) {
    std::uint64_t h = ((field_value(fields) * kFieldFactors[I]) + ... + 0);
    h ^= h >> 31; // the low bits, which pick the bucket, hear from every field
    h *= 0x7fb5d329728ea185ull;
    h ^= h >> 27;
    return static_cast<std::size_t>(h);
}

template <class... Fields>
std::size_t hash_fields(const Fields&... fields) {
    static_assert(sizeof...(Fields) <= kFieldFactors.size());
    return weighted_hash(std::index_sequence_for<Fields...>{}, fields...);
}

} // namespace

std::size_t PipelineKeyHash::operator()(const ScenePipelineKey& k) const {
    return hash_fields(k.format.brdf, k.format.hdr_format, k.format.ambient_harmonics, k.shader, k.blend, k.hdr,
                       k.samples, k.shadows, k.kernel, k.maps, k.sky_alone);
}
std::size_t PipelineKeyHash::operator()(const DeferredPipelineKey& k) const {
    return hash_fields(k.format.brdf, k.format.hdr_format, k.format.ambient_harmonics, k.shader, k.hdr, k.layout,
                       k.target, k.shadowed, k.cascades_here, k.kernel, k.reflections_here, k.maps, k.probe_weights,
                       k.view, k.reflections, k.lights);
}
std::size_t PipelineKeyHash::operator()(const DepthPipelineKey& k) const {
    return hash_fields(k.target, k.cutout, k.map_format);
}
std::size_t PipelineKeyHash::operator()(const TiledPipelineKey& k) const {
    return hash_fields(k.brdf, k.hdr_format, k.hdr, k.overdraw, k.layout);
}
std::size_t PipelineKeyHash::operator()(const OutputPipelineKey& k) const {
    return hash_fields(k.shader, k.slot, k.mip, k.layout);
}
std::size_t PipelineKeyHash::operator()(const EnvironmentPipelineKey& k) const {
    return hash_fields(k.shader, k.layout);
}

void PipelineLibrary::attach(Context& context, ShaderStore& shaders, const PipelineDevice& device) {
    context_ = &context;
    shaders_ = &shaders;
    device_ = device;
}

Pipeline& PipelineLibrary::build(const PipelineDesc& desc) {
    if (!context_) throw Error("pipeline library: a pipeline asked for before attach()");
    return cache_.get(*context_, *shaders_, desc);
}

std::size_t PipelineLibrary::new_feature_family() {
    static std::atomic<std::size_t> families{0};
    return families++;
}

PipelineDesc fullscreen_output_desc(const char* fragment_shader, VkPipelineLayout layout) {
    PipelineDesc desc;
    desc.vertex_shader = "fullscreen.vert";
    desc.fragment_shader = fragment_shader;
    desc.layout = layout;
    desc.color_formats = {kOutputFormat};
    desc.mesh_vertices = false;
    desc.cull = VK_CULL_MODE_NONE;
    desc.depth_test = false;
    desc.depth_write = false;
    return desc;
}

PipelineDesc describe(const ScenePipelineKey& key, const PipelineDevice& device) {
    PipelineDesc desc;
    desc.samples = key.samples;
    desc.layout = device.scene_layout;
    desc.color_formats = {key.hdr ? key.format.hdr_format : kOutputFormat};
    desc.depth_format = device.depth_stencil_format;
    desc.stencil_format = device.depth_stencil_format;
    // Unity's default ZTest, LEqual: the deferred path's forward-only objects meet the depths their
    // own depth pass wrote (for the screen-space shadows) and still draw.
    desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    const bool additive = key.shader == SceneShader::ForwardAdd;
    switch (key.shader) {
        case SceneShader::ForwardBase:
        case SceneShader::ForwardAdd:
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = additive ? "forward_add.frag" : "forward_base.frag";
            // The SHADOWS and shadows.glsl's SHADOW_KERNEL the light needs (the base pass's main
            // light: only when it samples the cascades itself).
            desc.constants.set(SpecConstant::SHADOWS, static_cast<std::uint32_t>(key.shadows))
                .set(SpecConstant::SHADOW_KERNEL, additive || key.shadows == LightShadows::Cascades ? key.kernel : 0u)
                .set(SpecConstant::BRDF, key.format.brdf)
                .set(SpecConstant::MATERIAL_MAPS, key.maps & kAllMaterialMaps)
                .set(SpecConstant::AMBIENT_HARMONICS, key.format.ambient_harmonics);
            break;
        case SceneShader::Skybox:
            // The sky is drawn after opaque geometry, only where the depth buffer is still clear.
            desc.vertex_shader = "skybox.vert";
            desc.fragment_shader = "skybox.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_write = false;
            desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
            desc.depth_test = !key.sky_alone;
            break;
    }
    if (additive || key.blend != SceneBlend::Opaque) {
        // Additive passes and blended materials test against the depth the base pass (or the
        // opaque geometry) wrote and leave it alone.
        desc.depth_write = false;
        desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
        desc.blend = true;
        desc.src_color = key.blend == SceneBlend::Fade ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        desc.dst_color = additive                          ? VK_BLEND_FACTOR_ONE
                         : key.blend == SceneBlend::Opaque ? VK_BLEND_FACTOR_ZERO
                                                           : VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    }
    return desc;
}

PipelineDesc describe(const DepthPipelineKey& key, const PipelineDevice& device) {
    const bool distance = key.target == DepthTarget::DistanceMap;
    PipelineDesc desc;
    desc.layout = device.scene_layout;
    desc.vertex_shader = "depth_caster.vert";
    desc.fragment_shader = key.cutout || distance ? "depth_caster.frag" : "";
    desc.constants.set(SpecConstant::CUTOUT, key.cutout).set(SpecConstant::STORES_DISTANCE, distance);
    if (key.target == DepthTarget::Camera) {
        desc.depth_format = device.depth_stencil_format;
        desc.stencil_format = device.depth_stencil_format;
    } else {
        desc.depth_format = key.map_format;
    }
    desc.depth_compare = VK_COMPARE_OP_LESS;
    // A cascade keeps the casters between it and the light, flattened onto its near plane.
    desc.depth_clamp = key.target == DepthTarget::ClampedMap && device.depth_clamp;
    return desc;
}

PipelineDesc describe(const TiledPipelineKey& key, const PipelineDevice& device) {
    PipelineDesc desc;
    desc.compute_shader = key.overdraw                                          ? "tiled_lighting_overdraw.comp"
                          : key.hdr && key.hdr_format == kCompactHdrColorFormat ? "tiled_lighting_hdr_compact.comp"
                          : key.hdr                                             ? "tiled_lighting_hdr.comp"
                                                                                : "tiled_lighting_ldr.comp";
    desc.layout = key.layout;
    // LDR: the light volumes' blend rounds each light's product to the buffer's codes as the
    // device does, and the tiled shader rounds the same way (DeviceQuirks::blend_rounds_up).
    desc.constants.set(SpecConstant::BLEND_ROUNDS_UP, device.blend_rounds_up).set(SpecConstant::BRDF, key.brdf);
    return desc;
}

PipelineDesc describe(const OutputPipelineKey& key, const PipelineDevice&) {
    switch (key.shader) {
        case OutputShader::Post:
            return fullscreen_output_desc("post.frag", key.layout);
        case OutputShader::Fxaa:
            return fullscreen_output_desc("fxaa.frag", key.layout);
        case OutputShader::ShownMap:
            return fullscreen_output_desc("show_map.frag", key.layout);
        case OutputShader::ShownCube:
            break;
    }
    PipelineDesc desc = fullscreen_output_desc("show_cube.frag", key.layout);
    desc.constants.set(SpecConstant::SLOT, key.slot).set(SpecConstant::MIP, key.mip);
    return desc;
}

PipelineDesc describe(const EnvironmentPipelineKey& key, const PipelineDevice&) {
    PipelineDesc desc = fullscreen_output_desc(
        key.shader == EnvironmentShader::SkyCube ? "sky_cube.frag" : "prefilter.frag", key.layout);
    desc.color_formats = {kEnvironmentFormat};
    // The prefilter's GGX samples per texel.
    if (key.shader == EnvironmentShader::Prefilter) desc.constants.set(SpecConstant::SAMPLES, kPrefilterSamples);
    return desc;
}

} // namespace engine::vulkan
