// The deferred path on lavapipe with validation on: the same image as the forward path (parity),
// the light-volume stencil culling, the debug views and goldens of the demo scene. The built-in
// scenes are rendered through the engine's render harness (tests/support/render_harness.hpp), as
// the demo's run loop renders them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/geometry/primitives.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/light_volumes.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"
#include "golden_image.hpp"
#include "headless_runs.hpp"
#include "render_harness.hpp"

namespace {

using engine::assets::RgbaImage;
using engine::render::DebugView;
using engine::render::FramePlan;
using engine::render::PassId;
using engine::render::RenderingPath;
using engine::testing::RenderRun;
using engine::testing::RenderSettings;

// The parity bar: forward and deferred differ by at most 2/255 (HDR) or 4/255 (LDR, whose
// light buffer is exp2-encoded in 10 bits) on at least 99.9% of the pixels.
constexpr engine::testing::ImageTolerance kHdrParity{.max_channel_difference = 2, .max_fraction_off = 0.001};
constexpr engine::testing::ImageTolerance kLdrParity{.max_channel_difference = 4, .max_fraction_off = 0.001};
// Goldens: the same driver renders the same pixels; the slack covers other lavapipe/LLVM builds.
constexpr engine::testing::ImageTolerance kGolden{.max_channel_difference = 3, .max_fraction_off = 0.002};

using engine::testing::headless_backend;
engine::vulkan::BackendOptions headless(std::uint32_t width, std::uint32_t height) {
    return headless_backend(width, height);
}

engine::render::ShadowSwitch shadow_switch(const char* name) {
    const std::optional<engine::render::ShadowSwitch> shadows = engine::render::shadow_switch_from_name(name);
    if (!shadows) throw std::invalid_argument(std::string("not a shadow switch: ") + name);
    return *shadows;
}

// Two frames at 160x90 (the demo's --frames 2), a path, HDR on or off, the shadow switch.
RenderSettings scene_settings(bool hdr, RenderingPath path, const char* shadows = "scene") {
    RenderSettings settings;
    settings.frames = 2;
    settings.hdr = hdr;
    settings.path = path;
    settings.shadows = shadow_switch(shadows);
    // Deferred lights every visible light per pixel; forward must too for the images to match.
    settings.pixel_lights = 64;
    return settings;
}

RenderRun render(const char* scene, const RenderSettings& settings) {
    return engine::testing::render_scene(scene, settings);
}

std::size_t distinct_colours(const RgbaImage& image) {
    std::set<std::uint32_t> colours;
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) {
        colours.insert(image.pixels[p] | image.pixels[p + 1] << 8 | image.pixels[p + 2] << 16);
    }
    return colours.size();
}

void write_for_review(const RgbaImage& image, const std::string& name) {
    engine::assets::write_png(engine::testing::output_path(name + ".png"), image);
}

// A failed comparison's images, for review: both sides and their difference.
void write_comparison_for_review(const std::string& name, const RgbaImage& a, const char* a_name, const RgbaImage& b,
                                 const char* b_name, const RgbaImage& difference) {
    write_for_review(a, name + "_" + a_name);
    write_for_review(b, name + "_" + b_name);
    write_for_review(difference, name + "_difference");
}

// ---------------------------------------------------------------------------------------------
// Parity: the built-in scenes, forward and deferred, rendered as the demo's run loop renders them.

// Every scene, the 30+ light ones included, is held to the bounds: the LDR light buffer
// rounds each light's exp2(-light) to its nearest 10-bit code itself (shaders/ldr_light_buffer.glsl),
// so the driver's rounding (lavapipe rounds up) adds no bias per light.
struct ParityCase {
    const char* scene;
    bool hdr;
    const char* shadows = "scene"; // --shadows: "on" gives every light soft shadows
};

class DeferredParity : public ::testing::TestWithParam<ParityCase> {};

TEST_P(DeferredParity, MatchesTheForwardPath) {
    const ParityCase c = GetParam();
    const RenderRun forward = render(c.scene, scene_settings(c.hdr, RenderingPath::Forward, c.shadows));
    const RenderRun deferred = render(c.scene, scene_settings(c.hdr, RenderingPath::Deferred, c.shadows));
    EXPECT_EQ(forward.plan.path, RenderingPath::Forward);
    ASSERT_EQ(deferred.plan.path, RenderingPath::Deferred) << deferred.plan.path_fallback_reason;
    EXPECT_EQ(deferred.validation_errors, 0u);
    EXPECT_GT(distinct_colours(deferred.image), 100u);
    engine::assets::RgbaImage difference;
    // The Reflections scene differs by design (its probes' grown boxes); with one box-projected
    // probe and no blending both paths must agree as the other scenes do.
    const auto comparison =
        engine::testing::compare_images(deferred.image, forward.image, c.hdr ? kHdrParity : kLdrParity, &difference);
    const std::string name = std::string("parity_") + c.scene + (c.hdr ? "_hdr" : "_ldr") +
                             (std::string(c.shadows) == "on" ? "_shadows" : "");
    if (!comparison.passed) {
        write_comparison_for_review(name, forward.image, "forward", deferred.image, "deferred", difference);
    }
    std::printf("parity %s %s: %s\n", c.scene, c.hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << c.scene << (c.hdr ? " HDR: " : " LDR: ") << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, DeferredParity,
    ::testing::Values(ParityCase{"demo", false}, ParityCase{"demo", true}, ParityCase{"shadows", false},
                      ParityCase{"shadows", true}, ParityCase{"spotlights", false}, ParityCase{"spotlights", true},
                      ParityCase{"mixed", false}, ParityCase{"mixed", true}, ParityCase{"reflections-one-probe", false},
                      ParityCase{"reflections-one-probe", true}, ParityCase{"manylights", false},
                      ParityCase{"manylights", true}, ParityCase{"peer", false}, ParityCase{"peer", true},
                      // Every light shadowed: ten spot maps; a directional light's cascades and
                      // two point lights' cube faces.
                      ParityCase{"spotlights", false, "on"}, ParityCase{"spotlights", true, "on"},
                      ParityCase{"mixed", false, "on"}, ParityCase{"mixed", true, "on"}),
    [](const auto& info) {
        std::string scene = info.param.scene;
        std::erase(scene, '-');
        return scene + (info.param.hdr ? "Hdr" : "Ldr") + (std::string(info.param.shadows) == "on" ? "Shadows" : "");
    });

// The fused layout (render::DeferredPasses::Fused, tiers 1-2) against Unity's: the same terms from
// the same functions, so the images agree but for the LDR light buffer's rounding, which Unity's
// layout applies to each full-screen term (up to three 10-bit roundings of exp2(-light) fewer:
// at most 2/255 apart here) and the order in which HDR's half floats add. Scenes with probe boxes (the
// buffer's alpha then keeps their cover), shadowed directional lights and many lights.
struct LayoutCase {
    const char* scene;
    bool hdr;
    const char* shadows = "scene";
};

class FusedLayout : public ::testing::TestWithParam<LayoutCase> {};

TEST_P(FusedLayout, MatchesUnitysLayout) {
    const LayoutCase c = GetParam();
    RenderSettings settings = scene_settings(c.hdr, RenderingPath::Deferred, c.shadows);
    settings.deferred_passes = engine::render::DeferredPasses::Unity;
    const RenderRun unity = render(c.scene, settings);
    settings.deferred_passes = engine::render::DeferredPasses::Fused;
    const RenderRun fused = render(c.scene, settings);
    ASSERT_EQ(fused.plan.path, RenderingPath::Deferred);
    EXPECT_EQ(unity.plan.deferred_passes, engine::render::DeferredPasses::Unity);
    EXPECT_EQ(fused.plan.deferred_passes, engine::render::DeferredPasses::Fused);
    EXPECT_EQ(fused.validation_errors, 0u);
    // No more draws: the sky's reflection and a directional light, where the scene has them, are
    // the composite's (peer has neither: its composite is just the final decode).
    EXPECT_LE(fused.plan.draw_call_count(), unity.plan.draw_call_count());
    if (std::string(c.scene) != "peer") {
        EXPECT_LT(fused.plan.draw_call_count(), unity.plan.draw_call_count());
    }
    constexpr engine::testing::ImageTolerance kLayouts{.max_channel_difference = 2, .max_fraction_off = 0.001};
    engine::assets::RgbaImage difference;
    const auto comparison = engine::testing::compare_images(fused.image, unity.image, kLayouts, &difference);
    const std::string name = std::string("layouts_") + c.scene + (c.hdr ? "_hdr" : "_ldr");
    if (!comparison.passed) write_comparison_for_review(name, unity.image, "unity", fused.image, "fused", difference);
    std::printf("fused against Unity's layout, %s %s: %s\n", c.scene, c.hdr ? "HDR" : "LDR",
                comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << c.scene << (c.hdr ? " HDR: " : " LDR: ") << comparison.message;
    if (std::string(c.scene) == "shadows" && std::string(c.shadows) == "off") {
        // Both unshadowed directional lights are one full-screen batch, which the composite adds
        // whole: LDR draws no light pass at all, HDR's light pass is the composite alone.
        const engine::render::PassPlan* lights = fused.plan.find_pass(PassId::Lights);
        const engine::render::PassPlan* composite = c.hdr ? lights : fused.plan.find_pass(PassId::Final);
        ASSERT_NE(composite, nullptr);
        ASSERT_EQ(composite->draws.size(), 1u);
        EXPECT_EQ(composite->draws[0].instance_count, 2u) << "the composite adds both lights";
        if (!c.hdr) {
            EXPECT_EQ(lights, nullptr);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, FusedLayout,
                         ::testing::Values(LayoutCase{"demo", false}, LayoutCase{"demo", true},
                                           LayoutCase{"reflections", false}, LayoutCase{"reflections", true},
                                           LayoutCase{"shadows", false}, LayoutCase{"shadows", true},
                                           LayoutCase{"shadows", false, "off"}, LayoutCase{"shadows", true, "off"},
                                           LayoutCase{"mixed", false, "on"}, LayoutCase{"manylights", false},
                                           LayoutCase{"transparent", false}, LayoutCase{"peer", false}),
                         [](const auto& info) {
                             std::string scene = info.param.scene;
                             return scene + (info.param.hdr ? "Hdr" : "Ldr") +
                                    (std::string(info.param.shadows) == "off" ? "ShadowsOff" : "");
                         });

// The empty scene (the sky alone): the deferred frame plans and draws only the sky (HDR: and the
// resolve), no G-buffer targets or lighting, and shows the forward path's sky.
class EmptyScene : public ::testing::TestWithParam<bool> {};

TEST_P(EmptyScene, DeferredDrawsOnlyTheSkyAsForwardDoes) {
    const bool hdr = GetParam();
    const RenderRun deferred = render("empty", scene_settings(hdr, RenderingPath::Deferred));
    const RenderRun forward = render("empty", scene_settings(hdr, RenderingPath::Forward));
    ASSERT_EQ(deferred.plan.path, RenderingPath::Deferred);
    EXPECT_EQ(deferred.validation_errors, 0u);
    const std::vector<PassId> expected =
        hdr ? std::vector<PassId>{PassId::Skybox, PassId::Post} : std::vector<PassId>{PassId::Skybox};
    EXPECT_EQ(engine::testing::pass_ids(deferred.plan), expected);
    EXPECT_GT(distinct_colours(deferred.image), 10u) << "the sky's gradient";
    const auto comparison = engine::testing::compare_images(
        deferred.image, forward.image, {.max_channel_difference = 1, .max_fraction_off = 0.0}, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, EmptyScene, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// ---------------------------------------------------------------------------------------------
// Goldens of the deferred demo scene.

class DeferredGolden : public ::testing::TestWithParam<bool> {};

TEST_P(DeferredGolden, DemoSceneMatchesGolden) {
    const bool hdr = GetParam();
    const RenderRun run = render("demo", scene_settings(hdr, RenderingPath::Deferred));
    ASSERT_EQ(run.plan.path, RenderingPath::Deferred);
    EXPECT_EQ(run.validation_errors, 0u);
    EXPECT_GT(distinct_colours(run.image), 200u);
    const auto comparison =
        engine::testing::compare_with_golden(run.image, hdr ? "demo_deferred_hdr" : "demo_deferred_ldr", kGolden);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DeferredGolden, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// ---------------------------------------------------------------------------------------------
// Each quality tier's own image of the demo scene, through the tier's settings alone (graphics
// emulation): tier 1 forward LDR with BRDF3, tier 2 deferred LDR with BRDF2, tier 3 deferred HDR
// with BRDF1, and tier 3 with the compact R11G11B10F HDR format. Each has its golden, and no two
// are the same image: the BRDF setting and the format change what is drawn.

struct TierCase {
    int tier;
    const char* hdr_format;
    const char* golden;
};

class TierGolden : public ::testing::TestWithParam<TierCase> {};

RenderRun run_tier(const TierCase& c) {
    RenderSettings settings;
    settings.frames = 2;
    settings.tier = c.tier;
    if (c.hdr_format != std::string("tier")) settings.hdr_format = engine::render::hdr_format_from_name(c.hdr_format);
    return render("demo", settings);
}

TEST_P(TierGolden, TheTiersImageMatchesItsGolden) {
    const TierCase c = GetParam();
    const RenderRun run = run_tier(c);
    EXPECT_EQ(run.validation_errors, 0u);
    EXPECT_EQ(run.tier, c.tier);
    EXPECT_EQ(run.plan.brdf, 4 - c.tier) << "tier 1 BRDF3, tier 2 BRDF2, tier 3 BRDF1";
    EXPECT_EQ(run.plan.path, c.tier == 1 ? RenderingPath::Forward : RenderingPath::Deferred);
    EXPECT_EQ(run.plan.hdr, c.tier == 3);
    if (c.tier == 3) {
        EXPECT_EQ(engine::render::hdr_format_name(run.plan.hdr_format),
                  c.hdr_format == std::string("tier") ? "rgba16f" : c.hdr_format);
    }
    const auto comparison = engine::testing::compare_with_golden(run.image, c.golden, kGolden);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(DemoScene, TierGolden,
                         ::testing::Values(TierCase{1, "tier", "tier1_demo"}, TierCase{2, "tier", "tier2_demo"},
                                           TierCase{3, "tier", "tier3_demo"},
                                           TierCase{3, "r11g11b10f", "tier3_r11g11b10f_demo"}),
                         [](const auto& info) { return std::string(info.param.golden); });

// The BRDFs differ where light is reflected: the same deferred LDR frame with BRDF1, 2 and 3 (the
// tier's setting edited, as the editor's tier settings are) gives three different images that
// agree where only the ambient light and the diffuse term count.
TEST(TierBrdf, TheThreeBrdfsGiveDifferentHighlights) {
    std::vector<RgbaImage> images;
    for (const int brdf : {1, 2, 3}) {
        RenderSettings settings;
        settings.frames = 2;
        settings.tier = 2;
        settings.brdf = brdf;
        const RenderRun run = render("demo", settings);
        EXPECT_EQ(run.plan.brdf, brdf);
        images.push_back(run.image);
    }
    for (std::size_t a = 0; a < images.size(); ++a) {
        for (std::size_t b = a + 1; b < images.size(); ++b) {
            const auto same = engine::testing::compare_images(images[a], images[b], kLdrParity, nullptr);
            EXPECT_FALSE(same.passed) << "BRDF" << a + 1 << " and BRDF" << b + 1 << " gave the same image";
            // Most pixels (the sky, matte surfaces) barely change.
            const auto close = engine::testing::compare_images(
                images[a], images[b], {.max_channel_difference = 24, .max_fraction_off = 0.2}, nullptr);
            EXPECT_TRUE(close.passed) << close.message;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Goldens of every other built-in scene, in both paths, LDR and HDR (the demo scene's are above
// and in demo_render_test.cpp).

struct SceneGoldenCase {
    const char* scene;
    RenderingPath path;
    bool hdr;
    const char* shadows = "scene";
    bool no_support = false; // deferred reflections "no support" (the demo's R key on the first frame)
};

std::string golden_name(const SceneGoldenCase& c) {
    std::string name = c.scene;
    for (char& ch : name) ch = ch == '-' ? '_' : ch;
    return name + (std::string(c.shadows) == "on" ? "_shadows" : "") +
           (c.path == RenderingPath::Deferred ? "_deferred" : "_forward") + (c.no_support ? "_nosupport" : "") +
           (c.hdr ? "_hdr" : "_ldr");
}

// A case's settings (deferred reflections "no support": the tier's setting, from the first frame).
RenderSettings scene_case_settings(const SceneGoldenCase& c) {
    RenderSettings settings = scene_settings(c.hdr, c.path, c.shadows);
    if (c.no_support) settings.reflections = engine::render::DeferredReflections::NoSupport;
    return settings;
}

class SceneGolden : public ::testing::TestWithParam<SceneGoldenCase> {};

TEST_P(SceneGolden, MatchesGolden) {
    const SceneGoldenCase c = GetParam();
    const RenderRun run = render(c.scene, scene_case_settings(c));
    EXPECT_EQ(run.validation_errors, 0u);
    EXPECT_GT(distinct_colours(run.image), 50u);
    const auto comparison = engine::testing::compare_with_golden(run.image, golden_name(c), kGolden);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

std::vector<SceneGoldenCase> every_scene_case() {
    std::vector<SceneGoldenCase> cases;
    for (const char* scene : {"shadows", "spotlights", "reflections", "mixed", "transparent", "manylights", "peer"}) {
        for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
            for (const bool hdr : {false, true}) cases.push_back({scene, path, hdr});
        }
    }
    // The Shadows scene casts its own; these two with every light's shadows on (spot maps; a
    // directional light's cascades with two point lights' cube faces).
    for (const char* scene : {"spotlights", "mixed"}) {
        for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
            for (const bool hdr : {false, true}) cases.push_back({scene, path, hdr, "on"});
        }
    }
    // The Reflections scene's probe states (the tutorial's), and deferred reflections "no
    // support", where the G-buffer pass blends each object's probes as the forward base pass does.
    cases.push_back({"reflections", RenderingPath::Deferred, false, "scene", true});
    for (const char* scene : {"reflections-inside-sharp", "reflections-middle-short"}) {
        cases.push_back({scene, RenderingPath::Forward, false});
        cases.push_back({scene, RenderingPath::Deferred, false});
        cases.push_back({scene, RenderingPath::Deferred, false, "scene", true});
    }
    // The decals scene: deferred decals in both LDR and HDR, and forward, which draws none.
    for (const bool hdr : {false, true}) cases.push_back({"decals", RenderingPath::Deferred, hdr});
    cases.push_back({"decals", RenderingPath::Forward, false});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryScene, SceneGolden, ::testing::ValuesIn(every_scene_case()),
                         [](const auto& info) { return golden_name(info.param); });

// Determinism (issue 16): two runs of every golden scene give bit-identical images and the same
// frame-debugger events; the tiled lighting too (its bins are atomics, its order the plan's).
class Determinism : public ::testing::TestWithParam<SceneGoldenCase> {};

TEST_P(Determinism, TwoRunsGiveTheSameBitsAndEvents) {
    const SceneGoldenCase c = GetParam();
    RenderSettings settings = scene_case_settings(c);
    const RenderRun first = render(c.scene, settings);
    const RenderRun second = render(c.scene, settings);
    EXPECT_EQ(first.image.pixels, second.image.pixels) << "the two images differ";
    EXPECT_EQ(engine::testing::frame_events(first.plan), engine::testing::frame_events(second.plan));
    if (c.path == RenderingPath::Deferred) {
        settings.lighting = engine::render::LightingMode::Tiled;
        const RenderRun tiled_first = render(c.scene, settings);
        const RenderRun tiled_second = render(c.scene, settings);
        EXPECT_EQ(tiled_first.image.pixels, tiled_second.image.pixels) << "the two tiled images differ";
        EXPECT_EQ(engine::testing::frame_events(tiled_first.plan), engine::testing::frame_events(tiled_second.plan));
    }
}

INSTANTIATE_TEST_SUITE_P(EveryGoldenScene, Determinism, ::testing::ValuesIn(every_scene_case()),
                         [](const auto& info) { return golden_name(info.param); });

// The cascade view tints the shaded image by the main light's cascade: the Shadows scene at tier 3
// (four cascades) shows the near floor in the first cascade's red and the objects in the second's
// green, and the cascades change with distance (red below green on screen).
TEST(DeferredDebugView, ShadowCascadesTintsEachCascade) {
    RenderSettings settings = scene_settings(false, RenderingPath::Deferred);
    settings.tier = 3;
    settings.view = DebugView::ShadowCascades;
    settings.width = 320;
    settings.height = 180;
    const RenderRun run = render("shadows", settings);
    EXPECT_EQ(run.validation_errors, 0u);
    const RgbaImage& image = run.image;
    std::size_t red = 0, green = 0;
    double red_rows = 0.0, green_rows = 0.0;
    for (std::uint32_t y = 0; y < image.height; ++y) {
        for (std::uint32_t x = 0; x < image.width; ++x) {
            const std::size_t i = (std::size_t(y) * image.width + x) * 4;
            const int r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
            if (r > 40 && r > g * 3 / 2 && r > b * 3 / 2) {
                ++red;
                red_rows += y;
            }
            if (g > 40 && g > r * 3 / 2 && g > b * 3 / 2) {
                ++green;
                green_rows += y;
            }
        }
    }
    write_for_review(image, "debug_view_shadow_cascades");
    EXPECT_GT(red, 500u);
    EXPECT_GT(green, 5000u);
    EXPECT_GT(red_rows / double(red), green_rows / double(green))
        << "the first cascade is the nearest, lowest on screen";
}

// ---------------------------------------------------------------------------------------------
// Light volumes: a small world built here, planned by the frontend, rendered by the backend.

struct VolumeWorld {
    engine::ecs::Registry registry;
    engine::scene::MaterialTable materials;
    engine::geometry::MeshLibrary meshes;
    engine::ecs::Entity camera;
    engine::scene::MeshHandle cube{meshes.add(engine::geometry::make_cube(1.0f))};
    engine::scene::MaterialHandle matte{materials.add(material(glm::vec3(0.7f), 0.3f))};

    static engine::scene::Material material(glm::vec3 albedo, float smoothness) {
        engine::scene::Material m;
        m.albedo = glm::vec4(albedo, 1.0f);
        m.smoothness = smoothness;
        return m;
    }

    // The camera looks down -Z.
    explicit VolumeWorld(glm::vec3 camera_position, float far_plane = 100.0f) {
        camera = registry.create();
        registry.emplace<engine::scene::Transform>(camera, engine::scene::Transform{camera_position});
        engine::scene::Camera c;
        c.near_plane = 0.3f;
        c.far_plane = far_plane;
        registry.emplace<engine::scene::Camera>(camera, c);
    }
    void add_box(glm::vec3 position, glm::vec3 scale) { add_box(position, scale, matte); }
    void add_box(glm::vec3 position, glm::vec3 scale, engine::scene::MaterialHandle material) {
        const engine::ecs::Entity e = registry.create();
        registry.emplace<engine::scene::Transform>(
            e, engine::scene::Transform{position, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), scale});
        const engine::geometry::MeshData& mesh = meshes.get(cube);
        registry.emplace<engine::scene::MeshRef>(e, engine::scene::MeshRef{cube, {mesh.bounds_min, mesh.bounds_max}});
        registry.emplace<engine::scene::MaterialRef>(e, engine::scene::MaterialRef{material});
    }
    void add_point_light(glm::vec3 position, float range, glm::vec3 color) {
        const engine::ecs::Entity e = registry.create();
        registry.emplace<engine::scene::Transform>(e, engine::scene::Transform{position});
        engine::scene::Light light;
        light.type = engine::scene::LightType::Point;
        light.range = range;
        light.color = color;
        light.intensity = 2.0f;
        registry.emplace<engine::scene::Light>(e, light);
    }
    void add_spot_light(glm::vec3 position, glm::vec3 direction, float range, float angle_degrees) {
        const engine::ecs::Entity e = registry.create();
        registry.emplace<engine::scene::Transform>(
            e, engine::scene::Transform{position, glm::quatLookAtRH(glm::normalize(direction), glm::vec3(0, 1, 0))});
        engine::scene::Light light;
        light.type = engine::scene::LightType::Spot;
        light.range = range;
        light.spot_angle_degrees = angle_degrees;
        light.intensity = 4.0f;
        registry.emplace<engine::scene::Light>(e, light);
    }
    void add_directional_light(glm::vec3 direction) {
        const engine::ecs::Entity e = registry.create();
        const glm::vec3 forward = glm::normalize(direction);
        registry.emplace<engine::scene::Transform>(
            e, engine::scene::Transform{glm::vec3(0.0f), glm::quatLookAtRH(forward, glm::vec3(0.0f, 0.0f, 1.0f))});
        engine::scene::Light light;
        light.type = engine::scene::LightType::Directional;
        registry.emplace<engine::scene::Light>(e, light);
    }
    FramePlan plan(RenderingPath path, bool hdr, float aspect,
                   engine::render::LightingMode lighting = engine::render::LightingMode::Volumes) {
        engine::scene::update_world_transforms(registry);
        engine::render::PlanRequest request;
        request.camera = camera;
        request.aspect = aspect;
        request.view.path = path;
        request.view.hdr = hdr;
        request.view.lighting = lighting;
        request.environment.ambient = glm::vec3(0.05f);
        return engine::render::plan_frame(registry, materials, meshes, request);
    }
};

constexpr std::uint32_t kWidth = 160;
constexpr std::uint32_t kHeight = 90;

struct Pixel {
    std::uint32_t x, y;
};

Pixel pixel_of(const FramePlan& plan, glm::vec3 world) {
    const glm::vec4 clip = plan.camera().constants.view_projection * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<std::uint32_t>((ndc.x * 0.5f + 0.5f) * kWidth),
            static_cast<std::uint32_t>((ndc.y * 0.5f + 0.5f) * kHeight)};
}

int brightest_channel(const RgbaImage& image, Pixel p) {
    const std::size_t i = (std::size_t(p.y) * image.width + p.x) * 4;
    return std::max({image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]});
}

bool has_pass(const FramePlan& plan, PassId id) { return plan.find_pass(id) != nullptr; }

// Two point lights float in front of a wall, their volumes overlapping around a small box; a
// second box stands between the camera and the volumes. The spheres are one stencil batch; a spot
// light's pyramid behind the small box, lighting nothing, is a second one.
struct FloatingVolumes {
    static constexpr glm::vec3 kCamera{0.0f, 1.0f, 8.0f};
    static constexpr glm::vec3 kLight{0.0f, 1.0f, 1.0f};
    static constexpr glm::vec3 kInside{0.7f, 1.0f, 1.0f};    // inside both volumes
    static constexpr glm::vec3 kOccluder{-0.6f, 1.0f, 3.5f}; // in front of the volumes
    VolumeWorld world{kCamera};
    FloatingVolumes() {
        world.add_box(glm::vec3(0.0f, 1.0f, -3.0f), glm::vec3(12.0f, 8.0f, 0.2f)); // the wall
        world.add_box(kInside, glm::vec3(0.4f));
        world.add_box(kOccluder, glm::vec3(0.3f));
        world.add_point_light(kLight, 1.5f, glm::vec3(1.0f, 0.8f, 0.6f));
        world.add_point_light(glm::vec3(0.9f, 1.0f, 0.6f), 1.2f, glm::vec3(0.4f, 0.6f, 1.0f));
        world.add_spot_light(glm::vec3(0.7f, 1.0f, -1.5f), glm::vec3(0.0f, 0.0f, 1.0f), 1.0f, 60.0f);
    }
    // A wall point seen through light A's volume, beside both boxes.
    glm::vec3 wall_behind_volume() const {
        const glm::vec3 through(-0.4f, 1.3f, 1.0f);
        const glm::vec3 ray = through - kCamera;
        return kCamera + ray * ((-2.9f - kCamera.z) / ray.z);
    }
};

// The plan with another deferred debug view (a view setting the plan carries to the backend).
FramePlan with_view(FramePlan plan, DebugView view) {
    plan.debug_view = view;
    return plan;
}

RgbaImage render(engine::vulkan::Backend& backend, const FramePlan& plan) {
    backend.render(plan, {.capture = true});
    return backend.captured();
}

TEST(DeferredLightVolumes, StencilShadesOnlyGeometryInsideTheVolumes) {
    FloatingVolumes scene;
    const FramePlan plan = scene.world.plan(RenderingPath::Deferred, true, float(kWidth) / float(kHeight));
    const auto stencil_batches = std::count_if(plan.passes.begin(), plan.passes.end(),
                                               [](const auto& pass) { return pass.id == PassId::LightStencil; });
    ASSERT_EQ(stencil_batches, 2) << "spheres and pyramid should be stencil batches";
    ASSERT_EQ(plan.find_pass(PassId::LightStencil)->draws.at(0).instance_count, 2u);

    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(scene.world.meshes);
    const RgbaImage overdraw = render(backend, with_view(plan, DebugView::LightOverdraw));
    write_for_review(overdraw, "deferred_stencil_overdraw");
    // The box inside the volumes is shaded; the wall seen through them and the box in front of
    // them are not (without the stencil marks, back faces at GEQUAL would shade the box in front).
    const Pixel inside = pixel_of(plan, FloatingVolumes::kInside);
    EXPECT_GT(brightest_channel(overdraw, inside), 100);
    // Exactly the two spheres shade it (heat: red 36 for 2, 73 for 3): the pyramid behind it does
    // not, because the spheres' draws zeroed their marks again before the pyramid's batch.
    EXPECT_NEAR(overdraw.pixels[(std::size_t(inside.y) * kWidth + inside.x) * 4], 36, 8);
    EXPECT_EQ(brightest_channel(overdraw, pixel_of(plan, scene.wall_behind_volume())), 0);
    EXPECT_EQ(brightest_channel(overdraw, pixel_of(plan, FloatingVolumes::kOccluder)), 0);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Tiled lighting (beyond Unity): the same lights binned into 16x16 screen tiles by one compute pass.

// Tiled and volumes shade with the same BRDF in the same light order: HDR within 1/255 on every
// pixel and LDR within 2/255 (the LDR shader rounds each light's product to the buffer's codes as
// the blend does) on all but one pixel in 10,000: near black one code of the light buffer is
// several codes of the sRGB output (the peer scene's six lights: one pixel, blue 5 against 9).
constexpr engine::testing::ImageTolerance kTiledHdrParity{.max_channel_difference = 1, .max_fraction_off = 0.0};
constexpr engine::testing::ImageTolerance kTiledLdrParity{.max_channel_difference = 2, .max_fraction_off = 0.0001};

// The light-overdraw view counts a tile's lights. A tile's lights are those whose range sphere
// reaches the tile's frustum between its nearest and farthest geometry: the box inside both
// spheres has both; the wall seen through the top of light A's sphere, 3.9 units behind the light
// (range 1.5), has none, though the sphere covers it on screen (the depth bounds leave the light
// out); nor does the wall far to the side. At 640x360, so a 16-pixel tile is small beside the
// spheres.
TEST(TiledLighting, ATilesLightsAreTheOnesReachingItsDepthRange) {
    constexpr std::uint32_t width = 640, height = 360;
    FloatingVolumes scene;
    const FramePlan plan = scene.world.plan(RenderingPath::Deferred, true, float(width) / float(height),
                                            engine::render::LightingMode::Tiled);
    ASSERT_TRUE(has_pass(plan, PassId::LightTiles));
    EXPECT_FALSE(has_pass(plan, PassId::LightStencil));
    EXPECT_EQ(plan.find_pass(PassId::LightTiles)->draws.at(0).instance_count, 3u);
    engine::vulkan::Backend backend(headless(width, height));
    backend.upload_meshes(scene.world.meshes);
    const RgbaImage overdraw = render(backend, with_view(plan, DebugView::LightOverdraw));
    write_for_review(overdraw, "tiled_overdraw");
    const auto red_at = [&](glm::vec3 world) {
        const glm::vec4 clip = plan.camera().constants.view_projection * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const auto x = static_cast<std::size_t>((ndc.x * 0.5f + 0.5f) * width);
        const auto y = static_cast<std::size_t>((ndc.y * 0.5f + 0.5f) * height);
        const std::uint8_t* texel = &overdraw.pixels[(y * width + x) * 4];
        return std::max({texel[0], texel[1], texel[2]});
    };
    EXPECT_GT(red_at(FloatingVolumes::kInside), 100) << "the box inside both spheres has lights";
    const glm::vec3 camera = FloatingVolumes::kCamera;
    const glm::vec3 through_sphere_top = FloatingVolumes::kLight + glm::vec3(-0.3f, 1.2f, 0.0f);
    const glm::vec3 ray = through_sphere_top - camera;
    EXPECT_EQ(red_at(camera + ray * ((-2.9f - camera.z) / ray.z)), 0) << "the wall 3.9 behind light A";
    EXPECT_EQ(red_at(glm::vec3(-5.0f, 3.5f, -2.9f)), 0) << "the wall far to the side";
    EXPECT_EQ(backend.validation_errors(), 0u);
}

class TiledLightingParity : public ::testing::TestWithParam<bool> {};

TEST_P(TiledLightingParity, TiledLightsAsTheVolumesDo) {
    const bool hdr = GetParam();
    FloatingVolumes scene;
    scene.world.add_directional_light(glm::vec3(0.3f, -1.0f, -0.5f));
    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(scene.world.meshes);
    const float aspect = float(kWidth) / float(kHeight);
    const RgbaImage volumes = render(backend, scene.world.plan(RenderingPath::Deferred, hdr, aspect));
    const RgbaImage tiled =
        render(backend, scene.world.plan(RenderingPath::Deferred, hdr, aspect, engine::render::LightingMode::Tiled));
    write_for_review(tiled, std::string("tiled_") + (hdr ? "hdr" : "ldr"));
    EXPECT_GT(distinct_colours(tiled), 50u);
    const auto comparison =
        engine::testing::compare_images(tiled, volumes, hdr ? kTiledHdrParity : kTiledLdrParity, nullptr);
    std::printf("tiled vs volumes %s: %s\n", hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << comparison.message;
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, TiledLightingParity, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// The same on the built-in scenes (--lighting tiled against volumes); shadowed lights stay
// volumes in the tiled frame (the shadows scene's directional light, spotlights with every light's
// shadows on).
struct TiledSceneCase {
    const char* scene;
    bool hdr;
    const char* shadows = "scene";
};

class TiledSceneParity : public ::testing::TestWithParam<TiledSceneCase> {};

TEST_P(TiledSceneParity, MatchesTheVolumes) {
    const TiledSceneCase c = GetParam();
    RenderSettings settings = scene_settings(c.hdr, RenderingPath::Deferred, c.shadows);
    settings.lighting = engine::render::LightingMode::Volumes;
    const RenderRun volumes = render(c.scene, settings);
    settings.lighting = engine::render::LightingMode::Tiled;
    const RenderRun tiled = render(c.scene, settings);
    ASSERT_EQ(tiled.plan.lighting, engine::render::LightingMode::Tiled);
    EXPECT_EQ(volumes.plan.lighting, engine::render::LightingMode::Volumes);
    EXPECT_EQ(tiled.validation_errors, 0u);
    engine::assets::RgbaImage difference;
    const auto comparison = engine::testing::compare_images(tiled.image, volumes.image,
                                                            c.hdr ? kTiledHdrParity : kTiledLdrParity, &difference);
    const std::string name = std::string("tiled_") + c.scene + (c.hdr ? "_hdr" : "_ldr");
    if (!comparison.passed) {
        write_comparison_for_review(name, volumes.image, "volumes", tiled.image, "tiled", difference);
    }
    std::printf("tiled %s %s: %s\n", c.scene, c.hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << c.scene << (c.hdr ? " HDR: " : " LDR: ") << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(Scenes, TiledSceneParity,
                         ::testing::Values(TiledSceneCase{"demo", false}, TiledSceneCase{"demo", true},
                                           TiledSceneCase{"shadows", false}, TiledSceneCase{"shadows", true},
                                           TiledSceneCase{"manylights", false}, TiledSceneCase{"manylights", true},
                                           TiledSceneCase{"peer", false}, TiledSceneCase{"peer", true},
                                           TiledSceneCase{"spotlights", false, "on"},
                                           TiledSceneCase{"spotlights", true, "on"}),
                         [](const auto& info) {
                             return std::string(info.param.scene) + (info.param.hdr ? "Hdr" : "Ldr") +
                                    (std::string(info.param.shadows) == "on" ? "Shadows" : "");
                         });

class DeferredVolumeParity : public ::testing::TestWithParam<bool> {};

TEST_P(DeferredVolumeParity, StencilledVolumesLightLikeForward) {
    const bool hdr = GetParam();
    FloatingVolumes scene;
    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(scene.world.meshes);
    const float aspect = float(kWidth) / float(kHeight);
    const RgbaImage forward = render(backend, scene.world.plan(RenderingPath::Forward, hdr, aspect));
    const RgbaImage deferred = render(backend, scene.world.plan(RenderingPath::Deferred, hdr, aspect));
    write_for_review(deferred, std::string("deferred_stencil_") + (hdr ? "hdr" : "ldr"));
    const auto comparison = engine::testing::compare_images(deferred, forward, hdr ? kHdrParity : kLdrParity, nullptr);
    std::printf("stencilled volumes %s: %s\n", hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << comparison.message;
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST_P(DeferredVolumeParity, CameraInsideAVolumeStillLightsCorrectly) {
    const bool hdr = GetParam();
    // The light sits just in front of the camera: its volume crosses the near plane, so it is drawn
    // through its back faces without a stencil pass. Those back faces lie past the far plane (8),
    // where only depth clamping keeps them from being clipped away.
    VolumeWorld world(glm::vec3(0.0f, 1.0f, 8.0f), 8.0f);
    world.add_box(glm::vec3(0.0f, 1.0f, 5.0f), glm::vec3(12.0f, 8.0f, 0.2f));
    world.add_box(glm::vec3(0.8f, 0.6f, 6.5f), glm::vec3(0.4f));
    world.add_point_light(glm::vec3(0.0f, 1.0f, 7.6f), 8.0f, glm::vec3(1.0f, 0.9f, 0.7f));
    const float aspect = float(kWidth) / float(kHeight);
    const FramePlan plan = world.plan(RenderingPath::Deferred, hdr, aspect);
    ASSERT_TRUE(has_pass(plan, PassId::Lights));
    EXPECT_FALSE(has_pass(plan, PassId::LightStencil)) << "a volume around the camera cannot use the stencil";

    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(world.meshes);
    const RgbaImage forward = render(backend, world.plan(RenderingPath::Forward, hdr, aspect));
    const RgbaImage deferred = render(backend, plan);
    write_for_review(deferred, std::string("deferred_camera_inside_") + (hdr ? "hdr" : "ldr"));
    // Lit: the wall's centre is far brighter than the ambient alone would make it.
    EXPECT_GT(brightest_channel(deferred, {kWidth / 2, kHeight / 2}), 120);
    const auto comparison = engine::testing::compare_images(deferred, forward, hdr ? kHdrParity : kLdrParity, nullptr);
    std::printf("camera inside a volume %s: %s\n", hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << comparison.message;
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST_P(DeferredVolumeParity, SpotLightPyramidsLightLikeForward) {
    const bool hdr = GetParam();
    // Two spots on the floor from above (a stencil batch of pyramids) and one beside the camera,
    // whose pyramid crosses the near plane (back faces, no stencil).
    VolumeWorld world(glm::vec3(0.0f, 1.0f, 8.0f));
    world.add_box(glm::vec3(0.0f, -0.1f, 0.0f), glm::vec3(40.0f, 0.2f, 40.0f));
    world.add_box(glm::vec3(0.0f, 1.0f, -2.0f), glm::vec3(12.0f, 8.0f, 0.2f));
    world.add_box(glm::vec3(-1.0f, 0.4f, 2.5f), glm::vec3(0.8f));
    world.add_spot_light(glm::vec3(-1.5f, 3.0f, 2.0f), glm::vec3(0.2f, -1.0f, -0.3f), 6.0f, 50.0f);
    world.add_spot_light(glm::vec3(1.8f, 2.5f, 1.0f), glm::vec3(-0.1f, -1.0f, -0.5f), 5.0f, 35.0f);
    world.add_spot_light(glm::vec3(0.6f, 1.2f, 7.9f), glm::vec3(0.0f, -0.2f, -1.0f), 12.0f, 30.0f);
    const float aspect = float(kWidth) / float(kHeight);
    const FramePlan plan = world.plan(RenderingPath::Deferred, hdr, aspect);
    std::size_t stencilled = 0, unstencilled = 0;
    for (std::size_t i = 0; i < plan.passes.size(); ++i) {
        if (plan.passes[i].id != PassId::Lights) continue;
        // The stencil pass right before marks the same draw's pixels.
        const bool marked = i > 0 && plan.passes[i - 1].id == PassId::LightStencil;
        for (const auto& draw : plan.passes[i].draws) {
            EXPECT_EQ(draw.mesh, engine::render::kLightPyramid);
            EXPECT_EQ(draw.stencil_marked, marked) << "the draw says whether the stencil pass marked it";
            (draw.stencil_marked ? stencilled : unstencilled) += draw.instance_count;
        }
    }
    EXPECT_EQ(stencilled, 2u);
    EXPECT_EQ(unstencilled, 1u);

    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(world.meshes);
    const RgbaImage forward = render(backend, world.plan(RenderingPath::Forward, hdr, aspect));
    const RgbaImage deferred = render(backend, plan);
    write_for_review(deferred, std::string("deferred_spots_") + (hdr ? "hdr" : "ldr"));
    const auto comparison = engine::testing::compare_images(deferred, forward, hdr ? kHdrParity : kLdrParity, nullptr);
    std::printf("spot pyramids %s: %s\n", hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << comparison.message;
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DeferredVolumeParity, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// ---------------------------------------------------------------------------------------------
// Debug views and the G-buffer description.

TEST(DeferredBackend, DescribesItsGBuffer) {
    engine::vulkan::Backend backend(headless(8, 8));
    EXPECT_TRUE(backend.device_caps().backend_executes_deferred);
    const engine::vulkan::GBufferInfo ldr = backend.gbuffer_info(false);
    const engine::vulkan::GBufferInfo hdr = backend.gbuffer_info(true);
    ASSERT_EQ(ldr.targets.size(), 5u);
    EXPECT_EQ(ldr.targets[0], "R8G8B8A8_SRGB");
    EXPECT_EQ(ldr.targets[1], "R8G8B8A8_SRGB");
    EXPECT_EQ(ldr.targets[2], "A2B10G10R10_UNORM_PACK32");
    EXPECT_EQ(ldr.targets[3], "A2B10G10R10_UNORM_PACK32");
    EXPECT_EQ(hdr.targets[3], "R16G16B16A16_SFLOAT");
    if (ldr.targets[4] == "D24_UNORM_S8_UINT") {
        EXPECT_EQ(ldr.bits_per_pixel, 160);
        EXPECT_EQ(hdr.bits_per_pixel, 192);
    } else {
        EXPECT_EQ(ldr.targets[4], "D32_SFLOAT_S8_UINT"); // where D24S8 is missing: 8 bits more
        EXPECT_EQ(ldr.bits_per_pixel, 168);
    }
}

TEST(DeferredBackend, DebugViewNamesRoundTrip) {
    for (const DebugView view : {DebugView::Shaded, DebugView::Albedo, DebugView::Specular, DebugView::Smoothness,
                                 DebugView::Normal, DebugView::Emission, DebugView::Depth, DebugView::LightOverdraw}) {
        EXPECT_EQ(engine::render::parse_debug_view(engine::render::debug_view_name(view)), view);
    }
    EXPECT_EQ(engine::render::parse_debug_view("light-overdraw"), DebugView::LightOverdraw);
    EXPECT_FALSE(engine::render::parse_debug_view("banana").has_value());
}

class DeferredDebugViews : public ::testing::TestWithParam<bool> {};

TEST_P(DeferredDebugViews, ShowTheGBufferTargets) {
    const bool hdr = GetParam();
    // A floor (albedo 0.7, smoothness 0.3, normal +Y) under one directional light, a box on it,
    // sky above.
    VolumeWorld world(glm::vec3(0.0f, 1.0f, 8.0f));
    world.add_box(glm::vec3(0.0f, -0.1f, 0.0f), glm::vec3(40.0f, 0.2f, 40.0f));
    world.add_box(glm::vec3(0.0f, 0.5f, 3.0f), glm::vec3(1.0f));
    world.add_directional_light(glm::vec3(-0.3f, -1.0f, -0.4f));
    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(world.meshes);
    const FramePlan plan = world.plan(RenderingPath::Deferred, hdr, float(kWidth) / float(kHeight));

    const RgbaImage shaded = render(backend, plan);
    const Pixel floor{kWidth / 2, kHeight - 2};
    const auto channel = [](const RgbaImage& image, Pixel p, int c) {
        return int(image.pixels[(std::size_t(p.y) * image.width + p.x) * 4 + c]);
    };
    for (const DebugView view : {DebugView::Albedo, DebugView::Specular, DebugView::Smoothness, DebugView::Normal,
                                 DebugView::Emission, DebugView::Depth, DebugView::LightOverdraw}) {
        const RgbaImage image = render(backend, with_view(plan, view));
        write_for_review(image, std::string("deferred_view_") + std::string(engine::render::debug_view_name(view)) +
                                    (hdr ? "_hdr" : "_ldr"));
        EXPECT_NE(image.pixels, shaded.pixels) << engine::render::debug_view_name(view);
        switch (view) {
            case DebugView::Albedo: // 0.7 * 0.96 (the dielectric's diffuse share), sRGB-encoded
                EXPECT_NEAR(channel(image, floor, 0), 214, 2);
                break;
            case DebugView::Specular: // the dielectric 0.04, sRGB-encoded
                EXPECT_NEAR(channel(image, floor, 1), 56, 2);
                break;
            case DebugView::Smoothness:
                EXPECT_NEAR(channel(image, floor, 0), 77, 1);
                break;
            case DebugView::Normal:
                EXPECT_NEAR(channel(image, floor, 0), 128, 1);
                EXPECT_NEAR(channel(image, floor, 1), 255, 1);
                break;
            case DebugView::Emission: // ambient only: 0.05 * 0.672, sRGB-encoded
                EXPECT_NEAR(channel(image, floor, 0), 51, 3);
                break;
            case DebugView::LightOverdraw: // one directional light: blue everywhere there is geometry
                EXPECT_EQ(channel(image, floor, 0), 0);
                EXPECT_EQ(channel(image, floor, 2), 255);
                EXPECT_EQ(channel(image, {kWidth / 2, 0}, 2), 0); // the sky
                break;
            default:
                break;
        }
    }
    EXPECT_EQ(render(backend, plan).pixels, shaded.pixels) << "the view is the plan's, not the backend's";
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DeferredDebugViews, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// What deferred cannot draw is drawn forward after its lighting: opaque materials without a
// deferred pass (black in the G-buffer), then fade/transparent ones back to front. Cutout materials
// stay deferred and alpha-test in the G-buffer pass.
class DeferredMixedQueues : public ::testing::TestWithParam<bool> {};

TEST_P(DeferredMixedQueues, ForwardOnlyTransparentAndCutoutObjectsLookAsInForward) {
    const bool hdr = GetParam();
    VolumeWorld world(glm::vec3(0.0f, 1.0f, 8.0f));
    engine::scene::Material forward_only = VolumeWorld::material(glm::vec3(0.2f, 0.7f, 0.3f), 0.6f);
    forward_only.supports_deferred = false;
    engine::scene::Material fade = VolumeWorld::material(glm::vec3(0.9f, 0.2f, 0.2f), 0.5f);
    fade.mode = engine::scene::RenderingMode::Fade;
    fade.albedo.a = 0.5f;
    engine::scene::Material cutout = VolumeWorld::material(glm::vec3(0.9f, 0.9f, 0.2f), 0.5f);
    cutout.mode = engine::scene::RenderingMode::Cutout;
    cutout.albedo.a = 0.3f; // under the cutoff: every fragment is discarded
    world.add_box(glm::vec3(0.0f, 1.0f, -2.0f), glm::vec3(12.0f, 8.0f, 0.2f));
    const glm::vec3 forward_box(-1.2f, 1.0f, 2.0f), fade_box(1.2f, 1.0f, 2.0f), cutout_box(0.0f, 2.0f, 2.0f);
    world.add_box(forward_box, glm::vec3(0.8f), world.materials.add(forward_only));
    world.add_box(fade_box, glm::vec3(0.8f), world.materials.add(fade));
    world.add_box(cutout_box, glm::vec3(0.8f), world.materials.add(cutout));
    world.add_directional_light(glm::vec3(-0.3f, -0.5f, -1.0f));
    world.add_point_light(glm::vec3(0.0f, 1.0f, 3.0f), 4.0f, glm::vec3(1.0f, 0.8f, 0.6f));
    const float aspect = float(kWidth) / float(kHeight);
    const FramePlan plan = world.plan(RenderingPath::Deferred, hdr, aspect);
    ASSERT_TRUE(has_pass(plan, PassId::ForwardOpaque));
    ASSERT_TRUE(has_pass(plan, PassId::Transparent));

    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(world.meshes);
    const RgbaImage forward = render(backend, world.plan(RenderingPath::Forward, hdr, aspect));
    const RgbaImage deferred = render(backend, plan);
    write_for_review(deferred, std::string("deferred_mixed_") + (hdr ? "hdr" : "ldr"));
    const auto comparison = engine::testing::compare_images(deferred, forward, hdr ? kHdrParity : kLdrParity, nullptr);
    std::printf("mixed queues %s: %s\n", hdr ? "HDR" : "LDR", comparison.message.c_str());
    EXPECT_TRUE(comparison.passed) << comparison.message;
    // The forward-only box is drawn (lit green, not the wall's grey) but is not in the G-buffer:
    // its albedo view shows the wall behind it, as Unity's does without directional shadows (whose
    // depth pass is what paints forward objects black there). The cutout box leaves the wall visible.
    const Pixel forward_pixel = pixel_of(plan, forward_box + glm::vec3(0.0f, 0.0f, 0.4f));
    const auto green = [&](const RgbaImage& image, Pixel p) { return int(image.pixels[(p.y * kWidth + p.x) * 4 + 1]); };
    const auto red = [&](const RgbaImage& image, Pixel p) { return int(image.pixels[(p.y * kWidth + p.x) * 4]); };
    EXPECT_GT(green(deferred, forward_pixel), red(deferred, forward_pixel) + 40);
    const Pixel cutout_pixel = pixel_of(plan, cutout_box + glm::vec3(0.0f, 0.0f, 0.4f));
    const Pixel wall_pixel = pixel_of(plan, glm::vec3(0.0f, 2.0f, -1.9f));
    EXPECT_NEAR(red(deferred, cutout_pixel), red(deferred, wall_pixel), 12);
    const RgbaImage albedo = render(backend, with_view(plan, DebugView::Albedo));
    EXPECT_NEAR(red(albedo, forward_pixel), 214, 2); // the wall's 0.7 * 0.96, sRGB-encoded
    EXPECT_NEAR(green(albedo, forward_pixel), 214, 2);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DeferredMixedQueues, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// FXAA as the deferred path's post pass: it smooths edges and leaves flat areas alone.
class DeferredFxaa : public ::testing::TestWithParam<bool> {};

TEST_P(DeferredFxaa, SmoothsEdgesOnly) {
    const bool hdr = GetParam();
    VolumeWorld world(glm::vec3(0.0f, 1.0f, 8.0f));
    world.add_box(glm::vec3(0.0f, -0.1f, 0.0f), glm::vec3(40.0f, 0.2f, 40.0f));
    world.add_box(glm::vec3(0.0f, 0.8f, 3.0f), glm::vec3(1.0f, 1.6f, 1.0f));
    world.add_directional_light(glm::vec3(-0.3f, -1.0f, -0.4f));
    engine::vulkan::Backend backend(headless(kWidth, kHeight));
    backend.upload_meshes(world.meshes);
    const FramePlan plan = world.plan(RenderingPath::Deferred, hdr, float(kWidth) / float(kHeight));
    const RgbaImage plain = render(backend, plan);
    FramePlan with_fxaa = plan;
    with_fxaa.fxaa = true;
    const RgbaImage smoothed = render(backend, with_fxaa);
    write_for_review(smoothed, std::string("deferred_fxaa_") + (hdr ? "hdr" : "ldr"));
    EXPECT_NE(smoothed.pixels, plain.pixels);
    // Only pixels near edges change: a few percent of a frame with one box on a floor.
    const auto comparison = engine::testing::compare_images(
        smoothed, plain, {.max_channel_difference = 1, .max_fraction_off = 0.05}, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
    EXPECT_EQ(smoothed.pixels[0], plain.pixels[0]); // the sky's corner
    EXPECT_EQ(render(backend, plan).pixels, plain.pixels) << "FXAA is the plan's setting, not the backend's";
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DeferredFxaa, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

} // namespace
