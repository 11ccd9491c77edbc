// The frame debugger's shown map (FramePlan::shown_map), drawn over the output: a depth view's
// map layer or a screen-space shadow layer as grey (show_map.frag), or an environment map's mip
// as a cross of its six faces (show_cube.frag; the maps are no graph resource: they rest sampled
// between the passes that make them).
#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

void add_shown_map(FrameBuilder& frame) {
    if (frame.setup().probe_face) return;
    const render::FramePlan& plan = frame.plan();
    const render::ShownMap& shown = plan.shown_map;
    if (shown.kind == render::ShownMap::Kind::None) return;
    const ResourceId output = frame.board().get(board::kOutput);
    if (shown.kind == render::ShownMap::Kind::EnvironmentMap) {
        if (shown.index >= render::kEnvironmentMaps) {
            throw Error("backend: the plan shows environment map " + std::to_string(shown.index) + " of " +
                        std::to_string(render::kEnvironmentMaps));
        }
        frame.add_pass({"shown environment map",
                        {sampled_external(frame.setup().environment_maps).at(0, 0, Filter::Trilinear),
                         color(output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                       [shown](PassRecording& rec) {
                           record_output_pass(rec, rec.backend.pipelines.output({.shader = OutputShader::ShownCube,
                                                                                 .slot = shown.index,
                                                                                 .mip = shown.mip,
                                                                                 .layout = rec.layout}));
                       });
        return;
    }
    ResourceId map = kNoResource;
    std::uint32_t layer = 0;
    if (shown.kind == render::ShownMap::Kind::DepthView) {
        map = shown.index < plan.views.size() ? frame.board().find(board::depth_view_map(shown.index)) : kNoResource;
        if (map == kNoResource) {
            throw Error("backend: the plan shows depth view " + std::to_string(shown.index) +
                        ", which it does not draw");
        }
        layer = plan.views[shown.index].layer;
    } else {
        map = frame.board().find(board::kScreenShadows);
        if (map == kNoResource) throw Error("backend: the plan shows screen-space shadows it does not make");
        layer = shown.index;
    }
    frame.add_pass({"shown map", {sampled(map).layer(layer).at(0, 0), color(output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                   [](PassRecording& rec) {
                       record_output_pass(
                           rec, rec.backend.pipelines.output({.shader = OutputShader::ShownMap, .layout = rec.layout}));
                   });
}

} // namespace engine::vulkan
