// Depth-only views planned with the camera's (shadow cascades, spot maps, point cube faces) without
// a device: which renderables each view's frustum holds (FramePlan::view_masks), what its Shadows
// pass draws, how the views' draws are ordered, and that the camera's own plan does not change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/render/culling.hpp"
#include "engine/render/extract.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "planner_world.hpp"

namespace engine::render {
namespace {

using Indices = std::set<std::uint32_t>;

// A view at `eye` looking at `target`, with the projection of `camera` (square map).
DepthViewRequest depth_view(glm::vec3 eye, glm::vec3 target, glm::vec3 up, const scene::Camera& camera) {
    DepthViewRequest view;
    view.view = glm::lookAt(eye, target, up);
    view.projection = scene::projection_matrix(camera, 1.0f);
    view.near_plane = camera.near_plane;
    view.far_plane = camera.far_plane;
    view.orthographic = camera.orthographic;
    return view;
}

// Looking straight down at (centre.x, centre.z) from `height` above it: an orthographic map of
// `half` units either side, reaching `depth` below the eye.
DepthViewRequest looking_down(glm::vec3 centre, float half, float height = 50.0f, float depth = 100.0f) {
    scene::Camera camera;
    camera.orthographic = true;
    camera.ortho_size = half;
    camera.near_plane = 0.0f;
    camera.far_plane = depth;
    return depth_view(centre + glm::vec3(0.0f, height, 0.0f), centre, glm::vec3(0.0f, 0.0f, -1.0f), camera);
}

// A perspective view (a spot light's map, a cube face): `fov` degrees, square.
DepthViewRequest perspective(glm::vec3 eye, glm::vec3 direction, glm::vec3 up, float fov, float near, float far) {
    scene::Camera camera;
    camera.fov_y_degrees = fov;
    camera.near_plane = near;
    camera.far_plane = far;
    return depth_view(eye, eye + direction, up, camera);
}

// The planner's test world, planned with depth views first in the arguments.
struct World : PlannerWorld {
    using PlannerWorld::PlannerWorld;
    FramePlan plan(std::vector<DepthViewRequest> depth_views, RenderingPath path = RenderingPath::Deferred,
                   BatchingSettings batching = {}, bool hdr = false) {
        return PlannerWorld::plan(path, hdr, batching, std::move(depth_views));
    }
};

constexpr BatchingSettings kNoBatching{.dynamic_batching = false, .instancing = false};

// The renderables an object's position (its model's translation) names, by a test on positions.
template <typename Predicate>
Indices renderables_where(const FramePlan& plan, Predicate&& predicate) {
    Indices out;
    for (std::uint32_t i = 0; i < plan.stats.renderables; ++i) {
        if (predicate(glm::vec3(model_matrix(plan.objects[i])[3]))) out.insert(i);
    }
    return out;
}

Indices with_mask_bit(const FramePlan& plan, std::uint32_t view) {
    Indices out;
    for (std::uint32_t i = 0; i < plan.view_masks.size(); ++i) {
        if ((plan.view_masks[i] >> view) & 1u) out.insert(i);
    }
    return out;
}

const PassPlan* shadow_pass(const FramePlan& plan, std::uint32_t view) {
    for (const PassPlan& pass : plan.passes) {
        if (pass.id == PassId::Shadows && pass.view == view) return &pass;
    }
    return nullptr;
}

// The renderables a view's Shadows pass draws (each once: the test fails on a repeat).
Indices drawn_by(const FramePlan& plan, std::uint32_t view) {
    Indices out;
    const PassPlan* pass = shadow_pass(plan, view);
    if (pass == nullptr) return out;
    for (const DrawCommand& draw : pass->draws) {
        EXPECT_NE(draw.mesh, kDynamicBatch) << "batching off in these tests: instances are renderables";
        for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
            const std::uint32_t object = plan.instances[draw.first_instance + i];
            EXPECT_LT(object, plan.stats.renderables);
            EXPECT_TRUE(out.insert(object).second) << "renderable " << object << " drawn twice in view " << view;
        }
    }
    return out;
}

bool inside_xz(glm::vec3 p, glm::vec3 centre, float half) {
    return std::abs(p.x - centre.x) < half && std::abs(p.z - centre.z) < half;
}

// A grid of cubes in front of the camera, a patch of them far off to its side (x around 100) and
// one behind it (z around 30).
void add_scene(World& world) {
    for (int i = 0; i < 25; ++i) world.add_object(glm::vec3(float(i % 5) * 2.0f - 4.0f, 0.0f, -float(i / 5) * 2.0f));
    for (int i = 0; i < 16; ++i) {
        world.add_object(glm::vec3(100.0f + float(i % 4) * 3.0f - 4.5f, 0.0f, float(i / 4) * 3.0f - 4.5f));
    }
    for (int i = 0; i < 9; ++i) world.add_object(glm::vec3(float(i % 3) * 2.0f - 2.0f, 0.0f, 30.0f + float(i / 3)));
}

TEST(DepthViews, AnOrthographicViewSeesWhatItCoversWhereverTheCameraLooks) {
    World world;
    add_scene(world);
    const glm::vec3 side(100.0f, 0.0f, 0.0f);
    const glm::vec3 behind(0.0f, 0.0f, 31.0f);
    // The side patch's middle: the inner 2 x 2 of its 4 x 4 cubes (3 units apart, 1 unit wide).
    const FramePlan plan =
        world.plan({looking_down(side, 3.0f), looking_down(behind, 5.0f)}, RenderingPath::Deferred, kNoBatching);
    ASSERT_EQ(plan.views.size(), 3u);
    ASSERT_EQ(plan.view_masks.size(), plan.stats.renderables);

    const Indices camera = with_mask_bit(plan, 0);
    const Indices in_front = renderables_where(plan, [](glm::vec3 p) { return p.z <= 0.0f && p.x < 50.0f; });
    EXPECT_EQ(camera, in_front) << "the camera sees the grid, not the side patch nor what is behind it";
    EXPECT_EQ(plan.stats.visible_objects, in_front.size());

    const Indices side_patch = renderables_where(plan, [&](glm::vec3 p) { return inside_xz(p, side, 3.5f); });
    EXPECT_EQ(side_patch.size(), 4u);
    EXPECT_EQ(with_mask_bit(plan, 1), side_patch);
    EXPECT_EQ(drawn_by(plan, 1), side_patch);

    const Indices behind_camera = renderables_where(plan, [](glm::vec3 p) { return p.z >= 29.0f; });
    EXPECT_EQ(behind_camera.size(), 9u);
    EXPECT_EQ(with_mask_bit(plan, 2), behind_camera);
    EXPECT_EQ(drawn_by(plan, 2), behind_camera) << "objects behind the camera still cast";
    for (const std::uint32_t i : behind_camera) EXPECT_EQ(plan.view_masks[i], 1u << 2);

    EXPECT_EQ(plan.stats.views, 3u);
    EXPECT_EQ(plan.stats.depth_view_items, side_patch.size() + behind_camera.size());
    // Nothing else is in a view: no stray bits past the views.
    for (const std::uint32_t mask : plan.view_masks) EXPECT_EQ(mask >> 3, 0u);
}

TEST(DepthViews, DepthViewsCarryTheirConstantsAndTarget) {
    World world;
    world.add_object(glm::vec3(0.0f));
    DepthViewRequest request = looking_down(glm::vec3(3.0f, 0.0f, -2.0f), 4.0f, 20.0f, 40.0f);
    request.size = 2048;
    request.layer = 3;
    const FramePlan plan = world.plan({request});
    ASSERT_EQ(plan.views.size(), 2u);
    EXPECT_EQ(plan.camera().kind, ViewKind::Camera);
    const ViewPlan& view = plan.views[1];
    EXPECT_EQ(view.kind, ViewKind::Depth);
    EXPECT_EQ(view.size, 2048u);
    EXPECT_EQ(view.layer, 3u);
    EXPECT_TRUE(view.orthographic);
    EXPECT_FLOAT_EQ(view.near_plane, 0.0f);
    EXPECT_FLOAT_EQ(view.far_plane, 40.0f);
    EXPECT_EQ(view.constants.view, request.view);
    EXPECT_EQ(view.constants.projection, request.projection);
    EXPECT_EQ(view.constants.view_projection, request.projection * request.view);
    const glm::mat4 identity = view.constants.inverse_view_projection * view.constants.view_projection;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(identity[c][r], c == r ? 1.0f : 0.0f, 1e-4f);
    }
    EXPECT_NEAR(view.constants.eye_position.x, 3.0f, 1e-5f);
    EXPECT_NEAR(view.constants.eye_position.y, 20.0f, 1e-5f);
    EXPECT_NEAR(view.constants.eye_position.z, -2.0f, 1e-5f);
    const PassPlan* pass = shadow_pass(plan, 1);
    ASSERT_NE(pass, nullptr);
    EXPECT_EQ(pass->draws.size(), 1u);
}

TEST(DepthViews, APerspectiveViewSeesItsConeLikeASpotLight) {
    World world;
    add_scene(world);
    // A spot light 10 above the side patch's corner cube (95.5, 0, -4.5), looking straight down,
    // 20 degrees: under 1.9 units either side at the ground, where the next cubes start 2.5 away.
    // It sees that cube alone.
    const glm::vec3 corner(95.5f, 0.0f, -4.5f);
    const FramePlan plan = world.plan(
        {perspective(corner + glm::vec3(0, 10, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, -1), 20.0f, 0.5f, 20.0f)},
        RenderingPath::Forward, kNoBatching);
    const Indices corner_cube = renderables_where(plan, [&](glm::vec3 p) { return glm::distance(p, corner) < 0.1f; });
    ASSERT_EQ(corner_cube.size(), 1u);
    EXPECT_EQ(with_mask_bit(plan, 1), corner_cube);
    EXPECT_EQ(drawn_by(plan, 1), corner_cube);

    // Wider (120 degrees, about 17 units either side at the ground): the whole side patch, nothing
    // of the grid 90 units away; and a far plane short of the ground sees nothing.
    const glm::vec3 side(100.0f, 0.0f, 0.0f);
    const FramePlan wide = world.plan(
        {perspective(side + glm::vec3(0, 10, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, -1), 120.0f, 0.5f, 20.0f),
         perspective(side + glm::vec3(0, 10, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, -1), 120.0f, 0.5f, 8.0f)},
        RenderingPath::Forward, kNoBatching);
    const Indices patch = renderables_where(wide, [&](glm::vec3 p) { return inside_xz(p, side, 10.0f); });
    EXPECT_EQ(patch.size(), 16u);
    EXPECT_EQ(with_mask_bit(wide, 1), patch);
    EXPECT_EQ(drawn_by(wide, 1), patch);
    EXPECT_TRUE(with_mask_bit(wide, 2).empty());
    EXPECT_EQ(shadow_pass(wide, 2), nullptr) << "a view with nothing to draw has no pass";
}

// A point light's six cube faces (90 degrees each) cover everything around it within the far
// plane, each object at least once, and nothing beyond it.
TEST(DepthViews, ACubeOfSixFacesCoversEveryObjectWithinItsFarPlane) {
    World world;
    const glm::vec3 light(200.0f, 5.0f, 200.0f);
    constexpr float kFar = 20.0f;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> offset(-kFar + 1.0f, kFar - 1.0f);
    std::vector<bool> expect_covered;
    for (int i = 0; i < 400; ++i) {
        glm::vec3 p(offset(rng), offset(rng), offset(rng));
        if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) < 1.0f) p.x += 2.0f; // not inside the near cube
        world.add_object(light + p);
    }
    // Out of reach: beyond the far plane on each axis.
    for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1)}) {
        world.add_object(light + axis * (kFar + 2.0f));
    }
    const struct {
        glm::vec3 direction, up;
    } faces[6] = {{{1, 0, 0}, {0, -1, 0}},  {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                  {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}},  {{0, 0, -1}, {0, -1, 0}}};
    std::vector<DepthViewRequest> views;
    for (std::uint32_t f = 0; f < 6; ++f) {
        views.push_back(perspective(light, faces[f].direction, faces[f].up, 90.0f, 0.1f, kFar));
        views.back().layer = f;
    }
    const FramePlan plan = world.plan(views, RenderingPath::Deferred, kNoBatching);
    std::size_t drawn = 0;
    for (std::uint32_t i = 0; i < plan.stats.renderables; ++i) {
        const glm::vec3 p = glm::vec3(model_matrix(plan.objects[i])[3]) - light;
        const bool within = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) < kFar;
        const std::uint32_t faces_mask = (plan.view_masks[i] >> 1) & 0x3Fu;
        EXPECT_EQ(faces_mask != 0, within) << "object at offset " << p.x << " " << p.y << " " << p.z;
        for (std::uint32_t f = 0; f < 6; ++f) {
            const bool drawn_in_face = drawn_by(plan, 1 + f).count(i) != 0;
            EXPECT_EQ(drawn_in_face, ((faces_mask >> f) & 1u) != 0);
            drawn += drawn_in_face ? 1 : 0;
        }
    }
    EXPECT_EQ(plan.stats.depth_view_items, drawn);
    EXPECT_GE(drawn, 400u);
}

// Depth views draw opaque and cutout objects (cutout with its material, for the alpha test), in
// both paths and whether or not the material has a deferred pass; never fading or transparent ones.
// Unity's renderer switch: a mesh whose cast switch is off is in the depth view's frustum (its mask
// bit is set) but draws no depth there; the camera still draws it.
TEST(DepthViews, AMeshThatCastsNoShadowIsNotDrawnIntoDepthViews) {
    World world;
    for (int i = 0; i < 6; ++i) {
        const ecs::Entity e = world.add_object(glm::vec3(float(i) * 2.0f - 5.0f, 0.0f, 0.0f));
        if (i % 2 == 1) world.registry.get<scene::MeshRef>(e).cast_shadows = false;
    }
    const FramePlan plan = world.plan({looking_down(glm::vec3(0.0f), 15.0f)}, RenderingPath::Deferred, kNoBatching);
    EXPECT_EQ(with_mask_bit(plan, 1).size(), 6u) << "the frustum holds them all";
    EXPECT_EQ(plan.stats.gbuffer_objects, 6u) << "the camera draws every one";
    const PassPlan* pass = shadow_pass(plan, 1);
    ASSERT_NE(pass, nullptr);
    Indices casters;
    for (const DrawCommand& draw : pass->draws) {
        for (std::uint32_t i = 0; i < draw.instance_count; ++i) casters.insert(plan.instances[draw.first_instance + i]);
    }
    EXPECT_EQ(casters, renderables_where(plan, [](glm::vec3 p) { return int(std::lround(p.x + 5.0f)) % 4 == 0; }))
        << "only the even ones (x = -5, -1, 3) cast";
}

TEST(DepthViews, TransparentObjectsNeverCastCutoutOnesDoWithTheirMaterialOpaqueOnesShareOne) {
    World world;
    scene::Material fade;
    fade.mode = scene::RenderingMode::Fade;
    scene::Material transparent;
    transparent.mode = scene::RenderingMode::Transparent;
    scene::Material cutout;
    cutout.mode = scene::RenderingMode::Cutout;
    scene::Material forward_only;
    forward_only.supports_deferred = false;
    const scene::MaterialHandle fade_material = world.materials.add(fade);
    const scene::MaterialHandle transparent_material = world.materials.add(transparent);
    const scene::MaterialHandle cutout_material = world.materials.add(cutout);
    const scene::MaterialHandle forward_material = world.materials.add(forward_only);
    const scene::MaterialHandle in_order[] = {world.standard, fade_material, transparent_material, cutout_material,
                                              forward_material};
    for (int i = 0; i < 10; ++i) world.add_object(glm::vec3(float(i) * 2.0f - 9.0f, 0.0f, 0.0f), in_order[i % 5]);
    for (const RenderingPath path : {RenderingPath::Deferred, RenderingPath::Forward}) {
        SCOPED_TRACE(path_name(path));
        const FramePlan plan = world.plan({looking_down(glm::vec3(0.0f), 15.0f)}, path, kNoBatching);
        EXPECT_EQ(with_mask_bit(plan, 1).size(), 10u) << "the frustum holds them all";
        const PassPlan* pass = shadow_pass(plan, 1);
        ASSERT_NE(pass, nullptr);
        Indices casters;
        bool seen_cutout = false;
        for (const DrawCommand& draw : pass->draws) {
            const std::uint32_t object = plan.instances[draw.first_instance];
            casters.insert(object);
            // Cutout casters keep their material (the alpha test); opaque ones all draw with the first
            // opaque material, as Unity batches shadow casters whose caster pass reads no material.
            const std::uint32_t own = plan.objects[object].material;
            EXPECT_EQ(draw.material, own == cutout_material.id ? own : world.standard.id);
            EXPECT_NE(draw.material, fade_material.id);
            EXPECT_NE(draw.material, transparent_material.id);
            const bool is_cutout = draw.material == cutout_material.id;
            EXPECT_FALSE(seen_cutout && !is_cutout) << "cutout after opaque (the queue order)";
            seen_cutout |= is_cutout;
        }
        EXPECT_TRUE(seen_cutout);
        EXPECT_EQ(casters.size(), 6u); // 2 standard, 2 cutout, 2 forward-only
        EXPECT_EQ(plan.stats.depth_view_items, 6u);
    }
}

// Inside a depth view's pass, draws of one state go front to back along the view's own axis.
TEST(DepthViews, ADepthViewDrawsFrontToBackAlongItsOwnAxis) {
    World world;
    // Stacked upwards at scattered heights: looking down, higher is nearer.
    const float heights[] = {3.0f, 11.0f, 0.0f, 7.0f, 5.0f, 13.0f, 1.0f, 9.0f};
    for (int i = 0; i < 8; ++i) world.add_object(glm::vec3(float(i % 3), heights[i], float(i % 2)));
    const FramePlan plan =
        world.plan({looking_down(glm::vec3(0.0f), 5.0f, 30.0f, 60.0f)}, RenderingPath::Deferred, kNoBatching);
    const PassPlan* pass = shadow_pass(plan, 1);
    ASSERT_NE(pass, nullptr);
    ASSERT_EQ(pass->draws.size(), 8u);
    float previous_height = 1e9f;
    for (const DrawCommand& draw : pass->draws) {
        const float height = model_matrix(plan.objects[plan.instances[draw.first_instance]])[3].y;
        EXPECT_LT(height, previous_height);
        previous_height = height;
    }
}

// Every view's items are one sorted array: the plan's passes (and so their instances) come view by
// view, the camera's first; each pass names its view.
TEST(DepthViews, PassesComeInExecutionOrderTheDepthViewsFirst) {
    World world;
    add_scene(world);
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Point, glm::vec3(0, 1, -2), 4.0f);
    const FramePlan plan = world.plan({looking_down(glm::vec3(100, 0, 0), 8.0f), looking_down(glm::vec3(0), 8.0f),
                                       looking_down(glm::vec3(0, 0, 31), 5.0f)},
                                      RenderingPath::Deferred, {}, true);
    // Depth views first, in view order, then the camera. The camera's instances come first in the
    // instance array (the same as without depth views), then the depth views', each group's in
    // pass order.
    std::uint32_t previous_view = 1;
    std::uint32_t camera_first = 0, depth_first = 0;
    std::uint32_t camera_last = 0, depth_start = UINT32_MAX;
    std::size_t shadow_passes = 0;
    bool camera_started = false;
    for (const PassPlan& pass : plan.passes) {
        EXPECT_EQ(pass.id == PassId::Shadows, pass.view != 0) << pass_name(pass.id);
        if (pass.view == 0) {
            camera_started = true;
        } else {
            EXPECT_FALSE(camera_started) << "depth view " << pass.view << " after a camera pass";
            EXPECT_GE(pass.view, previous_view);
            previous_view = pass.view;
        }
        shadow_passes += pass.id == PassId::Shadows ? 1 : 0;
        std::uint32_t& previous_first = pass.view == 0 ? camera_first : depth_first;
        for (const DrawCommand& draw : pass.draws) {
            if (draw.mesh >= world.meshes.size() && draw.mesh != kDynamicBatch) continue; // full-screen, volumes
            EXPECT_GE(draw.first_instance, previous_first);
            previous_first = draw.first_instance;
            if (pass.view == 0) camera_last = std::max(camera_last, draw.first_instance + draw.instance_count);
            if (pass.view != 0) depth_start = std::min(depth_start, draw.first_instance);
        }
    }
    EXPECT_LE(camera_last, depth_start) << "the camera's instances come before the depth views'";
    EXPECT_EQ(shadow_passes, 3u);
    EXPECT_EQ(plan.passes.front().view, 1u);
    EXPECT_EQ(plan.passes.back().view, 0u);
}

TEST(DepthViews, MoreThan31DepthViewsIsAClearError) {
    World world;
    world.add_object(glm::vec3(0.0f));
    const std::vector<DepthViewRequest> most(kMaxViews - 1, looking_down(glm::vec3(0.0f), 2.0f));
    EXPECT_EQ(world.plan(most).views.size(), kMaxViews);
    std::vector<DepthViewRequest> too_many = most;
    too_many.push_back(looking_down(glm::vec3(0.0f), 2.0f));
    try {
        world.plan(too_many);
        FAIL();
    } catch (const Error& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("32 depth views"), std::string::npos) << what;
        EXPECT_NE(what.find("at most 31"), std::string::npos) << what;
    }
    DepthViewRequest inverted = looking_down(glm::vec3(0.0f), 2.0f);
    inverted.near_plane = inverted.far_plane;
    EXPECT_THROW(world.plan({inverted}), Error);
}

TEST(DepthViews, ARenderableOnlyADepthViewSeesMustNameKnownIds) {
    World world;
    world.add_object(glm::vec3(0.0f));
    world.add_object(glm::vec3(0.0f, 0.0f, 40.0f), scene::MaterialHandle{9}); // behind the camera
    EXPECT_NO_THROW(world.plan({})) << "culled everywhere: not looked at";
    try {
        world.plan({looking_down(glm::vec3(0.0f, 0.0f, 40.0f), 2.0f)});
        FAIL();
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("material 9"), std::string::npos) << error.what();
    }
}

// Everything the camera's plan holds, compared draw by draw and instance by instance (objects by
// their bytes): the passes of view 0, the camera's view, the plain plan's objects and batched
// indices (the depth views' come after them), the material, light and probe counts, the stats.
void expect_same_camera_plan(const FramePlan& plain, const FramePlan& with_views) {
    std::vector<const PassPlan*> camera_passes;
    for (const PassPlan& pass : with_views.passes) {
        if (pass.view == 0) camera_passes.push_back(&pass);
    }
    ASSERT_EQ(camera_passes.size(), plain.passes.size());
    for (std::size_t p = 0; p < plain.passes.size(); ++p) {
        const PassPlan& a = plain.passes[p];
        const PassPlan& b = *camera_passes[p];
        SCOPED_TRACE(testing::Message() << "pass " << p << " " << pass_name(a.id));
        EXPECT_EQ(a.id, b.id);
        ASSERT_EQ(a.draws.size(), b.draws.size());
        for (std::size_t d = 0; d < a.draws.size(); ++d) {
            const DrawCommand& x = a.draws[d];
            const DrawCommand& y = b.draws[d];
            SCOPED_TRACE(d);
            EXPECT_EQ(x.mesh, y.mesh);
            EXPECT_EQ(x.material, y.material);
            EXPECT_EQ(x.first_instance, y.first_instance);
            EXPECT_EQ(x.instance_count, y.instance_count);
            EXPECT_EQ(x.batched_objects, y.batched_objects);
            EXPECT_EQ(x.break_reason, y.break_reason);
            EXPECT_EQ(x.light, y.light);
            EXPECT_EQ(x.mirrored, y.mirrored);
            EXPECT_EQ(x.first_index, y.first_index);
            EXPECT_EQ(x.index_count, y.index_count);
            EXPECT_EQ(x.vertex_offset, y.vertex_offset);
            for (std::uint32_t i = 0; i < x.instance_count; ++i) {
                const std::uint32_t object = plain.instances[x.first_instance + i];
                ASSERT_EQ(object, with_views.instances[y.first_instance + i]);
                EXPECT_EQ(std::memcmp(&plain.objects[object], &with_views.objects[object], sizeof(ObjectGpu)), 0);
            }
        }
    }
    ASSERT_LE(plain.objects.size(), with_views.objects.size());
    EXPECT_EQ(std::memcmp(plain.objects.data(), with_views.objects.data(), plain.objects.size() * sizeof(ObjectGpu)),
              0);
    ASSERT_LE(plain.batched_indices.size(), with_views.batched_indices.size());
    EXPECT_TRUE(
        std::equal(plain.batched_indices.begin(), plain.batched_indices.end(), with_views.batched_indices.begin()));
    EXPECT_EQ(plain.materials.size(), with_views.materials.size());
    EXPECT_EQ(plain.lights.size(), with_views.lights.size());
    EXPECT_EQ(plain.probes.size(), with_views.probes.size());
    const ViewPlan& a = plain.views[0];
    const ViewPlan& b = with_views.views[0];
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(std::memcmp(&a.constants, &b.constants, sizeof(ViewConstants)), 0);
    EXPECT_EQ(a.near_plane, b.near_plane);
    EXPECT_EQ(a.far_plane, b.far_plane);
    EXPECT_EQ(a.orthographic, b.orthographic);
    const FrameStats& s = plain.stats;
    const FrameStats& t = with_views.stats;
    EXPECT_EQ(s.renderables, t.renderables);
    EXPECT_EQ(s.visible_objects, t.visible_objects);
    EXPECT_EQ(s.gbuffer_objects, t.gbuffer_objects);
    EXPECT_EQ(s.forward_objects, t.forward_objects);
    EXPECT_EQ(s.forward_opaque_objects, t.forward_opaque_objects);
    EXPECT_EQ(s.transparent_objects, t.transparent_objects);
    EXPECT_EQ(s.visible_lights, t.visible_lights);
    EXPECT_EQ(s.light_volume_batches, t.light_volume_batches);
    EXPECT_EQ(s.visible_probes, t.visible_probes);
}

// The camera's plan is the same with depth views as without: every view-0 pass, draw, instance
// and object, in both paths, batching on and off, with materials of every kind, mirrored objects
// and lights (the plan without depth views is the one the planner made before depth views).
TEST(DepthViews, TheCamerasPlanDoesNotDependOnTheDepthViews) {
    World world;
    const scene::MeshHandle sphere{world.meshes.add(geometry::make_uv_sphere(0.5f, 8, 8))};
    scene::Material fade;
    fade.mode = scene::RenderingMode::Fade;
    scene::Material cutout;
    cutout.mode = scene::RenderingMode::Cutout;
    scene::Material forward_only;
    forward_only.supports_deferred = false;
    const scene::MaterialHandle materials[] = {world.standard, world.materials.add(fade), world.materials.add(cutout),
                                               world.materials.add(forward_only),
                                               world.materials.add(scene::Material{})};
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (int i = 0; i < 700; ++i) {
        const ecs::Entity e =
            world.add_object(glm::vec3(unit(rng) * 30.0f, unit(rng) * 5.0f, unit(rng) * 40.0f), materials[i % 5]);
        if (i % 3 == 0) world.registry.get<scene::MeshRef>(e).mesh = sphere;
        if (i % 17 == 0) world.registry.get<scene::Transform>(e).scale = glm::vec3(-1.0f, 1.0f, 1.0f);
    }
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    for (int i = 0; i < 6; ++i)
        world.add_light(scene::LightType::Point, glm::vec3(float(i) * 4.0f - 12.0f, 0, -5), 6.0f);
    const std::vector<DepthViewRequest> views = {
        looking_down(glm::vec3(0.0f), 20.0f), looking_down(glm::vec3(0.0f, 0.0f, 30.0f), 15.0f),
        perspective(glm::vec3(5, 10, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, -1), 60.0f, 0.5f, 30.0f)};
    for (const RenderingPath path : {RenderingPath::Deferred, RenderingPath::Forward}) {
        for (const BatchingSettings batching :
             {BatchingSettings{}, BatchingSettings{.instancing = false}, kNoBatching}) {
            SCOPED_TRACE(testing::Message() << path_name(path) << " dynamic " << batching.dynamic_batching
                                            << " instancing " << batching.instancing);
            const FramePlan plain = world.plan({}, path, batching, true);
            EXPECT_TRUE(plain.view_masks.empty()) << "no depth views: no masks";
            EXPECT_EQ(plain.views.size(), 1u);
            EXPECT_EQ(plain.stats.views, 1u);
            EXPECT_EQ(plain.stats.depth_view_items, 0u);
            const FramePlan with_views = world.plan(views, path, batching, true);
            EXPECT_GT(with_views.stats.depth_view_items, 100u);
            expect_same_camera_plan(plain, with_views);
            // A steady planner gives the same: plan with views, then without, on one planner.
            FramePlanner planner;
            PlanRequest request;
            request.camera = world.camera;
            request.view.path = path;
            request.view.hdr = true;
            request.batching = batching;
            FramePlan reused;
            request.depth_views = views;
            planner.plan(world.registry, world.materials, world.meshes, request, reused);
            request.depth_views.clear();
            planner.plan(world.registry, world.materials, world.meshes, request, reused);
            EXPECT_TRUE(reused.view_masks.empty());
            expect_same_camera_plan(plain, reused);
        }
    }
}

// Culling while extracting gives, for every view, cull_aabbs's set over that view's frustum and
// the extracted boxes: rotated, scaled and mirrored objects, a short last block, both extraction
// paths (the dense walk when the storages line up, the ECS view otherwise).
TEST(DepthViews, CullingWhileExtractingFindsWhatCullAabbsFindsInEveryView) {
    for (const bool camera_first : {true, false}) {
        SCOPED_TRACE(camera_first ? "camera first: the ECS view" : "camera last: the dense arrays");
        World world(camera_first);
        std::mt19937 rng(21);
        std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
        for (int i = 0; i < 32 * 40 + 7; ++i) {
            const ecs::Entity e = world.add_object(glm::vec3(unit(rng) * 60.0f, unit(rng) * 10.0f, unit(rng) * 60.0f));
            scene::Transform& t = world.registry.get<scene::Transform>(e);
            t.rotation =
                glm::angleAxis(unit(rng) * 3.0f, glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 0.01f));
            t.scale =
                glm::vec3(1.0f + std::abs(unit(rng)) * 3.0f, 0.5f + std::abs(unit(rng)), rng() % 5 == 0 ? -1.0f : 1.0f);
        }
        if (!camera_first) world.add_camera();
        const std::vector<DepthViewRequest> views = {
            looking_down(glm::vec3(20.0f, 0.0f, 20.0f), 12.0f),
            looking_down(glm::vec3(-30.0f, 0.0f, 40.0f), 25.0f, 5.0f, 10.0f),
            perspective(glm::vec3(0, 20, 0), glm::normalize(glm::vec3(1, -1, 0.3f)), glm::vec3(0, 1, 0), 50.0f, 1.0f,
                        70.0f),
            perspective(glm::vec3(-10, 0, 30), glm::vec3(0, 0, 1), glm::vec3(0, 1, 0), 90.0f, 0.1f, 25.0f),
        };
        const FramePlan plan = world.plan(views, RenderingPath::Deferred, kNoBatching);
        // Which extraction path ran: the dense walk needs the renderables to lead the world transforms.
        const auto mesh_entities = world.registry.find_storage<scene::MeshRef>()->entities();
        const auto world_entities = world.registry.find_storage<scene::WorldTransform>()->entities();
        EXPECT_EQ(std::equal(mesh_entities.begin(), mesh_entities.end(), world_entities.begin()), !camera_first);
        ExtractedScene scene;
        std::vector<ObjectGpu> objects;
        extract_scene(world.registry, scene, objects);
        ASSERT_EQ(plan.view_masks.size(), scene.renderables.size());
        for (std::uint32_t v = 0; v < plan.views.size(); ++v) {
            SCOPED_TRACE(v);
            std::vector<std::uint32_t> expected;
            cull_aabbs(frustum_from_view_projection(plan.views[v].constants.view_projection),
                       scene.renderables.world_bounds, expected);
            EXPECT_GT(expected.size(), 20u);
            EXPECT_LT(expected.size(), scene.renderables.size());
            const Indices found = with_mask_bit(plan, v);
            EXPECT_EQ(std::vector<std::uint32_t>(found.begin(), found.end()), expected);
            if (v > 0) {
                EXPECT_EQ(drawn_by(plan, v), found) << "every object here casts";
            }
        }
    }
}

} // namespace
} // namespace engine::render
