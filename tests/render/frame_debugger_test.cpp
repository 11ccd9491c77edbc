// plan_until_event on hand-made plans: which draws survive a cut, which presenting passes stay,
// and which target a G-buffer cut shows. No device.
#include <gtest/gtest.h>

#include "engine/render/frame_debugger.hpp"

namespace engine::render {
namespace {

std::vector<DrawCommand> draws(std::size_t n) {
    std::vector<DrawCommand> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i].material = static_cast<std::uint32_t>(i);
    return out;
}

FramePlan deferred_plan() {
    FramePlan plan;
    plan.path = RenderingPath::Deferred;
    plan.passes = {
        {PassId::GBuffer, draws(3)}, {PassId::Lights, draws(2)}, {PassId::Final, draws(1)}, {PassId::Skybox, draws(1)}};
    return plan;
}

std::vector<std::size_t> counts(const FramePlan& plan) {
    std::vector<std::size_t> out;
    for (const PassPlan& pass : plan.passes) out.push_back(pass.draws.size());
    return out;
}

TEST(FrameDebugger, ACutInsideTheGBufferKeepsItsFirstDrawsAndShowsRt0) {
    const FramePlan cut = plan_until_event(deferred_plan(), 1);
    EXPECT_EQ(counts(cut), (std::vector<std::size_t>{2, 0, 1, 0})) << "the final decode stays";
    EXPECT_EQ(cut.passes[0].draws[1].material, 1u);
    EXPECT_EQ(cut.debug_view, DebugView::Rt0Rgb);
    EXPECT_EQ(plan_until_event(deferred_plan(), 2).debug_view, DebugView::Rt0Rgb) << "its last draw too";
    FramePlan normals = deferred_plan();
    normals.debug_view = DebugView::Rt2Rgb;
    EXPECT_EQ(plan_until_event(normals, 1).debug_view, DebugView::Rt2Rgb) << "a target the user picked stays";
}

TEST(FrameDebugger, ACutAmongTheLightsShowsTheShadedImageSoFar) {
    const FramePlan cut = plan_until_event(deferred_plan(), 3);
    EXPECT_EQ(counts(cut), (std::vector<std::size_t>{3, 1, 1, 0}));
    EXPECT_EQ(cut.debug_view, DebugView::Shaded);
}

TEST(FrameDebugger, TheLastEventOrLaterIsTheWholeFrame) {
    const FramePlan whole = deferred_plan();
    for (const std::size_t event : {whole.draw_call_count() - 1, whole.draw_call_count() + 10}) {
        const FramePlan cut = plan_until_event(whole, event);
        EXPECT_EQ(counts(cut), counts(whole));
        EXPECT_EQ(cut.debug_view, DebugView::Shaded);
    }
}

TEST(FrameDebugger, ForwardKeepsThePostResolveAfterTheCut) {
    FramePlan plan;
    plan.path = RenderingPath::Forward;
    plan.hdr = true;
    plan.passes = {{PassId::ForwardBase, draws(2)}, {PassId::Skybox, draws(1)}, {PassId::Post, draws(1)}};
    const FramePlan cut = plan_until_event(plan, 0);
    EXPECT_EQ(counts(cut), (std::vector<std::size_t>{1, 0, 1}));
    EXPECT_EQ(cut.debug_view, DebugView::Shaded) << "forward has no G-buffer to show";
}

} // namespace
} // namespace engine::render
