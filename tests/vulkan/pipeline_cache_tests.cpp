// The pipeline cache's key: two descriptions are one pipeline only when every field agrees (no
// device needed). That the cache builds each once and hot reload rebuilds them in place is
// covered on the device by switching_leak_tests and shader_reload_tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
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
    desc.constants.set(SpecConstant::OUTPUT, 1u);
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
static_assert(sizeof(PipelineDesc) == 360, "PipelineDesc changed: vary the new field in the test below");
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
        {"constants value", [](PipelineDesc& d) { d.constants.set(SpecConstant::OUTPUT, 2u); }},
        // A constant set to its default is still set: the key does not know the shader's defaults.
        {"constants another set", [](PipelineDesc& d) { d.constants.set(SpecConstant::SHADOWS, 0u); }},
        {"constants another set, non-zero", [](PipelineDesc& d) { d.constants.set(SpecConstant::SHADOWS, 1u); }},
        {"constants the value under another name",
         [](PipelineDesc& d) { d.constants = SpecConstants{}.set(SpecConstant::STAGE, 1u); }},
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

// Each constant a built shader declares (OpDecorate SpecId, named by OpName), by name.
std::map<std::string, std::uint32_t> declared_constants(const std::filesystem::path& spv) {
    std::ifstream file(spv, std::ios::binary | std::ios::ate);
    std::vector<std::uint32_t> words(static_cast<std::size_t>(file.tellg()) / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(words.size() * 4));
    constexpr std::uint32_t kOpName = 5, kOpDecorate = 71, kSpecId = 1;
    std::map<std::uint32_t, std::string> names;
    std::map<std::uint32_t, std::uint32_t> ids; // result id -> SpecId
    for (std::size_t i = 5; i < words.size();) {
        const std::uint32_t opcode = words[i] & 0xFFFFu, count = words[i] >> 16;
        if (count == 0 || i + count > words.size()) break;
        if (opcode == kOpName && count > 2) {
            std::string name(reinterpret_cast<const char*>(&words[i + 2]), (count - 2) * 4);
            names[words[i + 1]] = name.substr(0, name.find('\0'));
        }
        if (opcode == kOpDecorate && count >= 4 && words[i + 2] == kSpecId) ids[words[i + 1]] = words[i + 3];
        i += count;
    }
    std::map<std::string, std::uint32_t> declared;
    for (const auto& [result, id] : ids) declared[names[result]] = id;
    return declared;
}

// A shader that declared a constant under a bare number (or a name the list lacks) would take a
// value meant for another: every built shader's constants carry the list's id for their name.
TEST(SpecConstants, EveryShaderDeclaresItsConstantsUnderTheListsIds) {
    std::map<std::string, std::uint32_t> listed;
    for (std::uint32_t id = 0; id < kSpecConstantCount; ++id) {
        listed[std::string(spec_constant_name(static_cast<SpecConstant>(id)))] = id;
    }
    ASSERT_EQ(listed.size(), kSpecConstantCount);
    std::set<std::string> seen;
    for (const auto& entry : std::filesystem::directory_iterator(ENGINE_SHADER_OUTPUT_DIR)) {
        if (entry.path().extension() != ".spv") continue;
        for (const auto& [name, id] : declared_constants(entry.path())) {
            ASSERT_TRUE(listed.contains(name)) << entry.path().filename() << " declares " << name << ", not listed";
            EXPECT_EQ(id, listed[name]) << entry.path().filename() << "'s " << name;
            seen.insert(name);
        }
    }
    EXPECT_EQ(seen.size(), listed.size()) << "a listed constant no shader declares";
}

TEST(SpecConstants, AreSetByNameAndKeepTheirValues) {
    SpecConstants constants;
    EXPECT_TRUE(constants.empty());
    EXPECT_EQ(constants.get(SpecConstant::BRDF), std::nullopt);
    constants.set(SpecConstant::BRDF, 3u).set(SpecConstant::CUTOUT, true);
    EXPECT_EQ(constants.get(SpecConstant::BRDF), 3u);
    EXPECT_EQ(constants.get(SpecConstant::CUTOUT), 1u);
    EXPECT_EQ(constants.get(SpecConstant::SHADOWS), std::nullopt);
    EXPECT_EQ(constants.set_mask(), (std::uint64_t(1) << SPEC_BRDF) | (std::uint64_t(1) << SPEC_CUTOUT));
    EXPECT_EQ(constants.values()[SPEC_BRDF], 3u);
    EXPECT_EQ(spec_constant_name(SpecConstant::SHADOW_KERNEL), "SHADOW_KERNEL");
}

} // namespace
} // namespace engine::vulkan
