// The demo scene rendered headless on lavapipe through the demo's own code, with validation on,
// compared with goldens under tests/goldens (regenerate with ENGINE_UPDATE_GOLDENS=1, then look).
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "demo_app.hpp"
#include "golden_image.hpp"

namespace game {
namespace {

// The same driver renders the same pixels; the slack covers other lavapipe/LLVM builds.
constexpr engine::testing::ImageTolerance kTolerance{.max_channel_difference = 3, .max_fraction_off = 0.002};

DemoOptions small_headless(bool hdr) {
    DemoOptions options;
    options.scene = "demo";
    options.headless = true;
    options.width = 160;
    options.height = 90;
    options.frames = 2;
    options.hdr = hdr;
    options.validation = true;
    if (const char* device = std::getenv("ENGINE_DEVICE")) options.device = device;
    return options;
}

class DemoRender : public ::testing::TestWithParam<bool> {};

TEST_P(DemoRender, MatchesGoldenWithoutValidationErrors) {
    const bool hdr = GetParam();
    const DemoRun run = run_demo(small_headless(hdr));
    EXPECT_EQ(run.validation_errors, 0u);
    ASSERT_EQ(run.image.width, 160u);
    ASSERT_EQ(run.image.height, 90u);

    // Not blank: a lit scene has many distinct colours.
    std::set<std::uint32_t> colours;
    for (std::size_t p = 0; p < run.image.pixels.size(); p += 4) {
        colours.insert(run.image.pixels[p] | run.image.pixels[p + 1] << 8 | run.image.pixels[p + 2] << 16);
    }
    EXPECT_GT(colours.size(), 200u);

    const auto comparison =
        engine::testing::compare_with_golden(run.image, hdr ? "demo_forward_hdr" : "demo_forward_ldr", kTolerance);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DemoRender, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

TEST(DemoReport, CarriesTheFieldsToolsRead) {
    const DemoRun run = run_demo(small_headless(false));
    const nlohmann::json& r = run.report;
    EXPECT_EQ(r["scene"], "demo");
    EXPECT_EQ(r["path"], "forward");
    EXPECT_EQ(r["hdr"], false);
    EXPECT_EQ(r["width"], 160);
    EXPECT_EQ(r["height"], 90);
    EXPECT_FALSE(r["device"].get<std::string>().empty());
    EXPECT_EQ(r["validationErrors"], 0);
    // 5 objects in the forward base pass plus the sky.
    EXPECT_EQ(r["drawCalls"]["byPass"]["forwardBase"], 5);
    EXPECT_EQ(r["drawCalls"]["byPass"]["skybox"], 1);
    EXPECT_EQ(r["drawCalls"]["total"], 6);
    EXPECT_GT(r["timings"]["frameMsMedian"].get<double>(), 0.0);
    EXPECT_GT(r["timings"]["cpuFrameMs"].get<double>(), 0.0);
}

TEST(DemoReport, HdrCountsThePostPass) {
    const DemoRun run = run_demo(small_headless(true));
    EXPECT_EQ(run.report["drawCalls"]["byPass"]["post"], 1);
    EXPECT_EQ(run.report["drawCalls"]["total"], 7);
}

} // namespace
} // namespace game
