// Tiled deferred lighting (beyond Unity; the plan's LightTiles pass): one compute dispatch bins
// the unshadowed lights into 16x16 screen tiles by each tile's depth bounds and shades every
// pixel with its tile's lights (shaders/tiled_lighting.glsl), loading and storing RT3 as a
// storage image (the overdraw view: it writes every pixel's count). The shadowed lights' volumes
// follow in the lighting pass.
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {
namespace {

void record_light_tiles(PassRecording& rec, const render::PassPlan& pass) {
    const render::FramePlan& plan = rec.plan;
    const bool overdraw = plan.debug_view == render::DebugView::LightOverdraw;
    vkCmdBindPipeline(rec.cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                      rec.backend.pipelines.tiled({.brdf = rec.frame.format.brdf,
                                                   .hdr_format = rec.frame.format.hdr_format,
                                                   .hdr = plan.hdr,
                                                   .overdraw = overdraw,
                                                   .layout = rec.layout}));
    const std::uint32_t tile = render::kLightTileSize;
    const VkExtent2D extent = rec.frame.output;
    for (const render::DrawCommand& draw : pass.draws) {
        const TiledPushConstants constants{draw.first_instance, draw.instance_count};
        vkCmdPushConstants(rec.cmd, rec.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
        vkCmdDispatch(rec.cmd, (extent.width + tile - 1) / tile, (extent.height + tile - 1) / tile, 1);
    }
}

} // namespace

void add_tiled_lighting(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    const render::PassPlan* pass = plan.find_pass(render::PassId::LightTiles);
    if (!pass || pass->draws.empty() || plan.debug_view == render::DebugView::Emission) return;
    if (!frame.board().has(board::kAlbedo)) return;
    if (!frame.setup().tiled_lighting) {
        throw Error(
            "backend: the plan has tiled lighting, which this device cannot run (no storage image support for the "
            "light buffer formats)");
    }
    const Blackboard& published = frame.board();
    const bool overdraw = plan.debug_view == render::DebugView::LightOverdraw;
    const ResourceId target = published.get(overdraw ? board::kOverdraw : board::kLightBuffer);
    std::vector<Access> accesses;
    const std::string_view inputs[] = {board::kDepth, board::kAlbedo, board::kSpecular, board::kNormal};
    for (std::uint32_t b = 0; b < 4; ++b) accesses.push_back(compute_sampled(published.get(inputs[b])).at(1, b));
    accesses.push_back((overdraw ? storage_write(target) : storage(target)).at(1, kTiledTargetBinding));
    frame.add_pass({.name = "light tiles", .accesses = std::move(accesses), .renders = false},
                   [pass](PassRecording& rec) { record_light_tiles(rec, *pass); });
}

} // namespace engine::vulkan
