// A frame's graph as data, without a device: the features declare a plan's passes (FrameSetup
// stands in for the device), the graph orders, culls and derives their barriers and descriptor
// set layouts, and these tests read what came out, per path.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/decal.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/vulkan/frame_features.hpp"
#include "tests/render/planner_world.hpp"

namespace engine::vulkan {
namespace {

using render::PassId;
using render::RenderingPath;

struct DeclaredFrame {
    RenderGraph graph;
    FrameHistory history;
    FrameRequest request;
    FrameDeclared declared;

    void declare(const render::FramePlan& plan, const FrameSetup& setup = {}) {
        graph.begin_frame(setup.output);
        FrameBuilder builder(setup, history, graph, plan, request);
        declare_frame(builder);
        graph.compile();
        declared = builder.declared();
    }
    std::vector<std::string> passes() const {
        std::vector<std::string> names;
        for (const RenderGraph::CompiledPass& pass : graph.compiled()) names.push_back(graph.pass(pass.pass).name);
        return names;
    }
    const RenderGraph::CompiledPass& compiled(const std::string& name) const {
        for (const RenderGraph::CompiledPass& pass : graph.compiled()) {
            if (graph.pass(pass.pass).name == name) return pass;
        }
        throw Error("test", "no compiled pass '" + name + "'");
    }
    // The resources a pass samples (fragment or compute), by name.
    std::vector<std::string> sampled(const std::string& name) const {
        std::vector<std::string> names;
        for (const Access& access : graph.pass(compiled(name).pass).accesses) {
            if ((access.use == Use::Sampled || access.use == Use::ComputeSampled) && access.resource != kNoResource) {
                names.push_back(graph.resource(access.resource).name);
            }
        }
        return names;
    }
    // The barrier before `pass` that moves `resource` into `layout`, if any.
    const ImageBarrier* barrier_into(const std::string& pass, const std::string& resource, VkImageLayout layout) const {
        for (const ImageBarrier& b : compiled(pass).barriers) {
            if (graph.resource(b.resource).name == resource && b.new_layout == layout) return &b;
        }
        return nullptr;
    }
};

// A floor-like row of cubes under a shadowed directional light and a point light, two cascades.
render::PlannerWorld lit_world() {
    render::PlannerWorld world;
    for (int i = -2; i <= 2; ++i) world.add_object(glm::vec3(float(i), 0.0f, 0.0f));
    world.add_light(scene::LightType::Directional, glm::vec3(0, 5, 0), 5.0f, scene::ShadowMode::Soft);
    world.add_light(scene::LightType::Point, glm::vec3(0, 0, 1), 3.0f);
    return world;
}

render::ShadowSettings two_cascades() {
    render::ShadowSettings shadows;
    shadows.cascades = 2;
    return shadows;
}

constexpr VkImageLayout kShaderRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr VkImageLayout kDepthRead = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL;
constexpr VkDescriptorType kSampler = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

// The shadows' set as shadows.glsl lays it out: a comparison sampler per map kind, then the
// screen-space shadows. The graph writes it; the scene set holds no image the graph makes.
SetLayoutDesc shadow_set() {
    return {kShadowSet,
            {{kShadowMapsBinding, kSampler, render::kShadowMapKinds, VK_SHADER_STAGE_FRAGMENT_BIT},
             {kScreenShadowsBinding, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT}}};
}

TEST(FrameDeclaration, TheDeferredFrameIsUnitysPassOrderWithEveryReadAfterItsWrite) {
    render::PlannerWorld world = lit_world();
    DeclaredFrame frame;
    frame.declare(world.plan(RenderingPath::Deferred, false, {}, {}, two_cascades()));
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"depth view 1", "depth view 2", "gbuffer", "screen shadows 0",
                                                        "reflections", "lighting", "forward phases"}));
    EXPECT_TRUE(frame.graph.culled().empty());
    EXPECT_EQ(frame.declared.drawn_depth_views, (std::vector<std::uint32_t>{1, 2}));
    // The lights read the surfaces, the depth (world positions) and the reflections, and the
    // cascades through the screen-space shadows.
    const std::vector<std::string> lighting = frame.sampled("lighting");
    for (const char* input : {"depth + stencil", "RT0 albedo, occlusion", "RT1 specular, smoothness", "RT2 normal",
                              "reflections", "screen-space shadows"}) {
        EXPECT_NE(std::find(lighting.begin(), lighting.end(), input), lighting.end()) << input;
    }
    // Derived barriers: the G-buffer's targets become sampled for the lights (the reflections
    // pass already made RT0..RT2 readable), the depth read-only with the stencil writable.
    EXPECT_NE(frame.barrier_into("reflections", "RT0 albedo, occlusion", kShaderRead), nullptr);
    EXPECT_NE(frame.barrier_into("screen shadows 0", "depth + stencil", kDepthRead), nullptr);
    EXPECT_NE(frame.barrier_into("lighting", "reflections", kShaderRead), nullptr);
    EXPECT_NE(frame.barrier_into("forward phases", "RT3 light buffer (LDR)", kShaderRead), nullptr)
        << "the LDR decode samples RT3 once the lights are done";
    // Every deferred pass that reads the G-buffer binds set 1 as gbuffer_inputs.glsl lays it
    // out: seven samplers, dummies where it reads nothing.
    const SetLayoutDesc gbuffer_inputs{1,
                                       {{0, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                        {1, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                        {2, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                        {3, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                        {4, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                        {5, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
                                        {6, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT}}};
    // The passes that shade with shadows (and the screen-space shadows, which read the cascades)
    // bind them at set 2 (shadow_set()).
    const SetLayoutDesc shadows = shadow_set();
    for (const char* pass : {"screen shadows 0", "lighting", "forward phases"}) {
        EXPECT_EQ(frame.compiled(pass).sets, (std::vector<SetLayoutDesc>{gbuffer_inputs, shadows})) << pass;
    }
    EXPECT_EQ(frame.compiled("reflections").sets, (std::vector<SetLayoutDesc>{gbuffer_inputs}));
    EXPECT_TRUE(frame.compiled("gbuffer").sets.empty()) << "the G-buffer pass binds only the scene and textures";
}

TEST(FrameDeclaration, TheForwardFrameDrawsItsDepthBeforeTheScreenShadowsAndHdrEndsInPost) {
    render::PlannerWorld world = lit_world();
    DeclaredFrame frame;
    frame.declare(world.plan(RenderingPath::Forward, true, {}, {}, two_cascades()));
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"depth view 1", "depth view 2", "depth", "screen shadows 0",
                                                        "forward", "post"}));
    EXPECT_NE(frame.barrier_into("post", "HDR colour / RT3 (HDR)", kShaderRead), nullptr);
    EXPECT_EQ(frame.compiled("post").sets,
              (std::vector<SetLayoutDesc>{{0, {{0, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT}}}}))
        << "the output passes bind their source as set 0";
    // The forward pass binds the shadows it shades with: the cascades' map (the directional
    // light's kind) and the screen-space shadows, where the shaders read them.
    EXPECT_EQ(frame.compiled("forward").sets, (std::vector<SetLayoutDesc>{shadow_set()}));
    std::vector<std::string> bound_shadows;
    for (const Access& a : frame.graph.pass(frame.compiled("forward").pass).accesses) {
        if (a.set == kShadowSet && a.resource != kNoResource)
            bound_shadows.push_back(frame.graph.resource(a.resource).name);
    }
    EXPECT_EQ(bound_shadows.size(), 2u);
    EXPECT_NE(std::find(bound_shadows.begin(), bound_shadows.end(), "screen-space shadows"), bound_shadows.end());
    // MSAA on a device that has it: the scene draws multisampled and resolves into the HDR colour.
    FrameSetup msaa;
    msaa.msaa_samples = VK_SAMPLE_COUNT_4_BIT;
    frame.declare(world.plan(RenderingPath::Forward, true, {}, {}, two_cascades()), msaa);
    const auto& accesses = frame.graph.pass(frame.compiled("forward").pass).accesses;
    EXPECT_TRUE(std::any_of(accesses.begin(), accesses.end(), [&](const Access& a) {
        return a.use == Use::ColorAttachment && frame.graph.resource(a.resource).name == "MSAA colour" &&
               frame.graph.resource(a.resolve).name == "HDR colour / RT3 (HDR)";
    }));
}

// With the screen-space pass the directional lights share the cascades' layers, as Unity renders,
// collects and releases one light's map at a time: the second light's cascades are drawn after
// the first light's screen-space pass has read the layers, and just before its own.
TEST(FrameDeclaration, ScreenSpaceShadowsCollectOneLightsCascadesBeforeTheNextIsDrawn) {
    render::PlannerWorld world = lit_world();
    world.add_light(scene::LightType::Directional, glm::vec3(0, 5, 0), 5.0f, scene::ShadowMode::Hard);
    const render::FramePlan plan = world.plan(RenderingPath::Deferred, false, {}, {}, two_cascades());
    ASSERT_EQ(plan.views.size(), 5u);
    EXPECT_EQ(plan.shadow_map_layers[static_cast<std::size_t>(render::ShadowMapKind::Cascades)], 2u);
    for (std::uint32_t v = 1; v <= 4; ++v) EXPECT_EQ(plan.views[v].layer, (v - 1) % 2) << "view " << v;
    EXPECT_NE(plan.views[1].light, plan.views[3].light);
    DeclaredFrame frame;
    frame.declare(plan);
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"depth view 1", "depth view 2", "gbuffer", "screen shadows 0",
                                                        "depth view 3", "depth view 4", "screen shadows 1",
                                                        "reflections", "lighting", "forward phases"}));
    EXPECT_EQ(frame.declared.drawn_depth_views, (std::vector<std::uint32_t>{1, 2, 3, 4}));
    // Below tier 3 the lighting samples every light's cascades at once: a layer each.
    render::ShadowSettings in_pass = two_cascades();
    in_pass.screen_space = false;
    const render::FramePlan separate = world.plan(RenderingPath::Deferred, false, {}, {}, in_pass);
    EXPECT_EQ(separate.shadow_map_layers[static_cast<std::size_t>(render::ShadowMapKind::Cascades)], 4u);
    for (std::uint32_t v = 1; v <= 4; ++v) EXPECT_EQ(separate.views[v].layer, v - 1) << "view " << v;
}

// Below tier 3 (no screen-space shadows) neither path declares the depth pre-pass or the
// screen-space pass: the lighting and the forward passes sample the cascades' map themselves.
TEST(FrameDeclaration, WithoutScreenSpaceShadowsTheShadingPassesSampleTheCascades) {
    render::PlannerWorld world = lit_world();
    render::ShadowSettings in_pass = two_cascades();
    in_pass.screen_space = false;
    // The shadow-set resources a pass binds, by name.
    const auto bound_shadows = [](const DeclaredFrame& frame, const char* pass) {
        std::vector<std::string> names;
        for (const Access& a : frame.graph.pass(frame.compiled(pass).pass).accesses) {
            if (a.set == kShadowSet && a.resource != kNoResource)
                names.push_back(frame.graph.resource(a.resource).name);
        }
        return names;
    };
    DeclaredFrame deferred;
    deferred.declare(world.plan(RenderingPath::Deferred, false, {}, {}, in_pass));
    EXPECT_EQ(deferred.passes(), (std::vector<std::string>{"depth view 1", "depth view 2", "gbuffer", "reflections",
                                                           "lighting", "forward phases"}));
    EXPECT_EQ(bound_shadows(deferred, "lighting").size(), 1u) << "the cascades' map alone";
    DeclaredFrame forward;
    forward.declare(world.plan(RenderingPath::Forward, true, {}, {}, in_pass));
    EXPECT_EQ(forward.passes(), (std::vector<std::string>{"depth view 1", "depth view 2", "forward", "post"}));
    EXPECT_EQ(bound_shadows(forward, "forward").size(), 1u);
    EXPECT_EQ(forward.compiled("forward").sets, (std::vector<SetLayoutDesc>{shadow_set()}))
        << "the same set, a dummy where the screen-space shadows were";
}

TEST(FrameDeclaration, AnEmptyDeferredFrameDeclaresNoGBuffer) {
    render::PlannerWorld world;
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    DeclaredFrame frame;
    frame.declare(world.plan(RenderingPath::Deferred));
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"forward phases"}));
    frame.declare(world.plan(RenderingPath::Deferred, true));
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"forward phases", "post"}));
}

TEST(FrameDeclaration, DecalsDrawBetweenTheObjectsThatReceiveThemAndTheRest) {
    render::PlannerWorld world;
    for (int i = -2; i <= 2; ++i) world.add_object(glm::vec3(float(i), 0.0f, 0.0f));
    world.add_light(scene::LightType::Directional, glm::vec3(0, 5, 0));
    const ecs::Entity decal = world.registry.create();
    world.registry.emplace<scene::Transform>(decal, scene::Transform{glm::vec3(0), {}, glm::vec3(3.0f)});
    world.registry.emplace<scene::Decal>(decal);
    DeclaredFrame frame;
    frame.declare(world.plan(RenderingPath::Deferred));
    EXPECT_EQ(frame.passes(),
              (std::vector<std::string>{"gbuffer", "decals", "reflections", "lighting", "forward phases"}));
    // The decals read the depth (set 2; set 1 is the decal's maps) and blend into RT0, RT2, RT3.
    EXPECT_EQ(frame.sampled("decals"), (std::vector<std::string>{"depth + stencil"}));
    EXPECT_EQ(frame.compiled("decals").sets,
              (std::vector<SetLayoutDesc>{{2, {{0, kSampler, 1, VK_SHADER_STAGE_FRAGMENT_BIT}}}}));
    EXPECT_NE(frame.barrier_into("decals", "depth + stencil", kDepthRead), nullptr);

    // An object that receives none is drawn after them; the forward path draws none at all.
    const ecs::Entity keeps = world.add_object(glm::vec3(0.0f, 0.0f, 0.5f));
    world.registry.get<scene::MeshRef>(keeps).receive_decals = false;
    frame.declare(world.plan(RenderingPath::Deferred));
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"gbuffer", "decals", "gbuffer (no decals)", "reflections",
                                                        "lighting", "forward phases"}));
    frame.declare(world.plan(RenderingPath::Forward));
    EXPECT_EQ(frame.passes(), (std::vector<std::string>{"forward"}));
}

TEST(FrameDeclaration, TiledLightingIsAComputePassThatStoresIntoTheLightBuffer) {
    render::PlannerWorld world = lit_world();
    world.lighting = render::LightingMode::Tiled;
    DeclaredFrame frame;
    frame.declare(world.plan(RenderingPath::Deferred, true));
    const std::vector<std::string> order = frame.passes();
    const auto at = [&](const char* name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
    ASSERT_NE(at("light tiles"), std::ptrdiff_t(order.size()));
    EXPECT_LT(at("gbuffer"), at("light tiles"));
    EXPECT_LT(at("light tiles"), at("lighting")) << "the shadowed lights' volumes blend over the tiles' result";
    const ImageBarrier* storage = frame.barrier_into("light tiles", "HDR colour / RT3 (HDR)", VK_IMAGE_LAYOUT_GENERAL);
    ASSERT_NE(storage, nullptr);
    EXPECT_EQ(storage->src_stages, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT) << "after the G-buffer wrote it";
    const std::vector<SetLayoutDesc>& sets = frame.compiled("light tiles").sets;
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].bindings.back(),
              (SetBinding{kTiledTargetBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT}));
    // A device without storage support for the light buffer formats cannot run the plan.
    FrameSetup no_storage;
    no_storage.tiled_lighting = false;
    EXPECT_THROW(frame.declare(world.plan(RenderingPath::Deferred, true), no_storage), Error);
}

TEST(FrameDeclaration, ADepthViewNobodyReadsIsCulledAndTheFrameDebuggersReadBackKeepsIt) {
    render::PlannerWorld world = lit_world();
    render::DepthViewRequest view;
    view.view = glm::lookAt(glm::vec3(0, 10, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    view.projection = glm::ortho(-5.0f, 5.0f, -5.0f, 5.0f, 0.1f, 20.0f);
    view.near_plane = 0.1f;
    view.far_plane = 20.0f;
    view.orthographic = true;
    view.size = 64;
    DeclaredFrame frame;
    const render::FramePlan plan = world.plan(RenderingPath::Forward, false, {}, {view});
    frame.declare(plan);
    EXPECT_EQ(frame.graph.culled(), (std::vector<std::string>{"depth view 1"}));
    frame.request.capture_depth_view = 1;
    frame.declare(plan);
    EXPECT_TRUE(frame.graph.culled().empty());
    const std::vector<std::string> order = frame.passes();
    const auto at = [&](const char* name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
    EXPECT_EQ(at("depth view 1"), 0);
    EXPECT_LT(at("capture depth view"), std::ptrdiff_t(order.size()));
    EXPECT_EQ(frame.declared.depth_capture_extent.width, 64u);
}

TEST(FrameDeclaration, PresentingAndCapturingEndTheFrame) {
    render::PlannerWorld world = lit_world();
    DeclaredFrame frame;
    frame.request.capture = true;
    FrameSetup window;
    window.ui = true;
    window.swapchain = FrameSetup::Swapchain{VK_NULL_HANDLE, {8, 8}};
    frame.declare(world.plan(RenderingPath::Forward), window);
    const std::vector<std::string> order = frame.passes();
    ASSERT_GE(order.size(), 3u);
    EXPECT_EQ(std::vector<std::string>(order.end() - 3, order.end()),
              (std::vector<std::string>{"capture", "ui", "present blit"}))
        << "screenshots show the scene without the panel";
    ASSERT_EQ(frame.graph.final_barriers().size(), 1u);
    EXPECT_EQ(frame.graph.final_barriers()[0].new_layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

// Settings declared with the features: each once in list order (a feature in two paths' lists
// declares its settings once), two different declarations of one name an error. The built-in
// features' list is what declared_settings() returns, and it resolves.
void add_nothing(FrameBuilder&) {}
const std::array kSsaoSettings = {
    render::SettingDecl{"ssao.enabled", render::SettingType::Bool, 0, 1, {0, 1, 1}, "on or off"},
    render::SettingDecl{"ssao.radius", render::SettingType::Float, 0.05, 5, {0.3, 0.5, 0.5}, "metres"},
};
const std::array kDecalSettings = {
    render::SettingDecl{"decals.enabled", render::SettingType::Bool, 0, 1, {1, 1, 1}, ""},
};
// As a path's list is written: a constexpr array of features naming their declarations.
constexpr std::array kTestForward = {Feature{"ssao", add_nothing, kSsaoSettings}, Feature{"post", add_nothing}};
constexpr std::array kTestDeferred = {Feature{"decals", add_nothing, kDecalSettings},
                                      Feature{"ssao", add_nothing, kSsaoSettings}};

TEST(FrameDeclaration, FeaturesDeclareTheirSettingsOnce) {
    const std::vector<render::SettingDecl> settings = collect_settings({kTestForward, kTestDeferred});
    std::vector<std::string> names;
    for (const render::SettingDecl& decl : settings) names.push_back(decl.name);
    EXPECT_EQ(names, (std::vector<std::string>{"ssao.enabled", "ssao.radius", "decals.enabled"}));
    EXPECT_TRUE(collect_settings({}).empty());

    std::array<render::SettingDecl, 1> other = {kSsaoSettings[1]};
    other[0].max = 10;
    const std::array clash = {Feature{"other ssao", add_nothing, other}};
    EXPECT_THROW(collect_settings({kTestForward, clash}), Error);
    std::array<render::SettingDecl, 1> bad = {kSsaoSettings[1]};
    bad[0].name = "radius";
    const std::array unnamed = {Feature{"bad", add_nothing, bad}};
    EXPECT_THROW(collect_settings({unnamed}), Error);

    const std::span<const render::SettingDecl> declared = declared_settings();
    EXPECT_EQ(std::vector<render::SettingDecl>(declared.begin(), declared.end()),
              collect_settings({forward_features(), deferred_features(), frame_end_features()}));
    EXPECT_EQ(render::resolve_settings(declared, 2, {}).size(), declared.size());
}

TEST(FrameDeclaration, TheYardstickRunsItsFloorPassesUnculledOnlyWhenAsked) {
    render::PlannerWorld world = lit_world();
    render::FramePlan plan = world.plan(RenderingPath::Deferred);
    DeclaredFrame frame;
    frame.declare(plan);
    const std::vector<std::string> plain = frame.passes();
    for (const std::string& pass : plain) EXPECT_EQ(pass.rfind("yardstick", 0), std::string::npos) << pass;
    // Nothing reads their targets, yet they run (kept), after the frame's own passes; the blended
    // one loads what the fill wrote.
    plan.settings.set("yardstick.pass", 2);
    frame.declare(plan);
    std::vector<std::string> expected = plain;
    expected.insert(expected.end(), {"yardstick: fill", "yardstick: blend"});
    EXPECT_EQ(frame.passes(), expected);
    EXPECT_TRUE(frame.graph.culled().empty());
    const auto& blend = frame.graph.pass(frame.compiled("yardstick: blend").pass).accesses;
    ASSERT_EQ(blend.size(), 1u);
    EXPECT_EQ(blend[0].load, VK_ATTACHMENT_LOAD_OP_LOAD);
    // The G-buffer fill draws into four targets of the G-buffer's formats.
    plan.settings.set("yardstick.pass", 3);
    frame.declare(plan);
    const auto& fill = frame.graph.pass(frame.compiled("yardstick: gbuffer fill").pass).accesses;
    std::vector<VkFormat> formats;
    for (const Access& a : fill) formats.push_back(frame.graph.resource(a.resource).format);
    EXPECT_EQ(formats, (std::vector<VkFormat>{kAlbedoFormat, kSpecularFormat, kNormalFormat, kLdrLightFormat}));
}

} // namespace
} // namespace engine::vulkan
