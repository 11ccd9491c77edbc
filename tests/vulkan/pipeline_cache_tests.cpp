// The pipeline cache's key: two descriptions are one pipeline only when every field agrees (no
// device needed). That the cache builds each once and hot reload rebuilds them in place is
// covered on the device by switching_leak_tests and shader_reload_tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "engine/vulkan/pipelines.hpp"

namespace engine::vulkan {
namespace {

PipelineDesc light_volume() {
    PipelineDesc desc;
    desc.vertex_shader = "deferred_light_volume.vert";
    desc.fragment_shader = "deferred_light.frag";
    desc.color_formats = {VK_FORMAT_A2B10G10R10_UNORM_PACK32};
    desc.depth_format = desc.stencil_format = VK_FORMAT_D24_UNORM_S8_UINT;
    desc.cull = VK_CULL_MODE_FRONT_BIT;
    desc.stencil_test = true;
    desc.stencil_front.compareOp = VK_COMPARE_OP_NOT_EQUAL;
    desc.fragment_constants = {1u};
    return desc;
}

TEST(PipelineCacheKey, EqualDescriptionsAreOnePipelineWithOneHash) {
    EXPECT_TRUE(same_pipeline(light_volume(), light_volume()));
    EXPECT_EQ(hash_pipeline(light_volume()), hash_pipeline(light_volume()));
}

// Every field of the description, each changed alone (the stencil states field by field). A new
// field of PipelineDesc changes its size: the static_assert below then asks for its line here
// (the size is libstdc++'s, Debian's).
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(PipelineDesc) == 288, "PipelineDesc changed: vary the new field in the test below");
#endif

TEST(PipelineCacheKey, AnyFieldThatDiffersMakesAnotherPipeline) {
    using Change = void (*)(PipelineDesc&);
    const std::vector<std::pair<const char*, Change>> changes = {
        {"compute_shader", [](PipelineDesc& d) { d.compute_shader = "tiled_lighting_ldr.comp"; }},
        {"vertex_shader", [](PipelineDesc& d) { d.vertex_shader = "probe_box.vert"; }},
        {"fragment_shader", [](PipelineDesc& d) { d.fragment_shader = "deferred_reflections.frag"; }},
        {"layout", [](PipelineDesc& d) { d.layout = reinterpret_cast<VkPipelineLayout>(std::uintptr_t(0x1234)); }},
        {"color_formats", [](PipelineDesc& d) { d.color_formats = {VK_FORMAT_R16G16B16A16_SFLOAT}; }},
        {"color_formats count", [](PipelineDesc& d) { d.color_formats.push_back(VK_FORMAT_R8G8B8A8_SRGB); }},
        {"depth_format", [](PipelineDesc& d) { d.depth_format = VK_FORMAT_D32_SFLOAT_S8_UINT; }},
        {"stencil_format", [](PipelineDesc& d) { d.stencil_format = VK_FORMAT_UNDEFINED; }},
        {"mesh_vertices", [](PipelineDesc& d) { d.mesh_vertices = false; }},
        {"cull", [](PipelineDesc& d) { d.cull = VK_CULL_MODE_NONE; }},
        {"depth_test", [](PipelineDesc& d) { d.depth_test = false; }},
        {"depth_write", [](PipelineDesc& d) { d.depth_write = false; }},
        {"depth_compare", [](PipelineDesc& d) { d.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL; }},
        {"samples", [](PipelineDesc& d) { d.samples = VK_SAMPLE_COUNT_4_BIT; }},
        {"blend", [](PipelineDesc& d) { d.blend = true; }},
        {"src_color", [](PipelineDesc& d) { d.src_color = VK_BLEND_FACTOR_DST_COLOR; }},
        {"dst_color", [](PipelineDesc& d) { d.dst_color = VK_BLEND_FACTOR_ONE; }},
        {"color_write_mask", [](PipelineDesc& d) { d.color_write_mask = 0; }},
        {"attachment_blends", [](PipelineDesc& d) { d.attachment_blends = {AttachmentBlend{}}; }},
        {"attachment_blends.blend", [](PipelineDesc& d) { d.attachment_blends = {AttachmentBlend{.blend = true}}; }},
        {"attachment_blends.src_alpha",
         [](PipelineDesc& d) { d.attachment_blends = {AttachmentBlend{.src_alpha = VK_BLEND_FACTOR_ZERO}}; }},
        {"attachment_blends.dst_alpha",
         [](PipelineDesc& d) { d.attachment_blends = {AttachmentBlend{.dst_alpha = VK_BLEND_FACTOR_SRC_ALPHA}}; }},
        {"attachment_blends.write_mask",
         [](PipelineDesc& d) { d.attachment_blends = {AttachmentBlend{.write_mask = VK_COLOR_COMPONENT_A_BIT}}; }},
        {"depth_clamp", [](PipelineDesc& d) { d.depth_clamp = true; }},
        {"stencil_test", [](PipelineDesc& d) { d.stencil_test = false; }},
        {"stencil_front.failOp", [](PipelineDesc& d) { d.stencil_front.failOp = VK_STENCIL_OP_ZERO; }},
        {"stencil_front.passOp", [](PipelineDesc& d) { d.stencil_front.passOp = VK_STENCIL_OP_INVERT; }},
        {"stencil_front.depthFailOp",
         [](PipelineDesc& d) { d.stencil_front.depthFailOp = VK_STENCIL_OP_INCREMENT_AND_WRAP; }},
        {"stencil_front.compareOp", [](PipelineDesc& d) { d.stencil_front.compareOp = VK_COMPARE_OP_ALWAYS; }},
        {"stencil_front.compareMask", [](PipelineDesc& d) { d.stencil_front.compareMask = 0x0F; }},
        {"stencil_front.writeMask", [](PipelineDesc& d) { d.stencil_front.writeMask = 0xF0; }},
        {"stencil_front.reference", [](PipelineDesc& d) { d.stencil_front.reference = 1; }},
        {"stencil_back.failOp", [](PipelineDesc& d) { d.stencil_back.failOp = VK_STENCIL_OP_ZERO; }},
        {"stencil_back.passOp", [](PipelineDesc& d) { d.stencil_back.passOp = VK_STENCIL_OP_INVERT; }},
        {"stencil_back.depthFailOp",
         [](PipelineDesc& d) { d.stencil_back.depthFailOp = VK_STENCIL_OP_DECREMENT_AND_WRAP; }},
        {"stencil_back.compareOp", [](PipelineDesc& d) { d.stencil_back.compareOp = VK_COMPARE_OP_EQUAL; }},
        {"stencil_back.compareMask", [](PipelineDesc& d) { d.stencil_back.compareMask = 0x0F; }},
        {"stencil_back.writeMask", [](PipelineDesc& d) { d.stencil_back.writeMask = 0xF0; }},
        {"stencil_back.reference", [](PipelineDesc& d) { d.stencil_back.reference = 2; }},
        {"fragment_constants value", [](PipelineDesc& d) { d.fragment_constants = {2u}; }},
        {"fragment_constants count", [](PipelineDesc& d) { d.fragment_constants.push_back(0u); }},
    };
    const PipelineDesc base = light_volume();
    std::set<std::size_t> hashes = {hash_pipeline(base)};
    for (const auto& [field, change] : changes) {
        PipelineDesc variant = base;
        change(variant);
        EXPECT_FALSE(same_pipeline(base, variant)) << field;
        EXPECT_FALSE(same_pipeline(variant, base)) << field;
        EXPECT_NE(hash_pipeline(base), hash_pipeline(variant)) << field;
        hashes.insert(hash_pipeline(variant));
    }
    EXPECT_EQ(hashes.size(), changes.size() + 1) << "two changed fields hash alike";
}

} // namespace
} // namespace engine::vulkan
