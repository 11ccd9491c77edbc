// The yardstick (issue 26's floor to measure passes against; `tools/dev bench`): with
// `yardstick.pass` set, every frame also runs, at the output's size, passes that do the least a
// pass of their kind can do, timed like any other pass (FrameResult::pass_ms, the report's
// byPass). Nothing reads their targets; they are kept so the graph does not cull them.
//   1  "yardstick: fill"          one RGBA8 target, a constant colour, one full-screen triangle (F)
//   2  then "yardstick: blend"    the same colour blended over it (alpha one half)
//   3  "yardstick: gbuffer fill"  the four G-buffer targets in their formats, constant values
// Off (0) at every tier: a frame pays nothing for it.
#include <array>

#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {

const std::array<render::SettingDecl, 1> kYardstickSettings = {{
    {"yardstick.pass",
     render::SettingType::Int,
     0,
     3,
     {0, 0, 0},
     "bench floor passes: 1 fill (F), 2 fill + blended fill, 3 G-buffer fill"},
}};

namespace {

enum class Yardstick : std::uint8_t { Fill, Blend, GBufferFill };

// The yardstick's pipelines, their family in the pipeline library.
struct YardstickPipeline {
    Yardstick kind = Yardstick::Fill;
    auto operator<=>(const YardstickPipeline&) const = default;
};

void add_yardstick_pass(FrameBuilder& frame, const char* name, Yardstick kind, std::vector<Access> targets) {
    for (const Access& target : targets) frame.graph().keep(target.resource);
    frame.add_pass({name, std::move(targets)}, [kind](PassRecording& rec) {
        rec.draws.bind_pipeline(rec.pipeline(YardstickPipeline{kind}, [&](PipelineDesc& d) {
            d.vertex_shader = "yardstick.vert";
            d.mesh_vertices = false;
            d.cull = VK_CULL_MODE_NONE;
            d.depth_test = false;
            d.depth_write = false;
            if (kind == Yardstick::GBufferFill) {
                d.fragment_shader = "yardstick_gbuffer.frag";
                d.color_formats = {kAlbedoFormat, kSpecularFormat, kNormalFormat, kLdrLightFormat};
            } else {
                d.fragment_shader = "yardstick_fill.frag";
                d.color_formats = {VK_FORMAT_R8G8B8A8_UNORM};
                d.blend = kind == Yardstick::Blend;
                d.src_color = VK_BLEND_FACTOR_SRC_ALPHA;
                d.dst_color = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            }
        }));
        rec.draws.draw_fullscreen();
    });
}

} // namespace

void add_yardstick(FrameBuilder& frame) {
    const render::SettingValues& settings = frame.plan().settings;
    const int pass = settings.has("yardstick.pass") ? settings.get_int("yardstick.pass") : 0;
    if (pass == 0 || frame.setup().probe_face) return; // a probe's capture is no frame to measure
    const VkAttachmentLoadOp dont_care = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    if (pass == 3) {
        std::vector<Access> targets;
        for (const auto& [label, format] :
             {std::pair{"yardstick RT0", kAlbedoFormat}, std::pair{"yardstick RT1", kSpecularFormat},
              std::pair{"yardstick RT2", kNormalFormat}, std::pair{"yardstick RT3", kLdrLightFormat}}) {
            targets.push_back(color(frame.create({label, format}), dont_care));
        }
        add_yardstick_pass(frame, "yardstick: gbuffer fill", Yardstick::GBufferFill, std::move(targets));
        return;
    }
    const ResourceId target = frame.create({"yardstick colour", VK_FORMAT_R8G8B8A8_UNORM});
    add_yardstick_pass(frame, "yardstick: fill", Yardstick::Fill, {color(target, dont_care)});
    if (pass == 2) {
        add_yardstick_pass(frame, "yardstick: blend", Yardstick::Blend, {color(target, VK_ATTACHMENT_LOAD_OP_LOAD)});
    }
}

} // namespace engine::vulkan
