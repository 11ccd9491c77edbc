// Deferred decals (engine/vulkan/features/decals.cpp) where geometry says they must land, on the
// demo scene with decals added: a red decal in open floor turns the floor red inside its box's
// footprint (projected, 2 px in from its edges) and changes no pixel 2 px outside it; a textured
// one shows its texture's u along the box's X; a box that receives no decals keeps its surface
// inside a decal's box while the floor around it takes the decal. The forward path draws none,
// and the plan says why. Validation on.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/scene/bounds.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "golden_image.hpp"
#include "render_harness.hpp"

namespace engine::testing {
namespace {

constexpr std::uint32_t kWidth = 320, kHeight = 180;
constexpr float kEdge = 2.0f; // px: the projected box's edges may move this much (rasterisation)

struct Layout {
    scene::Bounds floor;
    scene::Bounds box; // the largest box on the floor
    std::vector<scene::Bounds> others;
    glm::mat4 view_projection{1.0f};
    glm::vec3 open{0.0f}; // a floor point far from every object, in view
};

glm::vec2 to_pixel(const glm::mat4& view_projection, glm::vec3 p) {
    const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w; // Vulkan: y down
    return {(ndc.x * 0.5f + 0.5f) * float(kWidth), (ndc.y * 0.5f + 0.5f) * float(kHeight)};
}

Layout layout_of(TestScene& world) {
    scene::update_world_transforms(world.registry);
    Layout l;
    std::vector<scene::Bounds> boxes;
    world.registry.view<const scene::MeshRef, const scene::WorldTransform>().each(
        [&](const scene::MeshRef& mesh, const scene::WorldTransform& transform) {
            boxes.push_back(scene::transform_bounds(mesh.local_bounds, transform.matrix));
        });
    const auto area = [](const scene::Bounds& b) { return (b.max.x - b.min.x) * (b.max.z - b.min.z); };
    l.floor = *std::max_element(boxes.begin(), boxes.end(), [&](auto& a, auto& b) { return area(a) < area(b); });
    for (const scene::Bounds& b : boxes) {
        if (area(b) == area(l.floor)) continue;
        l.others.push_back(b);
        const glm::vec3 e = b.max - b.min, best = l.box.max - l.box.min;
        if (std::abs(b.min.y - l.floor.max.y) < 0.05f && e.x * e.y * e.z > best.x * best.y * best.z) l.box = b;
    }
    const glm::mat4 camera = world.registry.get<scene::WorldTransform>(world.camera).matrix;
    l.view_projection =
        scene::projection_matrix(world.registry.get<scene::Camera>(world.camera), float(kWidth) / float(kHeight)) *
        scene::view_matrix(camera);
    // The floor point nearest the camera (lowest in the image) whose surroundings are clear of
    // every object by more than the test decals' half diagonal, in view with a margin.
    float lowest = -1.0f;
    for (int i = 1; i < 40; ++i) {
        for (int j = 1; j < 40; ++j) {
            const glm::vec3 p(glm::mix(l.floor.min.x, l.floor.max.x, i / 40.0f), l.floor.max.y,
                              glm::mix(l.floor.min.z, l.floor.max.z, j / 40.0f));
            const glm::vec2 px = to_pixel(l.view_projection, p);
            if (px.x < 60 || px.y < 40 || px.x > kWidth - 60.0f || px.y > kHeight - 40.0f) continue;
            float nearest = std::numeric_limits<float>::max();
            for (const scene::Bounds& b : l.others)
                nearest = std::min(nearest, glm::length(p - glm::clamp(p, b.min, b.max)));
            if (nearest > 1.5f && px.y > lowest) {
                lowest = px.y;
                l.open = p;
            }
        }
    }
    EXPECT_GT(lowest, 0.0f) << "the demo scene has open floor in view";
    return l;
}

ecs::Entity add_decal(TestScene& world, glm::vec3 position, float yaw_degrees, glm::vec3 size,
                      const scene::Decal& decal) {
    const ecs::Entity e = world.registry.create();
    scene::Transform t;
    t.position = position;
    t.rotation = glm::angleAxis(glm::radians(yaw_degrees), glm::vec3(0.0f, 1.0f, 0.0f));
    t.scale = size;
    world.registry.emplace<scene::Transform>(e, t);
    world.registry.emplace<scene::Decal>(e, decal);
    return e;
}

// The decal box's footprint on the floor (its cross-section at the floor's top), in pixels.
std::array<glm::vec2, 4> footprint(const Layout& l, glm::vec3 centre, float yaw_degrees, glm::vec3 size) {
    const glm::quat q = glm::angleAxis(glm::radians(yaw_degrees), glm::vec3(0.0f, 1.0f, 0.0f));
    std::array<glm::vec2, 4> quad{};
    const glm::vec2 corners[4] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
    for (int i = 0; i < 4; ++i) {
        glm::vec3 p = centre + q * glm::vec3(corners[i].x * size.x, 0.0f, corners[i].y * size.z);
        p.y = l.floor.max.y;
        quad[i] = to_pixel(l.view_projection, p);
    }
    return quad;
}

// The screen rectangle a box's corners span (px), as a quad.
std::array<glm::vec2, 4> projected_rect(const glm::mat4& view_projection, const scene::Bounds& b) {
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
        const glm::vec2 px = to_pixel(view_projection, c);
        lo = glm::min(lo, px);
        hi = glm::max(hi, px);
    }
    return {lo, glm::vec2(hi.x, lo.y), hi, glm::vec2(lo.x, hi.y)};
}

// Signed distance (px) from a pixel centre to a convex quad: positive inside.
float inside_distance(const std::array<glm::vec2, 4>& quad, glm::vec2 p) {
    const glm::vec2 centre = (quad[0] + quad[1] + quad[2] + quad[3]) * 0.25f;
    const auto side = [](glm::vec2 a, glm::vec2 b, glm::vec2 q) {
        const glm::vec2 edge = glm::normalize(b - a);
        return edge.x * (q.y - a.y) - edge.y * (q.x - a.x);
    };
    float d = std::numeric_limits<float>::max();
    for (int i = 0; i < 4; ++i) {
        const glm::vec2 a = quad[i], b = quad[(i + 1) % 4];
        d = std::min(d, side(a, b, centre) > 0.0f ? side(a, b, p) : -side(a, b, p)); // inside: the centre's side
    }
    return d;
}

glm::ivec4 pixel(const assets::RgbaImage& image, int x, int y) {
    const std::uint8_t* p = &image.pixels[(std::size_t(y) * image.width + std::size_t(x)) * 4];
    return {p[0], p[1], p[2], p[3]};
}

RenderRun render(TestScene& world, render::RenderingPath path, bool decals,
                 render::DebugView view = render::DebugView::Shaded) {
    RenderSettings settings;
    settings.view = view;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.path = path;
    settings.settings.set("decals.enabled", decals ? 1.0 : 0.0);
    return render_scene(world, settings);
}

constexpr glm::vec3 kRedDecalSize{2.0f, 1.0f, 1.4f};
constexpr float kRedDecalYaw = 30.0f;

// The demo scene with one plain red decal in open floor.
std::unique_ptr<TestScene> demo_with_red_decal() {
    std::unique_ptr<TestScene> world = open_test_scene("demo");
    scene::Decal red;
    red.color = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    add_decal(*world, layout_of(*world).open, kRedDecalYaw, kRedDecalSize, red);
    return world;
}

TEST(Decals, LandOnTheFloorInsideTheirProjectedBoxAndNowhereElse) {
    const std::unique_ptr<TestScene> world = demo_with_red_decal();
    const Layout l = layout_of(*world);
    const RenderRun plain = render(*world, render::RenderingPath::Deferred, false);
    const RenderRun painted = render(*world, render::RenderingPath::Deferred, true);
    ASSERT_EQ(plain.validation_errors, 0u);
    ASSERT_EQ(painted.validation_errors, 0u);
    EXPECT_EQ(draws_in(painted.plan, render::PassId::Decals), 1u);
    EXPECT_EQ(draws_in(plain.plan, render::PassId::Decals), 0u);
    EXPECT_EQ(plain.plan.decals_not_drawn, "decals.enabled is off");
    EXPECT_TRUE(painted.plan.decals_not_drawn.empty());
    assets::write_png(output_path("decals-deferred.png"), painted.image);

    const std::array<glm::vec2, 4> quad = footprint(l, l.open, kRedDecalYaw, kRedDecalSize);
    std::size_t inside = 0, reddened = 0, outside = 0, changed_outside = 0;
    for (int y = 0; y < int(kHeight); ++y) {
        for (int x = 0; x < int(kWidth); ++x) {
            const float d = inside_distance(quad, {x + 0.5f, y + 0.5f});
            const glm::ivec4 before = pixel(plain.image, x, y), after = pixel(painted.image, x, y);
            if (d >= kEdge) {
                ++inside;
                // Red albedo: the lit floor's red stays, its green and blue light goes.
                reddened += (after.r - after.g) >= (before.r - before.g) + 20 ? 1 : 0;
            } else if (d <= -kEdge) {
                ++outside;
                const glm::ivec4 diff = glm::abs(after - before);
                changed_outside += std::max({diff.r, diff.g, diff.b}) > 1 ? 1 : 0;
            }
        }
    }
    EXPECT_GT(inside, 200u) << "the footprint covers a fair part of the image";
    EXPECT_EQ(reddened, inside) << "every floor pixel 2 px inside the footprint turns red";
    EXPECT_EQ(changed_outside, 0u) << "of " << outside << " pixels 2 px outside the footprint";
}

TEST(Decals, TexturesRunAlongTheBoxsAxes) {
    // A texture red for u < 0.5 and green above: the box's +X half of the footprint is green.
    const std::unique_ptr<TestScene> world = open_test_scene("demo");
    const Layout l = layout_of(*world);
    assets::TextureAsset halves;
    halves.name = "halves";
    halves.mipmaps = false;
    assets::RgbaImage image;
    image.width = 8;
    image.height = 8;
    image.pixels.resize(8 * 8 * 4);
    for (std::uint32_t y = 0; y < 8; ++y) {
        for (std::uint32_t x = 0; x < 8; ++x) {
            std::uint8_t* p = &image.pixels[(y * 8 + x) * 4];
            p[0] = x < 4 ? 255 : 0;
            p[1] = x < 4 ? 0 : 255;
            p[2] = 0;
            p[3] = 255;
        }
    }
    halves.mips.push_back(image);
    halves.mag_filter = assets::TextureFilter::Nearest;
    halves.min_filter = assets::TextureFilter::Nearest;
    scene::Decal decal;
    decal.albedo_texture = world->textures.add(halves);
    add_decal(*world, l.open, kRedDecalYaw, kRedDecalSize, decal);
    const RenderRun painted = render(*world, render::RenderingPath::Deferred, true);
    ASSERT_EQ(painted.validation_errors, 0u);
    const glm::quat q = glm::angleAxis(glm::radians(kRedDecalYaw), glm::vec3(0.0f, 1.0f, 0.0f));
    for (const float u : {0.25f, 0.75f}) {
        const glm::vec3 p = l.open + q * glm::vec3((u - 0.5f) * kRedDecalSize.x, 0.0f, 0.0f);
        const glm::vec2 px = to_pixel(l.view_projection, glm::vec3(p.x, l.floor.max.y, p.z));
        const glm::ivec4 c = pixel(painted.image, int(px.x), int(px.y));
        SCOPED_TRACE("u " + std::to_string(u) + " at pixel " + std::to_string(int(px.x)) + ", " +
                     std::to_string(int(px.y)));
        if (u < 0.5f) {
            EXPECT_GT(c.r, c.g + 20);
        } else {
            EXPECT_GT(c.g, c.r + 20);
        }
    }
}

TEST(Decals, AnObjectThatReceivesNoneKeepsItsSurface) {
    // A decal around the base of the floor's largest box: the floor around it takes the decal,
    // the box does only when it receives decals. Seen in the G-buffer's albedo, which is what a
    // decal changes (a metallic box's look is mostly its specular colour, which stays).
    const auto render_with = [](bool box_receives, bool decals, std::array<glm::vec2, 4>& quad,
                                std::array<glm::vec2, 4>& box_face, Layout& layout) {
        const std::unique_ptr<TestScene> world = open_test_scene("demo");
        layout = layout_of(*world);
        const scene::Bounds box = layout.box;
        world->registry.view<scene::MeshRef, const scene::WorldTransform>().each(
            [&](scene::MeshRef& mesh, const scene::WorldTransform& transform) {
                const scene::Bounds b = scene::transform_bounds(mesh.local_bounds, transform.matrix);
                if (glm::all(glm::equal(b.min, box.min)) && glm::all(glm::equal(b.max, box.max))) {
                    mesh.receive_decals = box_receives;
                }
            });
        const glm::vec3 extent = box.max - box.min;
        const glm::vec3 size(extent.x * 2.2f, extent.y, extent.z * 2.2f); // its lower half, and floor around it
        const glm::vec3 centre(box.center().x, layout.floor.max.y, box.center().z);
        scene::Decal blue;
        blue.color = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
        add_decal(*world, centre, 0.0f, size, blue);
        quad = footprint(layout, centre, 0.0f, size);
        // The box's lower half as the camera sees it.
        box_face = projected_rect(layout.view_projection, {box.min, box.max - glm::vec3(0.0f, extent.y * 0.55f, 0.0f)});
        return render(*world, render::RenderingPath::Deferred, decals, render::DebugView::Albedo);
    };
    std::array<glm::vec2, 4> quad{}, box_face{};
    Layout layout;
    const RenderRun plain = render_with(false, false, quad, box_face, layout);
    const RenderRun kept = render_with(false, true, quad, box_face, layout);
    const RenderRun painted = render_with(true, true, quad, box_face, layout);
    ASSERT_EQ(kept.validation_errors + painted.validation_errors, 0u);
    EXPECT_EQ(draws_in(kept.plan, render::PassId::GBufferNoDecals), 1u) << "the box is drawn after the decals";
    EXPECT_EQ(draws_in(painted.plan, render::PassId::GBufferNoDecals), 0u);
    assets::write_png(output_path("decals-no-receiver.png"), kept.image);
    assets::write_png(output_path("decals-receiver.png"), painted.image);

    // Inside the box's projected bounds' inner part: only the box is there (it is convex and
    // nothing stands in front of it in the demo scene's view).
    std::array<glm::vec2, 4> inner = box_face;
    const glm::vec2 mid = (box_face[0] + box_face[2]) * 0.5f;
    for (glm::vec2& c : inner) c = mid + (c - mid) * 0.5f;
    std::size_t on_box = 0, box_kept = 0, box_painted = 0, floor_pixels = 0, floor_painted = 0;
    for (int y = 0; y < int(kHeight); ++y) {
        for (int x = 0; x < int(kWidth); ++x) {
            const glm::vec2 p(x + 0.5f, y + 0.5f);
            const glm::ivec4 before = pixel(plain.image, x, y);
            const bool bluer_kept = pixel(kept.image, x, y).b - pixel(kept.image, x, y).r >= before.b - before.r + 20;
            if (inside_distance(inner, p) >= kEdge) {
                ++on_box;
                const glm::ivec4 diff = glm::abs(pixel(kept.image, x, y) - before);
                box_kept += std::max({diff.r, diff.g, diff.b}) <= 1 ? 1 : 0;
                const glm::ivec4 recv = pixel(painted.image, x, y);
                box_painted += recv.b - recv.r >= before.b - before.r + 20 ? 1 : 0;
            } else if (inside_distance(quad, p) >= kEdge &&
                       std::all_of(layout.others.begin(), layout.others.end(), [&](const scene::Bounds& b) {
                           return inside_distance(projected_rect(layout.view_projection, b), p) <= -kEdge;
                       })) {
                // The floor: no object's projected bounds hold the pixel.
                ++floor_pixels;
                floor_painted += bluer_kept ? 1 : 0;
            }
        }
    }
    ASSERT_GT(on_box, 20u);
    EXPECT_EQ(box_kept, on_box) << "the box that receives no decals is unchanged";
    EXPECT_GT(box_painted, on_box / 2) << "the same box receiving decals turns blue";
    ASSERT_GT(floor_pixels, 100u);
    EXPECT_EQ(floor_painted, floor_pixels) << "the floor around it takes the decal";
}

TEST(Decals, TheForwardPathDrawsNoneAndSaysWhy) {
    const std::unique_ptr<TestScene> world = demo_with_red_decal();
    const RenderRun forward = render(*world, render::RenderingPath::Forward, true);
    ASSERT_EQ(forward.validation_errors, 0u);
    EXPECT_EQ(draws_in(forward.plan, render::PassId::Decals), 0u);
    EXPECT_NE(forward.plan.decals_not_drawn.find("forward path"), std::string::npos) << forward.plan.decals_not_drawn;
    EXPECT_EQ(forward.plan.stats.decals, 1u);
    EXPECT_EQ(forward.plan.stats.visible_decals, 0u);
}

} // namespace
} // namespace engine::testing
