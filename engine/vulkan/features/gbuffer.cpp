// The G-buffer (Unity's deferred geometry pass): opaque and cutout objects with a deferred pass
// write their surface into RT0 (diffuse, occlusion), RT1 (specular, smoothness) and RT2 (normal),
// and their emission + ambient into RT3, the light buffer (exp2(-c) in LDR; the HDR scene colour
// in HDR), with forward.vert and the forward passes' material sampling, so both paths see the
// same surface. Publishes "gbuffer.albedo", ".specular", ".normal" and "light buffer" (and the
// light-overdraw view's count target). A shaded frame with nothing in its G-buffer declares none
// of it: the forward phases clear the depth and colour themselves. In a frame with decals, the
// objects that receive none are drawn by a second pass after them (add_gbuffer_no_decals).
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {
namespace {

bool draws_gbuffer(const render::FramePlan& plan) {
    const render::PassPlan* surfaces = plan.find_pass(render::PassId::GBuffer);
    return (surfaces && !surfaces->draws.empty()) || plan.debug_view != render::DebugView::Shaded ||
           plan.find_pass(render::PassId::Depth) || plan.find_pass(render::PassId::ScreenShadows) ||
           plan.find_pass(render::PassId::Reflections) || plan.find_pass(render::PassId::Final);
}

// The plan's `id` passes (GBuffer, or GBufferNoDecals): each object's surface.
void record_gbuffer(PassRecording& rec, render::PassId id) {
    // Deferred reflections "no support": the variant that reflects the sky into RT3 itself.
    const bool reflections_here = rec.plan.reflections_in_gbuffer;
    for (const render::PassPlan& pass : rec.plan.passes) {
        if (pass.id != id) continue;
        rec.draws.bind_view(pass.view);
        for (const render::DrawCommand& draw : pass.draws) {
            // The variant that samples only the maps the material has (repeats are not rebound).
            rec.draws.bind_pipeline(
                rec.backend.pipelines.deferred({.format = rec.frame.format,
                                                .shader = DeferredShader::GBuffer,
                                                .hdr = rec.plan.hdr,
                                                .layout = rec.layout,
                                                .reflections_here = reflections_here,
                                                .maps = material_maps(rec.plan.materials[draw.material])}));
            rec.draws.bind_material_textures(draw.material);
            rec.draws.draw(pass, draw);
        }
    }
}

} // namespace

void add_gbuffer(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    if (!draws_gbuffer(plan)) {
        if (plan.hdr) frame.board().put(std::string(board::kLightBuffer), frame.board().get(board::kHdrColor));
        return;
    }
    const ResourceId albedo = frame.create({"RT0 albedo, occlusion", kAlbedoFormat}, std::string(board::kAlbedo));
    const ResourceId specular =
        frame.create({"RT1 specular, smoothness", kSpecularFormat}, std::string(board::kSpecular));
    const ResourceId normal = frame.create({"RT2 normal", kNormalFormat}, std::string(board::kNormal));
    ResourceId light_buffer = kNoResource;
    if (plan.hdr) {
        light_buffer = frame.board().get(board::kHdrColor);
        frame.board().put(std::string(board::kLightBuffer), light_buffer);
    } else {
        light_buffer = frame.create({"RT3 light buffer (LDR)", kLdrLightFormat}, std::string(board::kLightBuffer));
    }
    // The light-overdraw view counts the lights per pixel into a target of its own instead of RT3.
    if (plan.debug_view == render::DebugView::LightOverdraw) {
        frame.create({"light overdraw", kOverdrawFormat}, std::string(board::kOverdraw));
    }
    // RT3 starts as no light: 0, or exp2(-0) = 1 in LDR.
    const VkClearColorValue no_light =
        plan.hdr ? VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}} : VkClearColorValue{{1.0f, 1.0f, 1.0f, 1.0f}};
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    frame.add_pass(
        {"gbuffer",
         {color(albedo, clear), color(specular, clear), color(normal, clear), color(light_buffer, clear, no_light),
          depth_stencil(frame.board().get(board::kDepth), Use::DepthStencilWrite, clear, VK_ATTACHMENT_STORE_OP_STORE,
                        clear, VK_ATTACHMENT_STORE_OP_STORE)}},
        [](PassRecording& rec) { record_gbuffer(rec, render::PassId::GBuffer); });
}

void add_gbuffer_no_decals(FrameBuilder& frame) {
    const Blackboard& board = frame.board();
    if (!frame.plan().find_pass(render::PassId::GBufferNoDecals) || !board.has(board::kAlbedo)) return;
    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    const VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
    frame.add_pass({"gbuffer (no decals)",
                    {color(board.get(board::kAlbedo), load), color(board.get(board::kSpecular), load),
                     color(board.get(board::kNormal), load), color(board.get(board::kLightBuffer), load),
                     depth_stencil(board.get(board::kDepth), Use::DepthStencilWrite, load, store, load, store)}},
                   [](PassRecording& rec) { record_gbuffer(rec, render::PassId::GBufferNoDecals); });
}

} // namespace engine::vulkan
