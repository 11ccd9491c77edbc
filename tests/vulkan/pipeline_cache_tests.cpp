// The pipeline cache's key: two descriptions are one pipeline only when every field agrees (no
// device needed). That the cache builds each once and hot reload rebuilds them in place is
// covered on the device by switching_leak_tests and shader_reload_tests.
#include <gtest/gtest.h>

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

TEST(PipelineCacheKey, AnyFieldThatDiffersMakesAnotherPipeline) {
    const PipelineDesc base = light_volume();
    std::vector<PipelineDesc> variants(6, base);
    variants[0].fragment_shader = "deferred_reflections.frag";
    variants[1].fragment_constants = {2u};
    variants[2].stencil_front.reference = 1;
    variants[3].color_formats = {VK_FORMAT_R16G16B16A16_SFLOAT};
    variants[4].cull = VK_CULL_MODE_NONE;
    variants[5].samples = VK_SAMPLE_COUNT_4_BIT;
    for (std::size_t i = 0; i < variants.size(); ++i) {
        EXPECT_FALSE(same_pipeline(base, variants[i])) << "variant " << i;
        EXPECT_NE(hash_pipeline(base), hash_pipeline(variants[i])) << "variant " << i;
    }
}

} // namespace
} // namespace engine::vulkan
