// Deferred lighting (Unity's light pass): per light-volume batch one instanced draw into RT3 (or,
// for the light-overdraw view, a count per pixel): directional lights full screen where geometry
// was drawn; point and spot volumes either marked first in the stencil (z-fail counting) and
// shaded where marked, or (crossing the near plane) shaded through their back faces. The lights
// read the surfaces and the depth (world positions) and test against the depth, read-only, while
// the stencil takes the volumes' marks. The pass's first draw adds the deferred reflections.
// The fused layout (render::DeferredPasses::Fused): in LDR the composite (the final pass's draw)
// has a pass of its own here, "composite", and the light pass draws the other lights, or is not
// added when there are none; in HDR the composite is this pass's first draw, with the first directional light of one.
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {
namespace {

// The reflection buffer into RT3, like a light (exp2 in LDR).
void record_reflections_to_light(PassRecording& rec) {
    rec.draws.bind_view(0);
    const std::uint32_t no_probe = 0;
    vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(no_probe), &no_probe);
    rec.draws.bind_pipeline(rec.backend.pipelines.deferred({.format = rec.frame.format,
                                                            .shader = DeferredShader::ReflectionsToLight,
                                                            .hdr = rec.plan.hdr,
                                                            .layout = rec.layout,
                                                            .target = LightTarget::LightBuffer}));
    rec.draws.draw_fullscreen();
}

// HDR fused: the Lights draw the composite takes, the first full-screen batch (one shadowed light,
// or up to kCompositeLights unshadowed ones, as the planner gives LDR's composite); or null.
const render::DrawCommand* composite_light(const render::FramePlan& plan) {
    for (const render::PassPlan& pass : plan.passes) {
        if (pass.id != render::PassId::Lights) continue;
        for (const render::DrawCommand& draw : pass.draws) {
            if (draw.mesh == render::kFullscreenTriangle && draw.instance_count <= render::kCompositeLights)
                return &draw;
        }
    }
    return nullptr;
}

void record_light_volumes(PassRecording& rec, const render::DrawCommand* skipped) {
    const render::FramePlan& plan = rec.plan;
    DrawRecorder& recorder = rec.draws;
    const bool hdr = plan.hdr;
    const LightTarget target =
        plan.debug_view == render::DebugView::LightOverdraw ? LightTarget::Overdraw : LightTarget::LightBuffer;
    const DeferredPipelineKey lights{.format = rec.frame.format, .hdr = hdr, .layout = rec.layout, .target = target};
    // deferred_light.frag declares the draw's light (read by shadowed batches, which set it): every
    // other batch draws with 0 there, never an unset push constant.
    const std::uint32_t no_light = 0;
    vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(no_light), &no_light);
    // The stencil pass before this one, whose marks would let its pixels pass this batch's test.
    const render::PassPlan* marked = nullptr;
    for (const render::PassPlan& pass : plan.passes) {
        switch (pass.id) {
            case render::PassId::LightStencil: {
                if (marked != nullptr) {
                    // Its draws again, zeroing where they counted: exactly the stencil they changed,
                    // where a clear of the attachment inside the pass would write every pixel.
                    DeferredPipelineKey reset = lights;
                    reset.shader = DeferredShader::LightStencilReset;
                    recorder.bind_view(marked->view);
                    recorder.bind_pipeline(rec.backend.pipelines.deferred(reset));
                    for (const render::DrawCommand& draw : marked->draws) recorder.draw(*marked, draw);
                }
                recorder.bind_view(pass.view);
                DeferredPipelineKey stencil = lights;
                stencil.shader = DeferredShader::LightStencil;
                recorder.bind_pipeline(rec.backend.pipelines.deferred(stencil));
                for (const render::DrawCommand& draw : pass.draws) recorder.draw(pass, draw);
                marked = &pass;
                break;
            }
            case render::PassId::Lights: {
                recorder.bind_view(pass.view);
                for (const render::DrawCommand& draw : pass.draws) {
                    if (&draw == skipped) continue; // the composite drew it
                    // A batch the stencil pass marked shades only its marked pixels.
                    DeferredPipelineKey key = lights;
                    key.shader = draw.mesh == render::kFullscreenTriangle ? DeferredShader::LightDirectional
                                 : draw.stencil_marked                    ? DeferredShader::LightVolumeMarked
                                                                          : DeferredShader::LightVolume;
                    // A shadowed light (a batch of its own) samples its shadows; overdraw counts need none.
                    if (draw.shadowed && target == LightTarget::LightBuffer) {
                        key.shadowed = true;
                        key.cascades_here =
                            key.shader == DeferredShader::LightDirectional && !plan.screen_space_shadows;
                        key.kernel = plan.light_info[draw.light].shadow_kernel;
                    }
                    recorder.bind_pipeline(rec.backend.pipelines.deferred(key));
                    recorder.draw(pass, draw);
                }
                break;
            }
            default:
                break;
        }
    }
}

} // namespace

CompositeReflections composite_reflections(const FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    if (frame.board().has(board::kReflections)) return CompositeReflections::BoxesOverSky;
    const bool reflects = plan.constants.reflections.x > 0.0f && !plan.reflections_in_gbuffer;
    return reflects ? CompositeReflections::Sky : CompositeReflections::None;
}

bool composite_pass_runs(const render::FramePlan& plan) {
    return plan.deferred_passes == render::DeferredPasses::Fused && !plan.hdr && plan.find_pass(render::PassId::Final);
}

void record_composite(PassRecording& rec, const render::DrawCommand& draw, CompositeReflections reflections) {
    const bool light = draw.light != render::kNoLight;
    if (!light && reflections == CompositeReflections::None && !rec.plan.hdr) {
        // Nothing to add to the decode (the peer scene: no directional light, no reflections):
        // Unity's final pass, which reads RT3 alone, not the whole G-buffer.
        rec.draws.bind_pipeline(rec.backend.pipelines.deferred(
            {.format = rec.frame.format, .shader = DeferredShader::Final, .hdr = false, .layout = rec.layout}));
        rec.draws.draw_fullscreen();
        return;
    }
    rec.draws.bind_pipeline(rec.backend.pipelines.deferred(
        {.format = rec.frame.format,
         .shader = DeferredShader::Composite,
         .hdr = rec.plan.hdr,
         .layout = rec.layout,
         .shadowed = light && draw.shadowed,
         .cascades_here = !rec.plan.screen_space_shadows,
         .kernel = light && draw.shadowed ? rec.plan.light_info[draw.light].shadow_kernel : 0u,
         .reflections = reflections,
         .lights = light ? draw.instance_count : 0u}));
    vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(draw.light), &draw.light);
    rec.draws.draw_fullscreen(light ? draw.first_instance : 0u); // the batch's lights are its instances
}

namespace {

// Fused LDR: the composite in a pass of its own (the final pass's draw) into the output (or FXAA's
// LDR colour) where geometry was drawn, then the sky where none was, both by the depth test
// (read-only: the composite samples the depth too). The forward phases then load it, when they
// have objects to draw; they write the depth, hence the pass of its own.
void add_composite_pass(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    Blackboard& published = frame.board();
    const ResourceId target =
        plan.fxaa ? frame.create({"LDR colour before FXAA", kOutputFormat}, std::string(board::kLdrColor))
                  : published.get(board::kOutput);
    std::vector<Access> accesses;
    add_gbuffer_inputs(published,
                       {GBufferInput::Depth, GBufferInput::Albedo, GBufferInput::Specular, GBufferInput::Normal,
                        GBufferInput::LightBuffer, GBufferInput::Reflections},
                       accesses);
    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    accesses.push_back(depth_stencil(published.get(board::kDepth), Use::DepthReadStencilWrite, load,
                                     VK_ATTACHMENT_STORE_OP_NONE, load, VK_ATTACHMENT_STORE_OP_NONE));
    accesses.push_back(color(target, VK_ATTACHMENT_LOAD_OP_DONT_CARE)); // every pixel: lit or sky
    add_shadow_reads(published, accesses);
    const CompositeReflections reflections = composite_reflections(frame);
    frame.add_pass({"composite", std::move(accesses)}, [reflections](PassRecording& rec) {
        const render::PassPlan* final_pass = rec.plan.find_pass(render::PassId::Final);
        if (!final_pass) return;
        rec.draws.bind_view(final_pass->view);
        for (const render::DrawCommand& draw : final_pass->draws) record_composite(rec, draw, reflections);
        if (const render::PassPlan* sky = rec.plan.find_pass(render::PassId::Skybox)) record_forward_draws(rec, *sky);
    });
}

void add_light_pass(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    const Blackboard& published = frame.board();
    const bool overdraw = plan.debug_view == render::DebugView::LightOverdraw;
    // The tiled lighting's dispatch, when it ran, wrote the overdraw count first.
    const render::PassPlan* tiles = plan.find_pass(render::PassId::LightTiles);
    const bool tiled = tiles && !tiles->draws.empty() && plan.debug_view != render::DebugView::Emission;
    const bool reflections = published.has(board::kReflections);
    const bool fused = plan.deferred_passes == render::DeferredPasses::Fused;
    const bool lights = plan.find_pass(render::PassId::Lights) || plan.find_pass(render::PassId::LightStencil);
    // Fused LDR: the composite (its own pass) reflects; a frame without other lights needs no pass.
    if (fused && !plan.hdr && !lights) return;
    const CompositeReflections composite = composite_reflections(frame);
    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    std::vector<Access> accesses;
    add_gbuffer_inputs(published,
                       {GBufferInput::Depth, GBufferInput::Albedo, GBufferInput::Specular, GBufferInput::Normal,
                        GBufferInput::Reflections},
                       accesses);
    accesses.push_back(depth_stencil(published.get(board::kDepth), Use::DepthReadStencilWrite, load,
                                     VK_ATTACHMENT_STORE_OP_NONE, load, VK_ATTACHMENT_STORE_OP_DONT_CARE));
    accesses.push_back(overdraw ? color(published.get(board::kOverdraw), tiled ? load : VK_ATTACHMENT_LOAD_OP_CLEAR)
                                : color(published.get(board::kLightBuffer), load));
    add_shadow_reads(published, accesses);
    frame.add_pass({"lighting", std::move(accesses)}, [reflections, fused, composite](PassRecording& rec) {
        // The emission view shows RT3 before any light.
        if (rec.plan.debug_view == render::DebugView::Emission) return;
        const render::DrawCommand* skipped = nullptr;
        if (fused && rec.plan.hdr) {
            // The composite: the reflections with the first directional light (if any), added.
            skipped = composite_light(rec.plan);
            render::DrawCommand draw{render::kFullscreenTriangle};
            if (skipped) {
                draw = *skipped;
                draw.light = rec.plan.volume_lights[skipped->first_volume_light]; // the composite reads it by index
            }
            if (skipped || composite != CompositeReflections::None) {
                rec.draws.bind_view(0);
                record_composite(rec, draw, composite);
            }
        } else if (!fused && reflections && rec.plan.debug_view != render::DebugView::ProbeWeights) {
            record_reflections_to_light(rec);
        }
        record_light_volumes(rec, skipped);
    });
}

} // namespace

void add_deferred_lighting(FrameBuilder& frame) {
    if (!frame.board().has(board::kAlbedo)) return;
    add_light_pass(frame);
    if (composite_pass_runs(frame.plan())) add_composite_pass(frame);
}

} // namespace engine::vulkan
