#pragma once
// Internal to engine/vulkan: the backend's pipelines. One PipelineLibrary owns the PipelineCache
// (every pipeline by its whole PipelineDesc) and hands pipelines out by typed keys: a struct per
// family of named fields (the shader, the blend, the formats, the layout where the pass's layout
// is part of it), and a describe() per family that turns a key into its PipelineDesc. A family
// remembers which cached pipeline each key got, so a draw builds no description, and the last
// key it was asked for, so the draws of a sorted pass that share a pipeline cost one comparison.
//   pipeline_library.cpp    the library, the keys' hashes, the forward, depth, tiled, output and
//                           environment descriptions
//   deferred_pipelines.cpp  the deferred descriptions
// A feature (features/*.cpp) adds pipelines of its own through feature(): its key is a struct of
// its own (its type is the family), described by a callback the first time.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/vulkan/formats.hpp"
#include "engine/vulkan/pipelines.hpp"

namespace engine::vulkan {

// What the lit pipelines of one recorded plan are made for, besides their pass's layout: the
// Standard shader's BRDF (1..3, lighting.glsl's BRDF), the HDR scene colour's format, and whether
// the ambient has more than its constant term (frame.glsl's AMBIENT_HARMONICS). Part of their keys.
struct PipelineFormat {
    std::uint32_t brdf = 1;
    VkFormat hdr_format = kHdrColorFormat;
    bool ambient_harmonics = true;
    bool operator==(const PipelineFormat&) const = default;
};

// forward_surface.glsl's MATERIAL_MAPS: the maps a material's draw samples (bit 0 albedo, 1
// normal, 2 occlusion, 3 emission); a map left out is its default's constant.
inline constexpr std::uint32_t kAllMaterialMaps = 0xF;

// A light's shadows, as forward_add.frag's and deferred_light.frag's SHADOWS read them: a
// directional light's screen-space texture, a spot or point light's maps, or a directional
// light's cascades sampled by the shading pass itself (plans without screen-space shadows; also
// forward_base.frag's main light).
enum class LightShadows : std::uint8_t { None = 0, ScreenSpace = 1, Maps = 2, Cascades = 3 };

// The forward passes and the sky (forward_drawing.cpp), in the scene layout.
enum class SceneShader : std::uint8_t { ForwardBase, ForwardAdd, Skybox };
enum class SceneBlend : std::uint8_t { Opaque, Fade, Premultiplied };
struct ScenePipelineKey {
    PipelineFormat format;
    SceneShader shader = SceneShader::ForwardBase;
    SceneBlend blend = SceneBlend::Opaque;
    bool hdr = false; // into the HDR scene colour (format.hdr_format), else the output
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    // ForwardAdd: its light's; ForwardBase: Cascades when it samples the main light's cascades
    // itself, else None (it reads the screen-space layer the frame names, if any).
    LightShadows shadows = LightShadows::None;
    std::uint32_t kernel = 0;              // ForwardAdd, ForwardBase: the shadows' filter (SHADOW_KERNEL; 0: unknown)
    std::uint32_t maps = kAllMaterialMaps; // ForwardBase, ForwardAdd: MATERIAL_MAPS (material_maps)
    // Skybox: nothing was drawn before the sky (an empty scene): no depth to test, and lavapipe's
    // depth test alone costs 1.5 ms a 1280x720 frame.
    bool sky_alone = false;
    bool operator==(const ScenePipelineKey&) const = default;
};

// The deferred pipelines (deferred_pipelines.cpp), made for the layout of the pass that asks.
enum class DeferredShader : std::uint8_t {
    GBuffer,            // forward.vert + gbuffer.frag into RT0..RT3
    LightStencil,       // volume, colour off: z-fail count of the geometry inside the volumes
    LightStencilReset,  // the same volumes again: the stencil their count changed back to zero
    LightDirectional,   // full-screen, only where geometry was drawn
    LightVolume,        // volume back faces, no stencil (volumes that cross the near plane)
    LightVolumeMarked,  // volume back faces where the stencil pass marked geometry
    SkyReflection,      // full-screen, only where geometry was drawn: the sky's reflection into the reflection buffer
    ProbeReflection,    // a probe's box (back faces behind the geometry), blended over the reflection buffer
    ReflectionsToLight, // full-screen, where geometry was drawn: the reflection buffer into RT3
    ScreenShadows,      // full-screen: a directional light's shadow term from the depth (screen_shadows.frag)
    Final,              // LDR: decode the light buffer into the output
    Composite,          // DeferredPasses::Fused: reflections, a directional light (and in LDR the decode) in one draw
    Debug,              // a G-buffer target made visible
};
// Where the light pipelines (and the stencil pass before them) draw: RT3, or the light-overdraw
// view's count target.
enum class LightTarget : std::uint8_t { LightBuffer, Overdraw };
// What the composite (DeferredShader::Composite) reflects: nothing (no reflections, or the G-buffer
// pass reflected them), the sky's map alone, or the probe boxes' reflection buffer over the sky's.
enum class CompositeReflections : std::uint8_t { None, Sky, BoxesOverSky };
struct DeferredPipelineKey {
    PipelineFormat format;
    DeferredShader shader = DeferredShader::GBuffer;
    bool hdr = false;
    VkPipelineLayout layout = VK_NULL_HANDLE;      // the pass's (its declarations' sets)
    LightTarget target = LightTarget::LightBuffer; // the light and stencil pipelines
    bool shadowed = false;                         // the lights: the batch's one light casts shadows
    bool cascades_here = false;    // LightDirectional, Composite, shadowed: samples its cascades (no screen-space pass)
    std::uint32_t kernel = 0;      // shadowed lights, ScreenShadows: SHADOW_KERNEL (0: unknown)
    bool reflections_here = false; // GBuffer: deferred reflections "no support", the sky reflected here
    std::uint32_t maps = kAllMaterialMaps; // GBuffer: MATERIAL_MAPS
    bool probe_weights = false;            // SkyReflection, ProbeReflection: the probe-weights view
    std::uint32_t view = 0;                // Debug: the render::DebugView shown
    CompositeReflections reflections = CompositeReflections::None; // Composite: what it reflects
    std::uint32_t lights = 0; // Composite: the directional lights it adds (the draw's instances, <= kCompositeLights)
    bool operator==(const DeferredPipelineKey&) const = default;
};

// Where a depth-only draw goes (depth_drawing.cpp): the camera's depth (depth/stencil format), a
// spot light's map, a cascade (depth clamped where the device can) or a point light's face
// (distance). In the scene layout.
enum class DepthTarget : std::uint8_t { Camera, Map, ClampedMap, DistanceMap };
struct DepthPipelineKey {
    DepthTarget target = DepthTarget::Camera;
    bool cutout = false; // the alpha test (depth_caster.frag); opaque casters have no fragment stage
    VkFormat map_format = VK_FORMAT_D16_UNORM; // the maps' (FrameSetup::depth_map_format); not Camera's
    bool operator==(const DepthPipelineKey&) const = default;
};

// The tiled lighting's compute pipeline (features/tiled_lighting.cpp), for RT3's format. Of the
// PipelineFormat only what it reads: the BRDF, and the HDR format its shader stores.
struct TiledPipelineKey {
    std::uint32_t brdf = 1;
    VkFormat hdr_format = kHdrColorFormat;
    bool hdr = false;
    bool overdraw = false; // the light-overdraw view's count
    VkPipelineLayout layout = VK_NULL_HANDLE;
    bool operator==(const TiledPipelineKey&) const = default;
};

// A full-screen pass from a sampled image (the pass's set 0) into the 8-bit output, no depth: the
// HDR resolve, FXAA, the frame debugger's shown map, and an environment map's mip as a cross.
enum class OutputShader : std::uint8_t { Post, Fxaa, ShownMap, ShownCube };
struct OutputPipelineKey {
    OutputShader shader = OutputShader::Post;
    std::uint32_t slot = 0; // ShownCube: the environment map shown (show_cube.frag's SLOT)
    std::uint32_t mip = 0;  // ShownCube: its mip (MIP)
    VkPipelineLayout layout = VK_NULL_HANDLE;
    bool operator==(const OutputPipelineKey&) const = default;
};

// The environment maps' passes (probe_maps.cpp): the sky into a cube's face, and the prefilter
// of a captured cube into a mip of the array, in the environment layout.
enum class EnvironmentShader : std::uint8_t { SkyCube, Prefilter };
inline constexpr std::uint32_t kPrefilterSamples = 32; // GGX samples per texel of a prefiltered mip (SAMPLES)
struct EnvironmentPipelineKey {
    EnvironmentShader shader = EnvironmentShader::SkyCube;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    bool operator==(const EnvironmentPipelineKey&) const = default;
};

// What the descriptions take from the device and the backend besides their key.
struct PipelineDevice {
    VkFormat depth_stencil_format = VK_FORMAT_UNDEFINED; // the camera's depth (Context)
    bool depth_clamp = false;                            // the depthClamp feature (Context)
    bool blend_rounds_up = false;                        // DeviceQuirks::blend_rounds_up
    VkPipelineLayout scene_layout = VK_NULL_HANDLE;      // set 0 the scene, set 1 material textures, set 2 shadows
};

// Each family's key as its description (no device needed: the tests compare them).
PipelineDesc describe(const ScenePipelineKey& key, const PipelineDevice& device);
PipelineDesc describe(const DeferredPipelineKey& key, const PipelineDevice& device);
PipelineDesc describe(const DepthPipelineKey& key, const PipelineDevice& device);
PipelineDesc describe(const TiledPipelineKey& key, const PipelineDevice& device);
PipelineDesc describe(const OutputPipelineKey& key, const PipelineDevice& device);
PipelineDesc describe(const EnvironmentPipelineKey& key, const PipelineDevice& device);
// fullscreen.vert and `fragment_shader` into the output format, no depth, no blend: the output
// passes' description, which the deferred full-screen passes and the environment passes start from.
PipelineDesc fullscreen_output_desc(const char* fragment_shader, VkPipelineLayout layout);

// The families' hashes, over every field of the key.
struct PipelineKeyHash {
    std::size_t operator()(const ScenePipelineKey& key) const;
    std::size_t operator()(const DeferredPipelineKey& key) const;
    std::size_t operator()(const DepthPipelineKey& key) const;
    std::size_t operator()(const TiledPipelineKey& key) const;
    std::size_t operator()(const OutputPipelineKey& key) const;
    std::size_t operator()(const EnvironmentPipelineKey& key) const;
};

// One family's memo: key -> the cached pipeline, and the last key asked for.
template <class Key, class Map = std::unordered_map<Key, Pipeline*, PipelineKeyHash>>
class KeyedPipelines {
public:
    Pipeline* find(const Key& key) {
        if (last_ && last_key_ == key) return last_;
        const auto found = map_.find(key);
        if (found == map_.end()) return nullptr;
        last_key_ = key;
        last_ = found->second;
        return last_;
    }
    void add(const Key& key, Pipeline* pipeline) {
        map_.emplace(key, pipeline);
        last_key_ = key;
        last_ = pipeline;
    }
    std::size_t size() const { return map_.size(); }

private:
    Map map_;
    Key last_key_{};
    Pipeline* last_ = nullptr;
};

class PipelineLibrary {
public:
    // What the library builds with; before it, a lookup that must build throws. `context` and
    // `shaders` outlive the library (Backend::Impl declares them first); hot reload replaces the
    // store's code in place.
    void attach(Context& context, ShaderStore& shaders, const PipelineDevice& device);
    const PipelineDevice& device() const { return device_; }

    VkPipeline scene(const ScenePipelineKey& key) { return get(scene_, key); }
    VkPipeline deferred(const DeferredPipelineKey& key) { return get(deferred_, key); }
    VkPipeline depth(const DepthPipelineKey& key) { return get(depth_, key); }
    VkPipeline tiled(const TiledPipelineKey& key) { return get(tiled_, key); }
    VkPipeline output(const OutputPipelineKey& key) { return get(output_, key); }
    VkPipeline environment(const EnvironmentPipelineKey& key) { return get(environment_, key); }

    // A feature's own pipeline (features/*.cpp), made once per key and pass layout: `describe`
    // fills a PipelineDesc whose layout is already `layout` (and stays it, whatever describe does).
    // The family is Key's type, a struct of the feature's own with a defaulted <=> over its named
    // fields (its settings, the plan's formats), so a feature adds pipelines without a line here.
    // A lookup that finds its pipeline builds nothing and allocates nothing.
    template <class Key, class Describe>
    VkPipeline feature(const Key& key, VkPipelineLayout layout, Describe&& describe) {
        FeatureFamily<Key>& family = feature_family<Key>();
        const FeatureKey<Key> entry{key, layout};
        if (Pipeline* found = family.pipelines.find(entry)) return found->handle();
        PipelineDesc desc;
        desc.layout = layout;
        describe(desc);
        desc.layout = layout;
        Pipeline& pipeline = build(desc);
        family.pipelines.add(entry, &pipeline);
        return pipeline.handle();
    }

    // Every pipeline held, for hot reload to rebuild the ones a new shader affects (in place: the
    // families' pointers stay valid).
    template <class Visit>
    void for_each(Visit&& visit) {
        cache_.for_each(visit);
    }
    std::size_t size() const { return cache_.size(); }

private:
    template <class Key>
    struct FeatureKey {
        Key key;
        VkPipelineLayout layout = VK_NULL_HANDLE;
        auto operator<=>(const FeatureKey&) const = default;
    };
    struct FeatureFamilyBase {
        virtual ~FeatureFamilyBase() = default;
    };
    template <class Key>
    struct FeatureFamily final : FeatureFamilyBase {
        KeyedPipelines<FeatureKey<Key>, std::map<FeatureKey<Key>, Pipeline*>> pipelines;
    };
    // Each feature key type's place in features_, the same in every library of the process.
    static std::size_t new_feature_family();
    template <class Key>
    static std::size_t feature_family_index() {
        static const std::size_t index = new_feature_family();
        return index;
    }
    template <class Key>
    FeatureFamily<Key>& feature_family() {
        const std::size_t index = feature_family_index<Key>();
        if (index >= features_.size()) features_.resize(index + 1);
        if (!features_[index]) features_[index] = std::make_unique<FeatureFamily<Key>>();
        return static_cast<FeatureFamily<Key>&>(*features_[index]);
    }

    template <class Key>
    VkPipeline get(KeyedPipelines<Key>& family, const Key& key) {
        if (Pipeline* found = family.find(key)) return found->handle();
        Pipeline& pipeline = build(describe(key, device_));
        family.add(key, &pipeline);
        return pipeline.handle();
    }
    Pipeline& build(const PipelineDesc& desc); // from the cache: a description asked for twice is one pipeline

    Context* context_ = nullptr;
    ShaderStore* shaders_ = nullptr;
    PipelineDevice device_;
    PipelineCache cache_; // owns every pipeline the families point to
    KeyedPipelines<ScenePipelineKey> scene_;
    KeyedPipelines<DeferredPipelineKey> deferred_;
    KeyedPipelines<DepthPipelineKey> depth_;
    KeyedPipelines<TiledPipelineKey> tiled_;
    KeyedPipelines<OutputPipelineKey> output_;
    KeyedPipelines<EnvironmentPipelineKey> environment_;
    std::vector<std::unique_ptr<FeatureFamilyBase>> features_;
};

} // namespace engine::vulkan
