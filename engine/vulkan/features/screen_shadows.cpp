// Screen-space shadows (the plan's ScreenShadows pass, Unity's): per shadowed directional light,
// its shadow term for every pixel from the camera's depth (screen_shadows.frag: the cascade whose
// slice holds the pixel, filtered by the light's kernel), into its layer of one R8 array. A pass
// per layer, after the depth it reads and before the passes that shade; each light's cascades
// after the first's are drawn just before its layer (they share the map's layers). Publishes
// "screen shadows".
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

void add_screen_shadows(FrameBuilder& frame) {
    const render::PassPlan* pass = frame.plan().find_pass(render::PassId::ScreenShadows);
    if (!pass || pass->draws.empty()) return;
    const auto layers = static_cast<std::uint32_t>(pass->draws.size());
    const ResourceId target = frame.create({.name = "screen-space shadows",
                                            .format = kScreenShadowFormat,
                                            .shape = ImageShape::Array2D,
                                            .layers = layers});
    for (std::uint32_t layer = 0; layer < layers; ++layer) {
        add_collected_cascades(frame, pass->draws[layer].light); // every light's but the first
        std::vector<Access> accesses;
        add_gbuffer_inputs(frame.board(), {GBufferInput::Depth}, accesses);
        add_shadow_reads(frame.board(), accesses); // the cascades (published before this)
        Access output = color(target, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
        output.first_layer = layer;
        output.layer_count = 1;
        accesses.push_back(output);
        frame.add_pass(
            {"screen shadows " + std::to_string(layer), std::move(accesses)}, [pass, layer](PassRecording& rec) {
                rec.draws.bind_view(0);
                const render::DrawCommand& draw = pass->draws[layer];
                const std::uint32_t kernel = rec.plan.light_info[draw.light].shadow_kernel;
                rec.draws.bind_pipeline(rec.backend.pipelines.deferred({.format = rec.frame.format,
                                                                        .shader = DeferredShader::ScreenShadows,
                                                                        .hdr = false,
                                                                        .layout = rec.layout,
                                                                        .kernel = kernel}));
                rec.draws.draw(*pass, draw);
            });
    }
    frame.board().put(std::string(board::kScreenShadows), target);
}

} // namespace engine::vulkan
