// Deferred decals (the plan's Decals pass): after the G-buffer's surfaces that receive decals and
// before any lighting, each visible decal's box (the unit cube under the decal's matrix) is drawn
// through its back faces at or behind the geometry, as the probe boxes and light volumes are, so
// a camera inside the box still sees it. decal.frag rebuilds the surface's world position from the
// depth (read-only here, sampled at set 2), keeps the pixels inside the box and blends the decal
// over RT0's diffuse colour and, with a normal map, over RT2's normal, and the ambient in RT3
// towards the decal colour's; RT0's occlusion, RT2's receive-shadows bit and RT1 stay as the
// G-buffer wrote them. The objects that receive no
// decals are drawn after this pass (gbuffer.cpp, add_gbuffer_no_decals) and cover what was
// painted behind them. The forward path draws none (the planner says why: FramePlan::decals_not_drawn).
// `decals.enabled` switches them all.
#include <algorithm>
#include <array>
#include <cmath>

#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

const std::array<render::SettingDecl, 1> kDecalSettings = {{
    {"decals.enabled", render::SettingType::Bool, 0, 1, {1, 1, 1}, "deferred decals (the forward path draws none)"},
}};

namespace {

constexpr VkColorComponentFlags kRgb = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT;

// Over what is there by the decal's coverage (its alpha), in rgb only.
constexpr AttachmentBlend kOver{.blend = true,
                                .src_color = VK_BLEND_FACTOR_SRC_ALPHA,
                                .dst_color = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                .src_alpha = VK_BLEND_FACTOR_ZERO,
                                .dst_alpha = VK_BLEND_FACTOR_ONE,
                                .write_mask = kRgb};

// The decals' pipelines, their family in the pipeline library.
struct DecalPipeline {
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    VkFormat light_format = VK_FORMAT_UNDEFINED; // RT3's
    bool ambient_harmonics = false;              // the plan's (PipelineFormat)
    bool ldr = false;                            // LDR_ENCODED
    bool normal_map = false;                     // NORMAL_MAP: blended over RT2's normal too
    auto operator<=>(const DecalPipeline&) const = default;
};

// decal.frag's push constant: the angle fade's start and end in 1/256 degrees, 16 bits each.
std::uint32_t packed_angle_fade(const render::DecalInfo& decal) {
    const auto fixed = [](float degrees) {
        return static_cast<std::uint32_t>(std::lround(std::clamp(degrees, 0.0f, 180.0f) * 256.0f));
    };
    return fixed(decal.angle_fade_start) | fixed(decal.angle_fade_end) << 16;
}

void record_decals(PassRecording& rec, const render::PassPlan& pass, VkFormat depth_format, VkFormat light_format) {
    rec.draws.bind_view(pass.view);
    const bool ldr = !rec.plan.hdr;
    const bool harmonics = rec.frame.format.ambient_harmonics;
    for (const render::DrawCommand& draw : pass.draws) {
        const render::DecalInfo& decal = rec.plan.decals[draw.decal]; // validate_plan: it exists
        const bool normal_map = decal.normal_map;
        const DecalPipeline key{depth_format, light_format, harmonics, ldr, normal_map};
        rec.draws.bind_pipeline(rec.pipeline(key, [&](PipelineDesc& d) {
            d.vertex_shader = "decal.vert";
            d.fragment_shader = "decal.frag";
            d.color_formats = {kAlbedoFormat, kNormalFormat, light_format};
            d.depth_format = d.stencil_format = depth_format;
            d.depth_write = false;
            d.cull = VK_CULL_MODE_FRONT_BIT;
            d.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
            d.depth_clamp = rec.backend.context->depth_clamp;
            // Without a normal map the normals are left alone.
            d.attachment_blends = {kOver, normal_map ? kOver : AttachmentBlend{.write_mask = 0}, kOver};
            d.constants.set(SpecConstant::NORMAL_MAP, normal_map)
                .set(SpecConstant::LDR_ENCODED, ldr)
                .set(SpecConstant::AMBIENT_HARMONICS, harmonics);
        }));
        rec.draws.bind_material_textures(draw.material);
        const std::uint32_t fade = packed_angle_fade(decal);
        vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(fade), &fade);
        rec.draws.draw(pass, draw);
    }
}

} // namespace

void add_decals(FrameBuilder& frame) {
    const render::PassPlan* pass = frame.plan().find_pass(render::PassId::Decals);
    const Blackboard& board = frame.board();
    if (!pass || !board.has(board::kAlbedo)) return;
    const ResourceId depth = board.get(board::kDepth);
    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    const VkFormat depth_format = frame.setup().depth_stencil_format;
    const VkFormat light_format = frame.hdr() ? frame.setup().hdr_format : kLdrLightFormat;
    frame.add_pass({"decals",
                    {sampled(depth).at(2, 0), color(board.get(board::kAlbedo), load),
                     color(board.get(board::kNormal), load), color(board.get(board::kLightBuffer), load),
                     depth_stencil(depth, Use::DepthReadStencilWrite, load, VK_ATTACHMENT_STORE_OP_NONE, load,
                                   VK_ATTACHMENT_STORE_OP_NONE)}},
                   [pass, depth_format, light_format](PassRecording& rec) {
                       record_decals(rec, *pass, depth_format, light_format);
                   });
}

} // namespace engine::vulkan
