// The render graph's ordering and barrier derivation are plain data: these tests declare frames
// and check the transitions compile() derives, without a device.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "engine/vulkan/render_graph.hpp"
#include "tests/support/expect_error.hpp"

namespace engine::vulkan {
namespace {

constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 kColorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkAccessFlags2 kColorRW = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kDepthRW =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kEverything = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
constexpr VkFormat kDepth = VK_FORMAT_D24_UNORM_S8_UINT;
constexpr VkAttachmentLoadOp kClear = VK_ATTACHMENT_LOAD_OP_CLEAR;
constexpr VkAttachmentLoadOp kLoad = VK_ATTACHMENT_LOAD_OP_LOAD;
constexpr VkAttachmentStoreOp kStore = VK_ATTACHMENT_STORE_OP_STORE;
constexpr VkAttachmentStoreOp kDontCare = VK_ATTACHMENT_STORE_OP_DONT_CARE;

const auto kNothing = [](PassContext&) {};

ImageBarrier barrier(ResourceId resource, VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 src_stages,
                     VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access,
                     std::uint32_t first_layer = 0, std::uint32_t layer_count = 1) {
    return {resource, first_layer, layer_count, from, to, src_stages, src_access, dst_stages, dst_access};
}

// What a frame's first use of an image it does not keep looks like: old contents dropped, after
// everything before (the previous frame may still be using the image).
ImageBarrier discard(ResourceId resource, VkImageLayout to, VkPipelineStageFlags2 dst_stages,
                     VkAccessFlags2 dst_access) {
    return barrier(resource, VK_IMAGE_LAYOUT_UNDEFINED, to, kEveryFrameStage, kEverything, dst_stages, dst_access);
}

// The same barrier on mips first .. first + count - 1.
ImageBarrier on_mips(ImageBarrier barrier, std::uint32_t first, std::uint32_t count = 1) {
    barrier.first_mip = first;
    barrier.mip_count = count;
    return barrier;
}

std::vector<std::string> pass_order(const RenderGraph& graph) {
    std::vector<std::string> names;
    for (const RenderGraph::CompiledPass& pass : graph.compiled()) names.push_back(graph.pass(pass.pass).name);
    return names;
}

// G-buffer -> stencil + lights -> final, as the deferred path declares it (LDR).
TEST(RenderGraph, DerivesTheDeferredFramesTransitions) {
    RenderGraph graph;
    graph.begin_frame({64, 32});
    const ResourceId rt0 = graph.create({"RT0", VK_FORMAT_R8G8B8A8_SRGB});
    const ResourceId rt3 = graph.create({"RT3", VK_FORMAT_A2B10G10R10_UNORM_PACK32});
    const ResourceId depth = graph.create({"depth", kDepth});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    graph.add_pass({"gbuffer",
                    {color(rt0, kClear), color(rt3, kClear),
                     depth_stencil(depth, Use::DepthStencilWrite, kClear, kStore, kClear, kStore)}},
                   kNothing);
    graph.add_pass(
        {"lights",
         {sampled(rt0), sampled(depth),
          depth_stencil(depth, Use::DepthReadStencilWrite, kLoad, VK_ATTACHMENT_STORE_OP_NONE, kLoad, kDontCare),
          color(rt3, kLoad)}},
        kNothing);
    graph.add_pass(
        {"final",
         {sampled(rt3), color(output, kClear),
          depth_stencil(depth, Use::DepthStencilWrite, kLoad, kDontCare, VK_ATTACHMENT_LOAD_OP_DONT_CARE, kDontCare)}},
        kNothing);
    graph.keep(output);
    graph.compile();
    ASSERT_EQ(pass_order(graph), (std::vector<std::string>{"gbuffer", "lights", "final"}));
    const auto& passes = graph.compiled();

    const VkImageLayout color_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    const VkImageLayout depth_write = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkImageLayout depth_read = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL;
    const VkImageLayout shader_read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    EXPECT_EQ(passes[0].barriers, (std::vector<ImageBarrier>{
                                      discard(rt0, color_layout, kColorStage, kColorRW),
                                      discard(rt3, color_layout, kColorStage, kColorRW),
                                      discard(depth, depth_write, kTests, kDepthRW),
                                  }));
    // The lights sample RT0 and the depth (in the read-only depth layout that also lets them
    // test against it and write the stencil) and blend into RT3 after the G-buffer wrote it.
    EXPECT_EQ(passes[1].barriers,
              (std::vector<ImageBarrier>{
                  barrier(rt0, color_layout, shader_read, kColorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          kFragment, VK_ACCESS_2_SHADER_READ_BIT),
                  barrier(depth, depth_write, depth_read, kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                          kFragment | kTests, VK_ACCESS_2_SHADER_READ_BIT | kDepthRW),
                  barrier(rt3, color_layout, color_layout, kColorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          kColorStage, kColorRW),
              }));
    // The final pass samples RT3, makes the depth writable again (after the lights' stencil writes
    // and depth reads) and drops the output's old contents.
    EXPECT_EQ(passes[2].barriers,
              (std::vector<ImageBarrier>{
                  barrier(rt3, color_layout, shader_read, kColorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          kFragment, VK_ACCESS_2_SHADER_READ_BIT),
                  discard(output, color_layout, kColorStage, kColorRW),
                  barrier(depth, depth_read, depth_write, kFragment | kTests,
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kTests, kDepthRW),
              }));
    EXPECT_TRUE(graph.final_barriers().empty());
}

TEST(RenderGraph, ASecondReadInTheSameLayoutNeedsNoBarrier) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId image = graph.create({"image", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId a = graph.create({"a", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId b = graph.create({"b", VK_FORMAT_R8G8B8A8_UNORM});
    graph.add_pass({"write", {color(image, kClear)}}, kNothing);
    graph.add_pass({"read 1", {sampled(image), color(a, kClear)}}, kNothing);
    graph.add_pass({"read 2", {sampled(image), color(b, kClear)}}, kNothing);
    graph.keep(a);
    graph.keep(b);
    graph.compile();
    const auto& passes = graph.compiled();
    ASSERT_EQ(passes.size(), 3u);
    const auto touches = [](const RenderGraph::CompiledPass& pass, ResourceId id) {
        return std::any_of(pass.barriers.begin(), pass.barriers.end(),
                           [&](const ImageBarrier& b) { return b.resource == id; });
    };
    EXPECT_TRUE(touches(passes[1], image));
    EXPECT_FALSE(touches(passes[2], image)) << "already visible to fragment shaders, in the sampled layout";
}

TEST(RenderGraph, APassThatReadsWhatALaterDeclaredPassWritesRunsAfterIt) {
    // The camera's pass is declared first and samples a shadow map declared after it.
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    const ResourceId shadow = graph.create({.name = "shadow map", .format = VK_FORMAT_D32_SFLOAT, .extent = {16, 16}});
    graph.add_pass({"camera", {sampled(shadow), color(output, kClear)}}, kNothing);
    graph.add_pass({"shadow", {depth_stencil(shadow, Use::DepthStencilWrite, kClear, kStore, kClear, kStore)}},
                   kNothing);
    graph.keep(output);
    graph.compile();
    EXPECT_EQ(pass_order(graph), (std::vector<std::string>{"shadow", "camera"}));
    // A depth-only image is sampled in SHADER_READ_ONLY_OPTIMAL.
    const ImageBarrier expected =
        barrier(shadow, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kFragment, VK_ACCESS_2_SHADER_READ_BIT);
    const auto& camera = graph.compiled()[1].barriers;
    EXPECT_NE(std::find(camera.begin(), camera.end(), expected), camera.end());
}

TEST(RenderGraph, LayersAreTrackedOneByOneAndMergedWhenTheyAgree) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId cascades = graph.create({.name = "cascades",
                                              .format = VK_FORMAT_D32_SFLOAT,
                                              .shape = ImageShape::Array2D,
                                              .extent = {32, 32},
                                              .layers = 4});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    for (std::uint32_t layer = 0; layer < 4; ++layer) {
        Access access = depth_stencil(cascades, Use::DepthStencilWrite, kClear, kStore, kClear, kStore);
        access.first_layer = layer;
        access.layer_count = 1;
        graph.add_pass({"cascade " + std::to_string(layer), {access}}, kNothing);
    }
    graph.add_pass({"camera", {sampled(cascades), color(output, kClear)}}, kNothing);
    graph.keep(output);
    graph.compile();
    const auto& passes = graph.compiled();
    ASSERT_EQ(passes.size(), 5u);
    for (std::uint32_t layer = 0; layer < 4; ++layer) {
        ASSERT_EQ(passes[layer].barriers.size(), 1u);
        EXPECT_EQ(passes[layer].barriers[0].first_layer, layer) << "a cascade's pass touches only its layer";
        EXPECT_EQ(passes[layer].barriers[0].layer_count, 1u);
    }
    // The four layers arrive in the same state, so sampling them is one barrier over all four.
    const auto& camera = passes[4].barriers;
    EXPECT_EQ(
        camera[0],
        barrier(cascades, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kFragment, VK_ACCESS_2_SHADER_READ_BIT, 0, 4));
}

TEST(RenderGraph, AMipChainBuiltByBlitsMovesEachMipOnItsOwn) {
    // Mip 0 drawn, each level below blitted from the one above (TransferSrc, TransferDst), then
    // the whole chain sampled.
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId chain =
        graph.create({.name = "chain", .format = VK_FORMAT_R16G16B16A16_SFLOAT, .extent = {16, 16}, .mip_levels = 4});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    graph.add_pass({"base", {color(chain, kClear).mips(0)}}, kNothing);
    for (std::uint32_t level = 1; level < 4; ++level) {
        graph.add_pass({.name = "mip " + std::to_string(level),
                        .accesses = {transfer_src(chain).mips(level - 1), transfer_dst(chain).mips(level)},
                        .renders = false},
                       kNothing);
    }
    graph.add_pass({"sample", {sampled(chain), color(output, kClear)}}, kNothing);
    graph.keep(output);
    graph.compile();
    ASSERT_EQ(pass_order(graph), (std::vector<std::string>{"base", "mip 1", "mip 2", "mip 3", "sample"}));
    const auto& passes = graph.compiled();
    constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    constexpr VkImageLayout kSrc = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    constexpr VkImageLayout kDst = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    constexpr VkImageLayout kShaderRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    EXPECT_EQ(passes[0].barriers,
              (std::vector<ImageBarrier>{
                  on_mips(discard(chain, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage, kColorRW), 0)}));
    // Each blit reads the level above after what wrote it, and drops the old contents of the level it writes.
    EXPECT_EQ(passes[1].barriers,
              (std::vector<ImageBarrier>{
                  on_mips(barrier(chain, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kSrc, kColorStage,
                                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT),
                          0),
                  on_mips(discard(chain, kDst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT), 1),
              }));
    for (std::uint32_t level = 2; level < 4; ++level) {
        EXPECT_EQ(passes[level].barriers,
                  (std::vector<ImageBarrier>{
                      on_mips(barrier(chain, kDst, kSrc, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, kTransfer,
                                      VK_ACCESS_2_TRANSFER_READ_BIT),
                              level - 1),
                      on_mips(discard(chain, kDst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT), level),
                  }))
            << "mip " << level;
    }
    // Sampled whole: mip 0 (drawn, then blitted from), mips 1 and 2 (blitted into and from: one
    // barrier) and mip 3 (only blitted into) come from three states. The blits' barriers already
    // made the writes to mips 0..2 available: only mip 3's write still needs a source access (one
    // that also matches the transfer layouts these leave, as the vendors' best practices want).
    const auto to_sampled = [&](VkImageLayout from, VkPipelineStageFlags2 src, VkAccessFlags2 written) {
        return barrier(chain, from, kShaderRead, src, written, kFragment, VK_ACCESS_2_SHADER_READ_BIT);
    };
    EXPECT_EQ(passes[4].barriers, (std::vector<ImageBarrier>{
                                      on_mips(to_sampled(kSrc, kColorStage | kTransfer, VK_ACCESS_2_NONE), 0),
                                      on_mips(to_sampled(kSrc, kTransfer, VK_ACCESS_2_NONE), 1, 2),
                                      on_mips(to_sampled(kDst, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT), 3),
                                      discard(output, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage, kColorRW),
                                  }));
    EXPECT_TRUE(graph.final_barriers().empty());
}

// The environment cubes' rest: sampled by fragment shaders.
constexpr ImportedState kSampledRest{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kFragment, VK_ACCESS_2_SHADER_READ_BIT};

TEST(RenderGraph, ADrawIntoOneMipOfOneLayerOfAnImportedCubeArrayMovesOnlyThatSubresource) {
    RenderGraph graph;
    graph.begin_frame({32, 32});
    const ResourceId cubes = graph.import("cubes", VK_NULL_HANDLE, VK_FORMAT_R16G16B16A16_SFLOAT, {32, 32},
                                          kSampledRest, kSampledRest, 12, 4);
    graph.add_pass({"face", {color(cubes, VK_ATTACHMENT_LOAD_OP_DONT_CARE).mips(2).layers(7)}}, kNothing);
    graph.compile();
    ASSERT_EQ(graph.compiled().size(), 1u) << "an imported image's writes are wanted";
    // After the fragment shaders that sampled it; nothing to make available (they only read).
    EXPECT_EQ(graph.compiled()[0].barriers,
              (std::vector<ImageBarrier>{
                  on_mips(barrier(cubes, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kFragment,
                                  VK_ACCESS_2_NONE, kColorStage, kColorRW, 7, 1),
                          2)}));
    EXPECT_EQ(
        graph.final_barriers(),
        (std::vector<ImageBarrier>{on_mips(
            barrier(cubes, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    kColorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kFragment, VK_ACCESS_2_SHADER_READ_BIT, 7, 1),
            2)}));
}

TEST(RenderGraph, AnImportedImageLeavesInItsStateEveryMip) {
    // A cube arriving from an upload's copies: the pass blits into mip 0; every mip leaves sampled,
    // the untouched ones (1 and 2, all six faces) in one barrier from where they arrived.
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ImportedState uploaded{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_TRANSFER_WRITE_BIT};
    const ResourceId cube =
        graph.import("cube", VK_NULL_HANDLE, VK_FORMAT_R16G16B16A16_SFLOAT, {16, 16}, uploaded, kSampledRest, 6, 3);
    graph.add_pass({.name = "blit", .accesses = {transfer_dst(cube).mips(0)}, .renders = false}, kNothing);
    graph.compile();
    constexpr VkImageLayout kDst = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    EXPECT_EQ(
        graph.compiled()[0].barriers,
        (std::vector<ImageBarrier>{on_mips(
            barrier(cube, VK_IMAGE_LAYOUT_UNDEFINED, kDst, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, 6),
            0)}));
    const auto leave = [&](VkPipelineStageFlags2 src) {
        return barrier(cube, kDst, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, src, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       kFragment, VK_ACCESS_2_SHADER_READ_BIT, 0, 6);
    };
    EXPECT_EQ(graph.final_barriers(),
              (std::vector<ImageBarrier>{on_mips(leave(VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT), 0),
                                         on_mips(leave(VK_PIPELINE_STAGE_2_COPY_BIT), 1, 2)}));
}

TEST(RenderGraph, MipsOutsideTheChainAreClearErrors) {
    const auto declare = [](const std::function<void(RenderGraph&, ResourceId)>& passes) {
        RenderGraph graph;
        graph.begin_frame({8, 8});
        const ResourceId chain = graph.create(
            {.name = "chain", .format = VK_FORMAT_R16G16B16A16_SFLOAT, .extent = {16, 16}, .mip_levels = 3});
        passes(graph, chain);
        graph.keep(chain);
        graph.compile();
    };
    testing::expect_error_containing(
        [&] {
            declare([](RenderGraph& graph, ResourceId chain) {
                graph.add_pass({.name = "blit", .accesses = {transfer_dst(chain).mips(2, 2)}, .renders = false},
                               kNothing);
            });
        },
        "pass 'blit' uses mips 2..4 of 'chain', which has 3");
    testing::expect_error_containing(
        [&] {
            declare([](RenderGraph& graph, ResourceId chain) {
                graph.add_pass({"draw", {color(chain, kClear)}}, kNothing);
            });
        },
        "pass 'draw' draws into mips 0..3 of 'chain' at once (an attachment is one mip)");
    testing::expect_error_containing(
        [&] {
            declare([](RenderGraph& graph, ResourceId chain) {
                graph.add_pass({"base", {color(chain, kClear).mips(0)}}, kNothing);
                const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
                graph.add_pass({"read", {sampled(chain).mips(0).at(0, 0), color(output, kClear)}}, kNothing);
                graph.keep(output);
            });
        },
        "pass 'read' binds mips 0..1 of 'chain', which has 3 (a binding sees every mip)");
    RenderGraph graph;
    graph.begin_frame({8, 8});
    graph.create({.name = "too deep", .format = VK_FORMAT_R8G8B8A8_UNORM, .extent = {16, 8}, .mip_levels = 6});
    testing::expect_error_containing([&] { graph.compile(); }, "'too deep' has 6 mips, more than a 16x8 image has");
}

TEST(RenderGraph, AFrameImageReadBeforeAnythingWroteItIsAClearError) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId image = graph.create({"light buffer", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    graph.add_pass({"final", {sampled(image), color(output, kClear)}}, kNothing);
    graph.keep(output);
    testing::expect_error_containing([&] { graph.compile(); },
                                     "pass 'final' reads 'light buffer' before any pass wrote it this frame");
}

TEST(RenderGraph, ADependencyCycleIsAClearError) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId x = graph.create({"x", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId y = graph.create({"y", VK_FORMAT_R8G8B8A8_UNORM});
    graph.add_pass({"a", {sampled(x), color(y, kClear)}}, kNothing);
    graph.add_pass({"b", {sampled(y), color(x, kClear)}}, kNothing);
    graph.keep(x);
    testing::expect_error_containing([&] { graph.compile(); }, "cycle");
}

TEST(RenderGraph, TwoLayoutsForOneImageInOnePassIsAClearError) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId image = graph.create({"image", VK_FORMAT_R8G8B8A8_UNORM});
    graph.add_pass({"write", {color(image, kClear)}}, kNothing);
    graph.add_pass({"feedback", {sampled(image), color(image, kLoad)}}, kNothing);
    graph.keep(image);
    testing::expect_error_containing([&] { graph.compile(); }, "uses 'image' in two layouts at once");
}

TEST(RenderGraph, APersistentImageKeepsItsContentsAndLayoutIntoTheNextFrame) {
    RenderGraph graph;
    const ResourceDesc probe{
        .name = "probe", .format = VK_FORMAT_R16G16B16A16_SFLOAT, .extent = {16, 16}, .persistent = true};
    graph.begin_frame({8, 8});
    ResourceId image = graph.create(probe);
    graph.add_pass({"capture", {color(image, kClear)}}, kNothing);
    graph.compile();
    // The next frame only samples it: no error, and the barrier starts from where it was left.
    graph.begin_frame({8, 8});
    image = graph.create(probe);
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    graph.add_pass({"shade", {sampled(image), color(output, kClear)}}, kNothing);
    graph.keep(output);
    graph.compile();
    const auto& barriers = graph.compiled()[0].barriers;
    ASSERT_FALSE(barriers.empty());
    EXPECT_EQ(barriers[0],
              barrier(image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      kColorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kFragment, VK_ACCESS_2_SHADER_READ_BIT));
}

TEST(RenderGraph, AnImportedImageArrivesAndLeavesAsDeclared) {
    // The swapchain image: undefined at the stage the acquire semaphore is waited at, presented after.
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    const ResourceId swapchain =
        graph.import("swapchain", VK_NULL_HANDLE, VK_FORMAT_B8G8R8A8_SRGB, {8, 8},
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE},
                     {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
    graph.add_pass({"scene", {color(output, kClear)}}, kNothing);
    graph.add_pass({.name = "blit", .accesses = {transfer_src(output), transfer_dst(swapchain)}, .renders = false},
                   kNothing);
    graph.compile();
    const auto& blit = graph.compiled()[1].barriers;
    ASSERT_EQ(blit.size(), 2u);
    EXPECT_EQ(blit[1], barrier(swapchain, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                               VK_ACCESS_2_TRANSFER_WRITE_BIT));
    ASSERT_EQ(graph.final_barriers().size(), 1u);
    EXPECT_EQ(graph.final_barriers()[0],
              barrier(swapchain, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE,
                      VK_ACCESS_2_NONE));
}

TEST(RenderGraph, CullsThePassesWhoseOutputsNobodyReads) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId surfaces = graph.create({"surfaces", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId occlusion = graph.create({"occlusion", VK_FORMAT_R8_UNORM});
    const ResourceId blurred = graph.create({"blurred occlusion", VK_FORMAT_R8_UNORM});
    const ResourceId overwritten = graph.create({"overwritten", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    graph.add_pass({"surfaces", {color(surfaces, kClear)}}, kNothing);
    // A chain nobody at the end reads: both links go.
    graph.add_pass({"occlusion", {sampled(surfaces), color(occlusion, kClear)}}, kNothing);
    graph.add_pass({"blur", {sampled(occlusion), color(blurred, kClear)}}, kNothing);
    // Written, then written whole again before anything reads it: the first write goes.
    graph.add_pass({"first write", {color(overwritten, kClear)}}, kNothing);
    graph.add_pass({"second write", {color(overwritten, kClear)}}, kNothing);
    graph.add_pass({"final", {sampled(surfaces), sampled(overwritten), color(output, kClear)}}, kNothing);
    graph.keep(output);
    graph.compile();
    EXPECT_EQ(pass_order(graph), (std::vector<std::string>{"surfaces", "second write", "final"}));
    EXPECT_EQ(graph.culled(), (std::vector<std::string>{"occlusion", "blur", "first write"}));
    // Nothing is kept: nothing runs.
    graph.begin_frame({8, 8});
    const ResourceId lonely = graph.create({"lonely", VK_FORMAT_R8G8B8A8_UNORM});
    graph.add_pass({"unread", {color(lonely, kClear)}}, kNothing);
    graph.compile();
    EXPECT_TRUE(graph.compiled().empty());
    EXPECT_EQ(graph.culled(), (std::vector<std::string>{"unread"}));
}

TEST(RenderGraph, KeepsReadbacksPersistentWritesAndWhatTheyRead) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId depth = graph.create({"depth", kDepth});
    const ResourceId map =
        graph.create({.name = "spot map", .format = VK_FORMAT_D32_SFLOAT, .extent = {16, 16}, .persistent = true});
    const ResourceId copied = graph.create({"copied", VK_FORMAT_R8G8B8A8_UNORM});
    graph.add_pass({"depth", {depth_stencil(depth, Use::DepthStencilWrite, kClear, kStore, kClear, kStore)}}, kNothing);
    graph.add_pass({"cached map", {depth_stencil(map, Use::DepthStencilWrite, kClear, kStore, kClear, kStore)}},
                   kNothing);
    graph.add_pass({"copy source", {sampled(depth), color(copied, kClear)}}, kNothing);
    graph.add_pass({.name = "readback", .accesses = {transfer_src(copied)}, .renders = false, .host_reads = true},
                   kNothing);
    graph.compile();
    EXPECT_EQ(pass_order(graph), (std::vector<std::string>{"depth", "cached map", "copy source", "readback"}));
    EXPECT_TRUE(graph.culled().empty());
}

TEST(RenderGraph, DerivesEachPassesDescriptorSetsFromItsBindings) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId depth = graph.create({"depth", kDepth});
    const ResourceId albedo = graph.create({"albedo", VK_FORMAT_R8G8B8A8_SRGB});
    const ResourceId light = graph.create({"light", VK_FORMAT_R16G16B16A16_SFLOAT});
    const ResourceId output = graph.create({"output", VK_FORMAT_R8G8B8A8_SRGB});
    graph.add_pass({"surfaces",
                    {color(albedo, kClear), color(light, kClear),
                     depth_stencil(depth, Use::DepthStencilWrite, kClear, kStore, kClear, kStore)}},
                   kNothing);
    // Compute: two sampled inputs, a storage image, a binding left to its dummy.
    graph.add_pass({.name = "tiles",
                    .accesses = {compute_sampled(depth).at(1, 0), compute_sampled(albedo).at(1, 1),
                                 sampled_or(kNoResource, Dummy::Texture2D).at(1, 2), storage(light).at(1, 7)},
                    .renders = false},
                   kNothing);
    // Fragment: set 0 of its own, a three-element array with one real image and two dummies.
    graph.add_pass({"resolve",
                    {sampled(light).at(0, 0, Filter::Linear), sampled(depth).at(2, 4),
                     sampled_or(kNoResource, Dummy::DepthArray).at(2, 4).element(1),
                     sampled_or(kNoResource, Dummy::DepthArray).at(2, 4).element(2), color(output, kClear)}},
                   kNothing);
    graph.keep(output);
    graph.compile();
    ASSERT_EQ(pass_order(graph), (std::vector<std::string>{"surfaces", "tiles", "resolve"}));
    const auto& passes = graph.compiled();
    EXPECT_TRUE(passes[0].sets.empty());
    constexpr VkDescriptorType kSampler = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    // The dummy binding is sampled from a fragment shader: it was declared as such.
    EXPECT_EQ(passes[1].sets,
              (std::vector<SetLayoutDesc>{{1,
                                           {{0, kSampler, 1, VK_SHADER_STAGE_COMPUTE_BIT},
                                            {1, kSampler, 1, VK_SHADER_STAGE_COMPUTE_BIT},
                                            {2, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                            {7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT}}}}));
    EXPECT_EQ(passes[2].sets, (std::vector<SetLayoutDesc>{{0, {{0, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT}}},
                                                          {2, {{4, kSampler, 3, VK_SHADER_STAGE_FRAGMENT_BIT}}}}));
    // The bindings order the passes as any access does: the storage image waits for the G-buffer.
    const auto& tiles = passes[1].barriers;
    EXPECT_TRUE(std::any_of(tiles.begin(), tiles.end(), [&](const ImageBarrier& b) {
        return b.resource == light && b.new_layout == VK_IMAGE_LAYOUT_GENERAL;
    }));
}

TEST(RenderGraph, TwoKindsOfImageAtOneBindingIsAClearError) {
    RenderGraph graph;
    graph.begin_frame({8, 8});
    const ResourceId image = graph.create({"image", VK_FORMAT_R8G8B8A8_UNORM});
    const ResourceId other = graph.create({"other", VK_FORMAT_R8G8B8A8_UNORM});
    graph.add_pass({"write", {color(image, kClear)}}, kNothing);
    graph.add_pass({.name = "mixed",
                    .accesses = {compute_sampled(image).at(1, 3), storage_write(other).at(1, 3)},
                    .renders = false,
                    .host_reads = true},
                   kNothing);
    testing::expect_error_containing([&] { graph.compile(); },
                                     "pass 'mixed' binds two kinds of image at set 1, binding 3");
}

} // namespace
} // namespace engine::vulkan
