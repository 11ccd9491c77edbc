// The post pass into the 8-bit output: the HDR resolve (values clamped, as Unity's built-in path
// shows an HDR camera without post-processing), or FXAA (the deferred path's anti-aliasing: from
// "ldr colour" in LDR, from the HDR colour in one pass with the resolve). Set 0 binding 0 is the
// image it reads (post.frag, fxaa.frag), filtered: FXAA reads between texels.
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

void add_post(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    const Blackboard& published = frame.board();
    const bool fxaa = plan.fxaa && plan.path == render::RenderingPath::Deferred;
    if (!plan.hdr && !fxaa) return;
    if (plan.hdr && !plan.find_pass(render::PassId::Post)) {
        throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    }
    // A deferred debug view shows its target instead.
    if (plan.path == render::RenderingPath::Deferred && plan.debug_view != render::DebugView::Shaded &&
        published.has(board::kAlbedo)) {
        return;
    }
    const ResourceId source = published.get(plan.hdr ? board::kHdrColor : board::kLdrColor);
    frame.add_pass({"post",
                    {sampled(source).at(0, 0, Filter::Linear),
                     color(published.get(board::kOutput), VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                   [fxaa](PassRecording& rec) {
                       record_output_pass(
                           rec, rec.backend.pipelines.output(
                                    {.shader = fxaa ? OutputShader::Fxaa : OutputShader::Post, .layout = rec.layout}));
                   });
}

} // namespace engine::vulkan
