// Ambient occlusion (engine/vulkan/features/ambient_occlusion.cpp) where geometry says it must
// be: on the demo scene's floor, right in front of its largest box's base the image darkens when
// ssao.enabled is on; on the floor far from every object it stays as it was (within 1/255). Both
// paths, validation on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "engine/scene/bounds.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "golden_image.hpp"
#include "render_harness.hpp"

namespace engine::testing {
namespace {

constexpr std::uint32_t kWidth = 320, kHeight = 180;

struct FloorPoints {
    glm::ivec2 near_base; // on the floor just in front of the box's base (toward the camera)
    glm::ivec2 far_away;  // on the floor, far from every object
};

glm::ivec2 project(const glm::mat4& view_projection, glm::vec3 p) {
    const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w; // Vulkan: y down
    return {int(std::floor((ndc.x * 0.5f + 0.5f) * float(kWidth))),
            int(std::floor((ndc.y * 0.5f + 0.5f) * float(kHeight)))};
}

FloorPoints floor_points() {
    const std::unique_ptr<TestScene> world = open_test_scene("demo");
    engine::scene::update_world_transforms(world->registry);
    std::vector<engine::scene::Bounds> boxes;
    world->registry.view<const engine::scene::MeshRef, const engine::scene::WorldTransform>().each(
        [&](const engine::scene::MeshRef& mesh, const engine::scene::WorldTransform& transform) {
            boxes.push_back(engine::scene::transform_bounds(mesh.local_bounds, transform.matrix));
        });
    // The floor: the widest, flattest box; the box: the largest resting on it.
    const auto area = [](const engine::scene::Bounds& b) { return (b.max.x - b.min.x) * (b.max.z - b.min.z); };
    const auto floor =
        *std::max_element(boxes.begin(), boxes.end(), [&](const auto& a, const auto& b) { return area(a) < area(b); });
    const auto volume = [](const engine::scene::Bounds& b) {
        const glm::vec3 e = b.max - b.min;
        return e.x * e.y * e.z;
    };
    const engine::scene::Bounds* box = nullptr;
    for (const engine::scene::Bounds& b : boxes) {
        if (area(b) == area(floor) || std::abs(b.min.y - floor.max.y) > 0.05f) continue;
        if (!box || volume(b) > volume(*box)) box = &b;
    }
    EXPECT_NE(box, nullptr) << "the demo scene has a box on its floor";
    if (!box) return {};
    const glm::mat4 camera = world->registry.get<engine::scene::WorldTransform>(world->camera).matrix;
    const glm::mat4 view_projection =
        engine::scene::projection_matrix(world->registry.get<engine::scene::Camera>(world->camera),
                                         float(kWidth) / float(kHeight)) *
        engine::scene::view_matrix(camera);
    // The box's side facing the camera, and a floor point a sliver in front of its base's middle.
    const glm::vec3 eye = engine::scene::world_position(camera);
    const glm::vec3 centre = box->center();
    const glm::vec3 to_eye = eye - centre;
    glm::vec3 near = centre;
    near.y = floor.max.y;
    const glm::vec3 half = box->half_extents();
    if (std::abs(to_eye.x) > std::abs(to_eye.z)) {
        near.x += std::copysign(half.x * 1.08f, to_eye.x);
    } else {
        near.z += std::copysign(half.z * 1.08f, to_eye.z);
    }
    // The floor point in view farthest from every other object (on a grid over the floor).
    glm::vec3 far = near;
    float best = -1.0f;
    for (int i = 1; i < 20; ++i) {
        for (int j = 1; j < 20; ++j) {
            const glm::vec3 p(glm::mix(floor.min.x, floor.max.x, i / 20.0f), floor.max.y,
                              glm::mix(floor.min.z, floor.max.z, j / 20.0f));
            const glm::ivec2 px = project(view_projection, p);
            if (px.x < 8 || px.y < 8 || px.x >= int(kWidth) - 8 || px.y >= int(kHeight) - 8) continue;
            float nearest = std::numeric_limits<float>::max();
            for (const engine::scene::Bounds& b : boxes) {
                if (area(b) == area(floor)) continue;
                const glm::vec3 closest = glm::clamp(p, b.min, b.max);
                nearest = std::min(nearest, glm::length(p - closest));
            }
            if (nearest > best) {
                best = nearest;
                far = p;
            }
        }
    }
    EXPECT_GT(best, 2.0f) << "a floor point more than four radii from every object";
    return {project(view_projection, near), project(view_projection, far)};
}

RenderRun render(render::RenderingPath path, bool occlusion, bool half_resolution = true) {
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.path = path;
    if (occlusion) {
        settings.settings.set("ssao.enabled", 1.0);
        settings.settings.set("ssao.intensity", 2.0); // the ambient is a small part of a lit floor: make it plain
        settings.settings.set("ssao.half_resolution", half_resolution ? 1.0 : 0.0);
    }
    return render_scene("demo", settings);
}

int channel(const engine::assets::RgbaImage& image, glm::ivec2 p, int c) {
    return image.pixels[(std::size_t(p.y) * image.width + std::size_t(p.x)) * 4 + std::size_t(c)];
}

TEST(AmbientOcclusion, DarkensTheFloorAtABoxsBaseAndNotFarAway) {
    const FloorPoints points = floor_points();
    for (const auto& [path, half] :
         {std::pair{render::RenderingPath::Deferred, true}, std::pair{render::RenderingPath::Forward, true},
          std::pair{render::RenderingPath::Deferred, false}}) {
        SCOPED_TRACE(std::string(path == render::RenderingPath::Deferred ? "deferred" : "forward") +
                     (half ? ", half" : ", full"));
        const RenderRun plain = render(path, false);
        const RenderRun occluded = render(path, true, half);
        ASSERT_EQ(plain.validation_errors, 0u);
        ASSERT_EQ(occluded.validation_errors, 0u);
        EXPECT_TRUE(occluded.plan.settings.get_bool("ssao.enabled"));
        EXPECT_FALSE(plain.plan.settings.get_bool("ssao.enabled")) << "off unless asked for";
        int darker = 0;
        for (int c = 0; c < 3; ++c) {
            darker = std::max(darker,
                              channel(plain.image, points.near_base, c) - channel(occluded.image, points.near_base, c));
            EXPECT_LE(std::abs(channel(plain.image, points.far_away, c) - channel(occluded.image, points.far_away, c)),
                      1)
                << "far from every object, channel " << c;
        }
        EXPECT_GE(darker, 3) << "in front of the box's base, at pixel " << points.near_base.x << ", "
                             << points.near_base.y;
        // Nothing is lighter anywhere: occlusion only takes light away.
        std::size_t lighter = 0;
        for (std::size_t i = 0; i < plain.image.pixels.size(); ++i) {
            lighter += occluded.image.pixels[i] > plain.image.pixels[i] + 1 ? 1 : 0;
        }
        EXPECT_EQ(lighter, 0u);
        engine::assets::write_png(
            engine::testing::output_path(std::string("ssao-") +
                                         (path == render::RenderingPath::Deferred ? "deferred" : "forward") + ".png"),
            occluded.image);
    }
}

} // namespace
} // namespace engine::testing
