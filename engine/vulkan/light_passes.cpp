// Deferred lights, per light-volume batch one instanced draw, into RT3 (or, for the light-overdraw
// view, a count per pixel): directional lights full screen where geometry was drawn; point and
// spot volumes either marked first in the stencil (z-fail counting) and shaded where marked, or
// (crossing the near plane) shaded through their back faces.
#include <array>
#include <string>

#include "engine/vulkan/passes.hpp"

namespace engine::vulkan {
namespace {

// Light-volume instances carry their light's index in `material`; the shaders index the lights
// with it, so a bad one is an Error here rather than a read past the buffer.
void check_volume_lights(const render::FramePlan& plan, const render::PassPlan& pass, const render::DrawCommand& draw) {
    if (std::size_t(draw.first_instance) + draw.instance_count > plan.instances.size()) return; // the recorder says so
    for (std::uint32_t i = draw.first_instance; i < draw.first_instance + draw.instance_count; ++i) {
        const std::uint32_t light = plan.objects[plan.instances[i]].material; // instances checked on upload
        if (light >= plan.lights.size()) {
            throw Error("backend: a light volume in pass " + std::string(render::pass_name(pass.id)) + " names light " +
                        std::to_string(light) + " of " + std::to_string(plan.lights.size()));
        }
    }
}

} // namespace

void record_light_tiles(PassInputs& in, VkCommandBuffer cmd, VkExtent2D extent) {
    const render::FramePlan& plan = in.plan;
    const render::PassPlan* pass = plan.find_pass(render::PassId::LightTiles);
    if (!pass) return;
    const bool overdraw = plan.debug_view == DebugView::LightOverdraw;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, in.backend.tiled_pipeline(plan.hdr, overdraw));
    const std::array<VkDescriptorSet, 2> sets = {in.frame.scene_set, in.frame.tiled_inputs};
    const std::uint32_t camera_view = 0; // the camera's constants sit first in the views buffer
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, in.backend.tiled_layout, 0,
                            static_cast<std::uint32_t>(sets.size()), sets.data(), 1, &camera_view);
    const std::uint32_t tile = render::kLightTileSize;
    for (const render::DrawCommand& draw : pass->draws) {
        if (std::size_t(draw.first_instance) + draw.instance_count > plan.instances.size()) {
            throw Error("backend: the tiled lighting names instances " + std::to_string(draw.first_instance) + ".." +
                        std::to_string(draw.first_instance + draw.instance_count) + " of " +
                        std::to_string(plan.instances.size()));
        }
        check_volume_lights(plan, *pass, draw);
        const TiledPushConstants constants{draw.first_instance, draw.instance_count};
        vkCmdPushConstants(cmd, in.backend.tiled_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
        vkCmdDispatch(cmd, (extent.width + tile - 1) / tile, (extent.height + tile - 1) / tile, 1);
    }
}

void record_light_volumes(PassInputs& in, VkExtent2D extent) {
    const render::FramePlan& plan = in.plan;
    DrawRecorder& recorder = in.recorder;
    const bool hdr = plan.hdr;
    const LightTarget target =
        plan.debug_view == DebugView::LightOverdraw ? LightTarget::Overdraw : LightTarget::LightBuffer;
    const auto variant = static_cast<std::uint32_t>(target);
    recorder.bind_deferred_inputs(in.frame.light_inputs);
    // deferred_light.frag declares the draw's light (read by shadowed batches, which set it): every
    // other batch draws with 0 there, never an unset push constant.
    const std::uint32_t no_light = 0;
    vkCmdPushConstants(recorder.cmd(), in.backend.deferred_layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(no_light), &no_light);
    bool stencil_marked = false; // the stencil holds an earlier batch's marks
    for (const render::PassPlan& pass : plan.passes) {
        switch (pass.id) {
            case render::PassId::LightStencil:
                recorder.bind_view(pass.view);
                if (stencil_marked) {
                    // The previous batch's marks would let its pixels pass this batch's test.
                    const VkClearAttachment clear{VK_IMAGE_ASPECT_STENCIL_BIT, 0, {.depthStencil = {1.0f, 0}}};
                    const VkClearRect rect{{{0, 0}, extent}, 0, 1};
                    vkCmdClearAttachments(recorder.cmd(), 1, &clear, 1, &rect);
                }
                recorder.bind_pipeline(in.backend.deferred_pipeline(DeferredShader::LightStencil, hdr, variant));
                for (const render::DrawCommand& draw : pass.draws) {
                    check_volume_lights(plan, pass, draw);
                    recorder.draw(pass, draw);
                }
                stencil_marked = true;
                break;
            case render::PassId::Lights: {
                recorder.bind_view(pass.view);
                for (const render::DrawCommand& draw : pass.draws) {
                    // A batch the stencil pass marked shades only its marked pixels.
                    const DeferredShader shader = draw.mesh == render::kFullscreenTriangle
                                                      ? DeferredShader::LightDirectional
                                                  : draw.stencil_marked ? DeferredShader::LightVolumeMarked
                                                                        : DeferredShader::LightVolume;
                    // A shadowed light (a batch of its own) samples its shadows; overdraw counts need none.
                    std::uint32_t shadows = 0;
                    if (draw.shadowed && target == LightTarget::LightBuffer && draw.light < plan.lights.size()) {
                        const std::uint32_t shadow = plan.lights[draw.light].shadow;
                        const float kernel = shadow < plan.shadows.size() ? plan.shadows[shadow].filter.y : 0.0f;
                        shadows = kShadowedLight | shadow_kernel_variant(kernel);
                    }
                    recorder.bind_pipeline(in.backend.deferred_pipeline(shader, hdr, variant | shadows));
                    check_volume_lights(plan, pass, draw);
                    recorder.draw(pass, draw);
                }
                break;
            }
            default:
                break;
        }
    }
}

} // namespace engine::vulkan
