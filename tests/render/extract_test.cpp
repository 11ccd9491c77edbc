// Extraction without a device: what extract_scene copies out of the ECS, on both of its paths (the
// dense walk when the storages line up, the view otherwise), against the scene module's own maths.
#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "engine/render/extract.hpp"
#include "engine/scene/bounds.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"

namespace engine::render {
namespace {

struct Expected {
    ecs::Entity entity;
    glm::mat4 world;
    scene::Bounds local;
    std::uint32_t mesh;
    std::uint32_t material;
};

// Rotations, non-uniform and mirroring scales and translations, so every column of the matrix
// matters for the box.
glm::mat4 random_world(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(unit(rng), unit(rng), unit(rng)) * 50.0f);
    m = glm::rotate(m, unit(rng) * 3.0f, glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 0.01f));
    glm::vec3 scale(1.0f + 2.0f * std::abs(unit(rng)), 0.2f + std::abs(unit(rng)), 1.5f);
    if (rng() % 4 == 0) scale.y = -scale.y; // mirrored
    return glm::scale(m, scale);
}

// `renderables` entities with MeshRef, MaterialRef and WorldTransform, plus lights that take world
// transforms too. `interleaved` adds components in a different order per storage, so the dense
// arrays don't line up and extraction must take the view.
std::vector<Expected> make_world(ecs::Registry& registry, int renderables, bool interleaved) {
    std::mt19937 rng(5);
    std::vector<Expected> expected;
    for (int i = 0; i < renderables; ++i) {
        const ecs::Entity e = registry.create();
        Expected x{e,
                   random_world(rng),
                   {glm::vec3(-0.5f, -1.0f, -0.25f), glm::vec3(0.5f, 2.0f, 0.75f)},
                   static_cast<std::uint32_t>(i % 3),
                   static_cast<std::uint32_t>(i % 5)};
        if (i % 7 == 3) x.local = scene::Bounds::empty(); // a mesh without vertices
        expected.push_back(x);
    }
    const auto add_world = [&](const Expected& x) { registry.emplace<scene::WorldTransform>(x.entity, x.world); };
    if (interleaved) {
        for (auto it = expected.rbegin(); it != expected.rend(); ++it) add_world(*it);
    }
    for (const Expected& x : expected) {
        registry.emplace<scene::MeshRef>(x.entity, scene::MeshRef{{x.mesh}, x.local});
        registry.emplace<scene::MaterialRef>(x.entity, scene::MaterialRef{{x.material}});
        if (!interleaved) add_world(x);
    }
    return expected;
}

void expect_extracted(const std::vector<Expected>& expected, const ExtractedScene& scene,
                      const std::vector<ObjectGpu>& objects, bool same_order) {
    const RenderableSoa& r = scene.renderables;
    ASSERT_EQ(r.size(), expected.size());
    ASSERT_EQ(objects.size(), expected.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
        // The view walks the smallest storage back to front; find the entity by its mesh + material.
        const Expected& x = same_order ? expected[i] : expected[expected.size() - 1 - i];
        SCOPED_TRACE(i);
        EXPECT_EQ(r.mesh[i], x.mesh);
        EXPECT_EQ(r.material[i], x.material);
        EXPECT_EQ(objects[i].material, x.material);
        EXPECT_EQ(objects[i].probe[0], kNoObjectProbe);
        EXPECT_EQ(model_matrix(objects[i]), x.world);
        EXPECT_EQ(r.mirrored[i] != 0, glm::determinant(glm::mat3(x.world)) < 0.0f);
        const scene::Bounds box = scene::transform_bounds(x.local, x.world);
        if (x.local.is_empty()) {
            EXPECT_TRUE(r.world_bounds[i].is_empty());
            continue;
        }
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR(r.world_bounds[i].min[axis], box.min[axis], 1e-4f) << axis;
            EXPECT_NEAR(r.world_bounds[i].max[axis], box.max[axis], 1e-4f) << axis;
        }
    }
}

// A world of `renderables` objects and the extraction's outputs, reused frame after frame.
struct Extraction {
    ecs::Registry registry;
    std::vector<Expected> expected;
    ExtractedScene scene;
    std::vector<ObjectGpu> objects;

    explicit Extraction(int renderables, bool interleaved = false)
        : expected(make_world(registry, renderables, interleaved)) {}
    void run() { extract_scene(registry, scene, objects); }
};

// The dense walk (storages line up) and the view (they don't) give the same columns.
TEST(Extract, ObjectsBoxesAndIdsMatchTheSceneOnBothPaths) {
    for (const bool interleaved : {false, true}) {
        SCOPED_TRACE(interleaved ? "view" : "dense arrays");
        Extraction x(300, interleaved);
        x.run();
        expect_extracted(x.expected, x.scene, x.objects, !interleaved);
    }
}

TEST(Extract, AShrinkingSceneLeavesNoStaleEntries) {
    Extraction x(50);
    x.run();
    for (int i = 0; i < 20; ++i) {
        x.registry.destroy(x.expected.back().entity);
        x.expected.pop_back();
    }
    x.run();
    expect_extracted(x.expected, x.scene, x.objects, true);
}

// Extraction remembers whether the storages lined up; a change of order must be noticed.
TEST(Extract, AStorageThatFallsOutOfLineIsNoticedNextFrame) {
    Extraction x(40);
    x.run();
    expect_extracted(x.expected, x.scene, x.objects, true);
    // The first entity's world transform goes to the back of its storage: the dense arrays no
    // longer line up, and the object has moved.
    Expected& moved = x.expected[0];
    moved.world = glm::translate(glm::mat4(1.0f), glm::vec3(7.0f, 8.0f, 9.0f));
    x.registry.remove<scene::WorldTransform>(moved.entity);
    x.registry.emplace<scene::WorldTransform>(moved.entity, moved.world);
    x.run();
    bool found = false;
    for (std::size_t i = 0; i < x.objects.size(); ++i) {
        if (model_matrix(x.objects[i]) == moved.world) {
            found = true;
            EXPECT_EQ(x.scene.renderables.material[i], moved.material);
            EXPECT_EQ(x.scene.renderables.mesh[i], moved.mesh);
        }
    }
    EXPECT_TRUE(found) << "the moved object's new matrix, with its own ids";
}

// Collects what extraction's culling hands over, checking the blocks arrive in order.
struct CollectVisible final : VisibleRenderables {
    std::vector<std::uint32_t> indices;
    const ExtractedScene* scene = nullptr;
    void add(std::span<const std::uint32_t> visible, const BoxColumns& boxes, std::uint32_t first) override {
        EXPECT_LE(visible.size(), kCullBlock);
        for (const std::uint32_t i : visible) {
            // The block's columns are its boxes' doubled centres and extents.
            const scene::Bounds& box = scene->renderables.world_bounds[i];
            EXPECT_EQ(boxes.cx[i - first], box.min.x + box.max.x);
            EXPECT_EQ(boxes.ez[i - first], box.max.z - box.min.z);
            if (!indices.empty()) {
                EXPECT_LT(indices.back(), i);
            }
            indices.push_back(i);
        }
    }
};

// Culling while extracting (block by block) gives cull_aabbs's visible set over the extracted
// boxes, and the same columns as plain extraction, on both paths and with a short last block.
TEST(Extract, CullingWhileExtractingFindsWhatCullAabbsFinds) {
    const glm::mat4 view_projection =
        glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 60.0f) *
        glm::lookAt(glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const Frustum frustum = frustum_from_view_projection(view_projection);
    for (const bool interleaved : {false, true}) {
        SCOPED_TRACE(interleaved ? "view" : "dense arrays");
        Extraction x(300 + 7, interleaved);
        CollectVisible visible;
        visible.scene = &x.scene;
        extract_scene(x.registry, x.scene, x.objects, cull_planes(frustum), visible);
        expect_extracted(x.expected, x.scene, x.objects, !interleaved);
        std::vector<std::uint32_t> expected;
        cull_aabbs(frustum, x.scene.renderables.world_bounds, expected);
        EXPECT_GT(expected.size(), 10u);
        EXPECT_LT(expected.size(), x.expected.size()) << "some culled";
        EXPECT_EQ(visible.indices, expected);
    }
}

// A receiver that asks for every block (as one testing views of its own does) gets each block once,
// in order, with its length, the ones the camera culled entirely too, and the same visible sets.
struct CollectEveryBlock final : VisibleRenderables {
    std::vector<std::uint32_t> indices;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> blocks; // first, length
    std::size_t empty_blocks = 0;
    const ExtractedScene* scene = nullptr;
    void add(std::span<const std::uint32_t>, const BoxColumns&, std::uint32_t) override {
        ADD_FAILURE() << "add_block replaces add";
    }
    bool every_block() const override { return true; }
    void add_block(std::span<const std::uint32_t> visible, const BoxColumns& boxes, std::uint32_t first,
                   std::uint32_t length) override {
        blocks.emplace_back(first, length);
        empty_blocks += visible.empty() ? 1 : 0;
        for (std::uint32_t j = 0; j < length; ++j) {
            const scene::Bounds& box = scene->renderables.world_bounds[first + j];
            if (box.is_empty()) continue;
            EXPECT_EQ(boxes.cy[j], box.min.y + box.max.y);
            EXPECT_EQ(boxes.ex[j], box.max.x - box.min.x);
        }
        for (const std::uint32_t i : visible) {
            EXPECT_GE(i, first);
            EXPECT_LT(i, first + length);
            indices.push_back(i);
        }
    }
};

TEST(Extract, EveryBlockReceiversSeeTheBlocksTheCameraCulled) {
    // A narrow view down -Z from z = 10 that sees few of the boxes (spread over +-50).
    const glm::mat4 view_projection =
        glm::perspective(glm::radians(10.0f), 1.0f, 0.1f, 60.0f) *
        glm::lookAt(glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const Frustum frustum = frustum_from_view_projection(view_projection);
    for (const bool interleaved : {false, true}) {
        SCOPED_TRACE(interleaved ? "view" : "dense arrays");
        Extraction x(32 * 9 + 5, interleaved);
        CollectEveryBlock visible;
        visible.scene = &x.scene;
        extract_scene(x.registry, x.scene, x.objects, cull_planes(frustum), visible);
        ASSERT_EQ(visible.blocks.size(), 10u);
        for (std::uint32_t b = 0; b < 10; ++b) {
            EXPECT_EQ(visible.blocks[b].first, b * 32);
            EXPECT_EQ(visible.blocks[b].second, b < 9 ? 32u : 5u);
        }
        EXPECT_GT(visible.empty_blocks, 0u) << "blocks the camera culled entirely are handed over too";
        std::vector<std::uint32_t> expected;
        cull_aabbs(frustum, x.scene.renderables.world_bounds, expected);
        EXPECT_EQ(visible.indices, expected);
    }
}

} // namespace
} // namespace engine::render
