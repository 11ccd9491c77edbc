// The pipeline library's typed keys (no device needed): in every family, two keys that differ in
// one field are two keys (equality and hash) and describe two pipelines, so no field is lost on
// the way to the PipelineDesc. That the library builds each once and hot reload rebuilds them in
// place is covered on the device (switching_leak_tests, shader_reload_tests, the render tests).
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/vulkan/pipeline_library.hpp"

namespace engine::vulkan {
namespace {

// The number of fields of an aggregate: the most initializers it takes. A new field of a key
// changes its count, and the test below then asks for that field's line.
struct AnyField {
    template <class T>
    operator T() const; // only in unevaluated operands
};
template <class T, class... Fields>
constexpr std::size_t field_count() {
    if constexpr (requires { T{Fields{}..., AnyField{}}; }) {
        return field_count<T, Fields..., AnyField>();
    } else {
        return sizeof...(Fields);
    }
}

VkPipelineLayout fake_layout(std::uintptr_t value) { return reinterpret_cast<VkPipelineLayout>(value); }

const PipelineDevice kDevice{.depth_stencil_format = VK_FORMAT_D24_UNORM_S8_UINT,
                             .depth_clamp = true,
                             .blend_rounds_up = true,
                             .scene_layout = fake_layout(0x100)};

// One field changed from a key where it matters (many fields matter to some shaders only).
template <class Key>
struct Change {
    std::string field; // "format.brdf": a field of the key's PipelineFormat
    Key base;
    Key changed;
};

template <class Key>
void expect_every_field_distinguished(const std::vector<Change<Key>>& changes) {
    std::set<std::string> fields;
    for (const Change<Key>& c : changes) {
        fields.insert(c.field.substr(0, c.field.find('.')));
        EXPECT_TRUE(c.base == c.base) << c.field;
        EXPECT_FALSE(c.base == c.changed) << c.field;
        EXPECT_NE(PipelineKeyHash{}(c.base), PipelineKeyHash{}(c.changed)) << c.field << ": the hash misses it";
        const PipelineDesc base = describe(c.base, kDevice), changed = describe(c.changed, kDevice);
        EXPECT_TRUE(same_pipeline(base, describe(c.base, kDevice))) << c.field;
        EXPECT_FALSE(same_pipeline(base, changed)) << c.field << ": its description ignores it";
    }
    EXPECT_EQ(fields.size(), field_count<Key>()) << "a field of the key is not varied here";
}

static_assert(field_count<PipelineFormat>() == 3);

TEST(PipelineLibraryKeys, SceneKeysDistinguishEveryField) {
    const ScenePipelineKey hdr{.hdr = true};
    const ScenePipelineKey add{.shader = SceneShader::ForwardAdd, .shadows = LightShadows::Maps, .kernel = 3};
    const ScenePipelineKey sky{.shader = SceneShader::Skybox};
    expect_every_field_distinguished<ScenePipelineKey>({
        {"format.brdf", hdr, {.format = {.brdf = 2}, .hdr = true}},
        {"format.hdr_format", hdr, {.format = {.hdr_format = kCompactHdrColorFormat}, .hdr = true}},
        {"format.ambient_harmonics", hdr, {.format = {.ambient_harmonics = false}, .hdr = true}},
        {"shader", {}, {.shader = SceneShader::ForwardAdd}},
        {"blend", {}, {.blend = SceneBlend::Fade}},
        {"hdr", {}, hdr},
        {"samples", {}, {.samples = VK_SAMPLE_COUNT_4_BIT}},
        {"shadows", add, {.shader = SceneShader::ForwardAdd, .shadows = LightShadows::ScreenSpace, .kernel = 3}},
        {"kernel", add, {.shader = SceneShader::ForwardAdd, .shadows = LightShadows::Maps, .kernel = 5}},
        {"maps", {}, {.maps = 1}},
        {"sky_alone", sky, {.shader = SceneShader::Skybox, .sky_alone = true}},
    });
}

TEST(PipelineLibraryKeys, DeferredKeysDistinguishEveryField) {
    const VkPipelineLayout layout = fake_layout(0x200);
    const DeferredPipelineKey light{.shader = DeferredShader::LightVolume, .hdr = true, .layout = layout};
    const DeferredPipelineKey gbuffer{.layout = layout};
    const DeferredPipelineKey sky{.shader = DeferredShader::SkyReflection, .layout = layout};
    const DeferredPipelineKey debug{.shader = DeferredShader::Debug, .layout = layout, .view = 1};
    const DeferredPipelineKey composite{.shader = DeferredShader::Composite, .layout = layout};
    const auto with = [](DeferredPipelineKey key, auto change) {
        change(key);
        return key;
    };
    expect_every_field_distinguished<DeferredPipelineKey>({
        {"format.brdf", light, with(light, [](auto& k) { k.format.brdf = 3; })},
        {"format.hdr_format", light, with(light, [](auto& k) { k.format.hdr_format = kCompactHdrColorFormat; })},
        {"format.ambient_harmonics", gbuffer, with(gbuffer, [](auto& k) { k.format.ambient_harmonics = false; })},
        {"shader", light, with(light, [](auto& k) { k.shader = DeferredShader::LightVolumeMarked; })},
        {"hdr", light, with(light, [](auto& k) { k.hdr = false; })},
        {"layout", light, with(light, [](auto& k) { k.layout = fake_layout(0x300); })},
        {"target", light, with(light, [](auto& k) { k.target = LightTarget::Overdraw; })},
        {"shadowed", light, with(light, [](auto& k) { k.shadowed = true; })},
        {"cascades_here",
         with(light,
              [](auto& k) {
                  k.shader = DeferredShader::LightDirectional;
                  k.shadowed = true;
              }),
         with(light,
              [](auto& k) {
                  k.shader = DeferredShader::LightDirectional;
                  k.shadowed = true;
                  k.cascades_here = true;
              })},
        {"kernel", with(light, [](auto& k) { k.shadowed = true; }),
         with(light,
              [](auto& k) {
                  k.shadowed = true;
                  k.kernel = 5;
              })},
        {"reflections_here", gbuffer, with(gbuffer, [](auto& k) { k.reflections_here = true; })},
        {"maps", gbuffer, with(gbuffer, [](auto& k) { k.maps = 2; })},
        {"probe_weights", sky, with(sky, [](auto& k) { k.probe_weights = true; })},
        {"view", debug, with(debug, [](auto& k) { k.view = 4; })},
        {"reflections", composite,
         with(composite, [](auto& k) { k.reflections = CompositeReflections::BoxesOverSky; })},
        {"lights", composite, with(composite, [](auto& k) { k.lights = 2; })},
    });
}

TEST(PipelineLibraryKeys, DepthKeysDistinguishEveryField) {
    expect_every_field_distinguished<DepthPipelineKey>({
        {"target", {}, {.target = DepthTarget::Map}},
        {"cutout", {}, {.cutout = true}},
        {"map_format", {.target = DepthTarget::Map}, {.target = DepthTarget::Map, .map_format = VK_FORMAT_D32_SFLOAT}},
    });
    // The device's depth clamp reaches the cascades alone; distance maps have a fragment stage.
    EXPECT_TRUE(describe(DepthPipelineKey{.target = DepthTarget::ClampedMap}, kDevice).depth_clamp);
    EXPECT_FALSE(describe(DepthPipelineKey{.target = DepthTarget::Map}, kDevice).depth_clamp);
    EXPECT_EQ(describe(DepthPipelineKey{.target = DepthTarget::DistanceMap}, kDevice).fragment_shader,
              "depth_caster.frag");
}

TEST(PipelineLibraryKeys, TiledKeysDistinguishEveryField) {
    const TiledPipelineKey hdr{.hdr = true, .layout = fake_layout(0x200)};
    expect_every_field_distinguished<TiledPipelineKey>({
        {"brdf", hdr, {.brdf = 2, .hdr = true, .layout = fake_layout(0x200)}},
        {"hdr_format", hdr, {.hdr_format = kCompactHdrColorFormat, .hdr = true, .layout = fake_layout(0x200)}},
        {"hdr", hdr, {.layout = fake_layout(0x200)}},
        {"overdraw", hdr, {.hdr = true, .overdraw = true, .layout = fake_layout(0x200)}},
        {"layout", hdr, {.hdr = true, .layout = fake_layout(0x300)}},
    });
}

TEST(PipelineLibraryKeys, OutputAndEnvironmentKeysDistinguishEveryField) {
    const OutputPipelineKey cube{.shader = OutputShader::ShownCube, .slot = 1, .mip = 0};
    expect_every_field_distinguished<OutputPipelineKey>({
        {"shader", {}, {.shader = OutputShader::Fxaa}},
        {"slot", cube, {.shader = OutputShader::ShownCube, .slot = 2, .mip = 0}},
        {"mip", cube, {.shader = OutputShader::ShownCube, .slot = 1, .mip = 3}},
        {"layout", {}, {.layout = fake_layout(0x300)}},
    });
    expect_every_field_distinguished<EnvironmentPipelineKey>({
        {"shader", {}, {.shader = EnvironmentShader::Prefilter}},
        {"layout", {}, {.layout = fake_layout(0x300)}},
    });
}

// The named fields reach the constants the shaders read by the same names.
TEST(PipelineLibraryKeys, FieldsBecomeTheShadersNamedConstants) {
    const PipelineDesc add = describe(ScenePipelineKey{.format = {.brdf = 2},
                                                       .shader = SceneShader::ForwardAdd,
                                                       .shadows = LightShadows::ScreenSpace,
                                                       .kernel = 5,
                                                       .maps = 3},
                                      kDevice);
    EXPECT_EQ(add.constants.get(SpecConstant::SHADOWS), 1u);
    EXPECT_EQ(add.constants.get(SpecConstant::SHADOW_KERNEL), 5u);
    EXPECT_EQ(add.constants.get(SpecConstant::BRDF), 2u);
    EXPECT_EQ(add.constants.get(SpecConstant::MATERIAL_MAPS), 3u);
    const PipelineDesc light = describe(
        DeferredPipelineKey{.shader = DeferredShader::LightDirectional, .shadowed = true, .kernel = 3}, kDevice);
    EXPECT_EQ(light.constants.get(SpecConstant::SHADOWS), 1u) << "a directional light reads the screen-space shadows";
    const PipelineDesc in_pass = describe(
        DeferredPipelineKey{
            .shader = DeferredShader::LightDirectional, .shadowed = true, .cascades_here = true, .kernel = 3},
        kDevice);
    EXPECT_EQ(in_pass.constants.get(SpecConstant::SHADOWS), 3u) << "or, without them, samples its cascades";
    EXPECT_EQ(in_pass.constants.get(SpecConstant::SHADOW_KERNEL), 3u);
    const PipelineDesc base = describe(
        ScenePipelineKey{.shader = SceneShader::ForwardBase, .shadows = LightShadows::Cascades, .kernel = 5}, kDevice);
    EXPECT_EQ(base.constants.get(SpecConstant::SHADOWS), 3u) << "the base pass's main light, likewise";
    EXPECT_EQ(base.constants.get(SpecConstant::SHADOW_KERNEL), 5u);
    EXPECT_EQ(describe(ScenePipelineKey{.kernel = 5}, kDevice).constants.get(SpecConstant::SHADOW_KERNEL), 0u)
        << "a base pass reading the screen-space layer has no kernel";
    EXPECT_EQ(light.constants.get(SpecConstant::OUTPUT), 1u) << "LDR: exp2(-radiance)";
    const PipelineDesc tiled = describe(TiledPipelineKey{}, kDevice);
    EXPECT_EQ(tiled.constants.get(SpecConstant::BLEND_ROUNDS_UP), 1u) << "the device's quirk";
}

} // namespace
} // namespace engine::vulkan
