// Every runtime switch (tier, path, HDR, MSAA, debug view, FXAA, deferred reflections) back and
// forth 100 times on one backend, headless with validation on: each takes effect on the next
// frame, nothing grows from round 10 to round 100, and destroying the backend leaves nothing alive
// (the validation layer's object tracker reports every object still alive at vkDestroyDevice as an
// error, counted in a counter that outlives the backend).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend_test_plans.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"
#include "engine/vulkan/testing.hpp"
#include "test_scenes.hpp"

namespace engine::vulkan {
namespace {

using render::DeferredReflections;
using render::RenderingPath;

struct Settings {
    const char* name;
    int tier;
    std::optional<RenderingPath> path; // nullopt: the tier's
    std::optional<bool> hdr;           // nullopt: the tier's (and the camera's)
    int msaa = 0;                      // 0: the tier's
    DebugView view = DebugView::Shaded;
    bool fxaa = false;
    DeferredReflections reflections = DeferredReflections::BuiltIn;
    // What the frame plan must say, so a switch that silently did nothing fails the test.
    RenderingPath expected_path;
    bool expected_hdr;
};

// One round; the order makes every kind of switch happen in both directions each round.
const std::vector<Settings> kRound = {
    {"tier 1: forward LDR",
     1,
     {},
     {},
     0,
     DebugView::Shaded,
     false,
     DeferredReflections::BuiltIn,
     RenderingPath::Forward,
     false},
    {"tier 2: deferred LDR",
     2,
     {},
     {},
     0,
     DebugView::Shaded,
     false,
     DeferredReflections::BuiltIn,
     RenderingPath::Deferred,
     false},
    {"tier 3: deferred HDR",
     3,
     {},
     {},
     0,
     DebugView::Shaded,
     false,
     DeferredReflections::BuiltIn,
     RenderingPath::Deferred,
     true},
    {"tier 3 forward HDR, 4x MSAA",
     3,
     RenderingPath::Forward,
     {},
     4,
     DebugView::Shaded,
     false,
     DeferredReflections::BuiltIn,
     RenderingPath::Forward,
     true},
    {"tier 2 deferred, normal view",
     2,
     {},
     {},
     0,
     DebugView::Normal,
     false,
     DeferredReflections::BuiltIn,
     RenderingPath::Deferred,
     false},
    {"tier 3 deferred HDR, FXAA, no deferred reflections",
     3,
     {},
     {},
     0,
     DebugView::Shaded,
     true,
     DeferredReflections::NoSupport,
     RenderingPath::Deferred,
     true},
    {"tier 2 forward LDR, 4x MSAA (the view is ignored)", 2, RenderingPath::Forward, false, 4, DebugView::LightOverdraw,
     false, DeferredReflections::BuiltIn, RenderingPath::Forward, false},
    {"tier 2 deferred LDR, FXAA, light overdraw view",
     2,
     {},
     {},
     0,
     DebugView::LightOverdraw,
     true,
     DeferredReflections::BuiltIn,
     RenderingPath::Deferred,
     false},
    {"tier 3 deferred, LDR by override",
     3,
     {},
     false,
     0,
     DebugView::Shaded,
     false,
     DeferredReflections::BuiltIn,
     RenderingPath::Deferred,
     false},
};

bool operator==(const BackendStats& a, const BackendStats& b) {
    return a.buffers == b.buffers && a.images == b.images && a.pipelines == b.pipelines &&
           a.descriptor_sets == b.descriptor_sets && a.retired == b.retired;
}

std::string describe(const BackendStats& s) {
    return std::to_string(s.buffers) + " buffers, " + std::to_string(s.images) + " images, " +
           std::to_string(s.pipelines) + " pipelines, " + std::to_string(s.descriptor_sets) + " descriptor sets, " +
           std::to_string(s.retired) + " retired";
}

// The mixed scene (deferred and forward-only materials, a directional and two point lights; its
// stored file, tests/support/test_scenes.hpp), or another test scene by name,
// planned by the frontend with the given settings applied, as the demo would apply them.
class SwitchingScene {
public:
    explicit SwitchingScene(Backend& backend, const std::string& name = "mixed")
        : world_(engine::testing::open_test_scene(name)), quality_(backend.device_caps()) {
        backend.upload_meshes(world_->meshes);
        backend.upload_textures(world_->textures.all());
        scene::update_world_transforms(world_->registry);
        request_.camera = world_->camera;
        request_.environment = world_->environment;
    }

    const render::FramePlan& plan(Backend& backend, const Settings& settings) {
        quality_.emulate(settings.tier);
        render::TierSettings& tier = quality_.tier(settings.tier);
        tier = render::default_tier_settings(settings.tier);
        if (settings.msaa > 0) tier.msaa_samples = settings.msaa;
        tier.deferred_reflections = settings.reflections;
        request_.aspect = float(backend.output_width()) / float(backend.output_height());
        request_.view = render::resolve_view_settings(quality_, world_->registry.get<scene::Camera>(world_->camera),
                                                      {settings.path, settings.hdr});
        request_.view.debug_view = settings.view;
        request_.view.fxaa = settings.fxaa;
        planner_.plan(world_->registry, world_->materials, world_->meshes, request_, plan_);
        return plan_;
    }

private:
    std::unique_ptr<engine::testing::TestScene> world_;
    render::QualitySettings quality_;
    render::PlanRequest request_;
    render::FramePlanner planner_;
    render::FramePlan plan_;
};

TEST(Switching, EverySwitchBackAndForth100TimesLeaksNoVulkanObjects) {
    constexpr int kRounds = 100;
    auto errors = std::make_shared<std::atomic<std::uint32_t>>(0);
    BackendOptions options = headless(160, 90);
    options.validation_error_count = errors;
    auto backend = std::make_unique<Backend>(options);
    ASSERT_TRUE(backend->device_caps().backend_executes_deferred);
    SwitchingScene scene(*backend);

    // Round 1 checks that every switch took effect on its frame: the plan follows the settings,
    // and the debug views, FXAA and the tier change the image.
    std::vector<RgbaImage> first_round;
    for (const Settings& settings : kRound) {
        const render::FramePlan& plan = scene.plan(*backend, settings);
        EXPECT_EQ(plan.path, settings.expected_path) << settings.name;
        EXPECT_EQ(plan.hdr, settings.expected_hdr) << settings.name;
        // Fused (DeferredPasses), the reflections pass draws the probe boxes alone, so it exists only with boxes.
        const bool boxes_or_sky =
            plan.deferred_passes == render::DeferredPasses::Unity || plan.stats.visible_probes > 0;
        EXPECT_EQ(plan.find_pass(render::PassId::Reflections) != nullptr,
                  plan.path == RenderingPath::Deferred && settings.reflections == DeferredReflections::BuiltIn &&
                      boxes_or_sky)
            << settings.name;
        backend->render(plan, {.capture = true});
        first_round.push_back(backend->captured());
    }
    const auto differs = [&](std::size_t a, std::size_t b) { return first_round[a].pixels != first_round[b].pixels; };
    EXPECT_TRUE(differs(1, 4)) << "the normal view replaces the shaded deferred image";
    EXPECT_TRUE(differs(1, 7)) << "the light overdraw view replaces it too";
    EXPECT_TRUE(differs(2, 5)) << "FXAA changes the HDR deferred image";
    EXPECT_TRUE(differs(0, 6)) << "forward LDR follows the tier (tier 1's BRDF3 vs tier 2 with 4x MSAA)";

    const auto started = std::chrono::steady_clock::now();
    std::optional<BackendStats> after_round_10;
    for (int round = 2; round <= kRounds; ++round) {
        for (const Settings& settings : kRound) backend->render(scene.plan(*backend, settings));
        if (round == 10) after_round_10 = backend->stats();
    }
    const BackendStats after_round_100 = backend->stats();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf(
        "switching: %d rounds of %zu settings in %.1f s (%.2f ms a frame); after round 10: %s; after "
        "round 100: %s\n",
        kRounds - 1, kRound.size(), seconds, 1000.0 * seconds / double((kRounds - 1) * kRound.size()),
        describe(*after_round_10).c_str(), describe(after_round_100).c_str());
    EXPECT_TRUE(after_round_100 == *after_round_10)
        << "after round 10: " << describe(*after_round_10) << "\nafter round 100: " << describe(after_round_100);
    EXPECT_EQ(backend->validation_errors(), 0u) << "while switching";

    backend.reset(); // the device goes: anything still alive is an object-tracker error now
    EXPECT_EQ(errors->load(), 0u) << "validation errors, those reported at teardown included";
}

// Shadow maps go by the tier: after tier 3 (four 2048 cascades) the frames of tier 2 (two 1024
// ones) hold what a backend that only ever drew tier 2 holds. The tier 3 cascade array was made
// for settings that changed, so the graph retires it instead of keeping it in its pool for good.
TEST(Switching, ATierSwitchGivesTheLargerShadowMapsBack) {
    const Settings tier2{"tier 2 deferred LDR",
                         2,
                         RenderingPath::Deferred,
                         false,
                         0,
                         DebugView::Shaded,
                         false,
                         DeferredReflections::BuiltIn,
                         RenderingPath::Deferred,
                         false};
    Settings tier3 = tier2;
    tier3.name = "tier 3 deferred LDR";
    tier3.tier = 3;
    const auto render_frames = [](Backend& backend, SwitchingScene& scene, const Settings& settings) {
        // More frames than are in flight: what was retired is freed by then.
        for (int frame = 0; frame < 4; ++frame) backend.render(scene.plan(backend, settings));
        backend.wait_idle();
        return backend.stats().device_used_bytes;
    };
    Backend only_tier2(headless(160, 90));
    SwitchingScene scene2(only_tier2, "shadows");
    const std::int64_t tier2_bytes = render_frames(only_tier2, scene2, tier2);

    Backend switching(headless(160, 90));
    SwitchingScene scene(switching, "shadows");
    const std::int64_t tier3_bytes = render_frames(switching, scene, tier3);
    const std::int64_t back_bytes = render_frames(switching, scene, tier2);
    // The shadows scene's two directional lights: at tier 3 they share four 2048^2 cascades (the
    // screen-space pass collects one light before the next is drawn), at tier 2 each has two of
    // 1024^2; 16-bit (the tiers' default: prefer_32bit_shadow_maps off).
    EXPECT_GE(tier3_bytes - tier2_bytes, (std::int64_t(4) * 2048 * 2048 - std::int64_t(4) * 1024 * 1024) * 2)
        << "tier 3's cascades are larger";
    // What stays: the frame slots' buffers, which never shrink (tier 3 plans more views), and the
    // frame-size images of tier 3's own passes that tier 2's fused layout and in-pass shadows do
    // not make (the reflection buffer, the screen-space shadows: ~150 KiB at 160x90), kept idle
    // for a switch back. The cascades' 32 MiB are gone.
    EXPECT_GE(back_bytes, tier2_bytes);
    EXPECT_LT(back_bytes - tier2_bytes, std::int64_t(256) * 1024)
        << "tier 3: " << tier3_bytes << " bytes, tier 2 after it: " << back_bytes << ", tier 2 alone: " << tier2_bytes;
    EXPECT_EQ(switching.validation_errors(), 0u);
}

// The check above can fail: a leaked object is reported when the backend destroys its device, and
// the counter the test passed in sees it after the backend is gone.
TEST(Switching, AnObjectLeftAliveIsReportedAtTeardown) {
    auto errors = std::make_shared<std::atomic<std::uint32_t>>(0);
    BackendOptions options = headless(8, 8);
    options.validation_error_count = errors;
    auto backend = std::make_unique<Backend>(options);
    backend->render(sky_plan(false));
    leak_a_sampler_for_test(*backend);
    EXPECT_EQ(errors->load(), 0u) << "a leak is not an error until the device is destroyed";
    backend.reset();
    EXPECT_GE(errors->load(), 1u) << "the object tracker reports the sampler at vkDestroyDevice";
}

} // namespace
} // namespace engine::vulkan
