#include "engine/scene/transform_system.hpp"

#include "engine/core/error.hpp"
#include "engine/scene/transform.hpp"
#include "glm_expect.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

#include <string>
#include <vector>

namespace engine::scene {
namespace {

using ecs::Entity;
using ecs::Registry;
using testing::near;

glm::vec3 world_point(const Registry& registry, Entity entity, glm::vec3 local_point) {
    return glm::vec3(registry.get<WorldTransform>(entity).matrix * glm::vec4(local_point, 1.0f));
}

Transform at(glm::vec3 position, Entity parent = Entity::null()) {
    Transform transform;
    transform.position = position;
    transform.parent = parent;
    return transform;
}

TEST(UpdateWorldTransforms, RootsGetTheirLocalMatrix) {
    Registry registry;
    const Entity root = registry.create();
    registry.emplace<Transform>(root, at({1.0f, 2.0f, 3.0f}));

    const TransformUpdateResult result = update_world_transforms(registry);
    EXPECT_EQ(result.updated, 1u);
    EXPECT_EQ(result.orphans, 0u);
    ASSERT_TRUE(registry.has<WorldTransform>(root));
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(root).matrix), {1.0f, 2.0f, 3.0f}));
}

TEST(UpdateWorldTransforms, ChildOfRotatedScaledParent) {
    Registry registry;
    const Entity parent = registry.create();
    Transform parent_transform = at({10.0f, 0.0f, 0.0f});
    parent_transform.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f)); // +X -> -Z
    parent_transform.scale = glm::vec3(2.0f);
    registry.emplace<Transform>(parent, parent_transform);

    const Entity child = registry.create();
    registry.emplace<Transform>(child, at({1.0f, 0.0f, 0.0f}, parent));

    update_world_transforms(registry);
    // The child's origin: parent position + rotate(scale * (1, 0, 0)) = (10, 0, 0) + (0, 0, -2).
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(child).matrix), {10.0f, 0.0f, -2.0f}));
    // A point one unit along the child's own +Y: the parent's scale doubles it, the Y rotation keeps it.
    EXPECT_TRUE(near(world_point(registry, child, {0.0f, 1.0f, 0.0f}), {10.0f, 2.0f, -2.0f}));
    EXPECT_TRUE(near(world_forward(registry.get<WorldTransform>(child).matrix), {-1.0f, 0.0f, 0.0f}));
}

TEST(UpdateWorldTransforms, ChildrenCreatedBeforeTheirParents) {
    Registry registry;
    // A chain great-grandchild -> grandchild -> child -> root, created leaf first, so every child
    // sits in the dense array before its parent.
    const Entity leaf = registry.create();
    const Entity middle = registry.create();
    const Entity upper = registry.create();
    const Entity root = registry.create();
    registry.emplace<Transform>(leaf, at({0.0f, 0.0f, 1.0f}, middle));
    registry.emplace<Transform>(middle, at({0.0f, 1.0f, 0.0f}, upper));
    registry.emplace<Transform>(upper, at({1.0f, 0.0f, 0.0f}, root));
    Transform root_transform = at({100.0f, 0.0f, 0.0f});
    root_transform.scale = glm::vec3(10.0f);
    registry.emplace<Transform>(root, root_transform);

    const TransformUpdateResult result = update_world_transforms(registry);
    EXPECT_EQ(result.updated, 4u);
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(upper).matrix), {110.0f, 0.0f, 0.0f}));
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(middle).matrix), {110.0f, 10.0f, 0.0f}));
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(leaf).matrix), {110.0f, 10.0f, 10.0f}));
}

TEST(UpdateWorldTransforms, ReparentingTakesEffectNextUpdate) {
    Registry registry;
    const Entity a = registry.create();
    const Entity b = registry.create();
    const Entity child = registry.create();
    registry.emplace<Transform>(a, at({1.0f, 0.0f, 0.0f}));
    registry.emplace<Transform>(b, at({0.0f, 5.0f, 0.0f}));
    registry.emplace<Transform>(child, at({0.0f, 0.0f, 1.0f}, a));
    update_world_transforms(registry);
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(child).matrix), {1.0f, 0.0f, 1.0f}));

    registry.get<Transform>(child).parent = b;
    update_world_transforms(registry);
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(child).matrix), {0.0f, 5.0f, 1.0f}));
}

TEST(UpdateWorldTransforms, CycleThrowsNamingTheEntitiesAndWritesNothing) {
    Registry registry;
    const Entity bystander = registry.create();
    registry.emplace<Transform>(bystander, at({1.0f, 1.0f, 1.0f}));
    const Entity a = registry.create();
    const Entity b = registry.create();
    const Entity c = registry.create();
    registry.emplace<Transform>(a, at({}, c));
    registry.emplace<Transform>(b, at({}, a));
    registry.emplace<Transform>(c, at({}, b));

    try {
        update_world_transforms(registry);
        FAIL() << "a parent cycle must throw";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("parent cycle"), std::string::npos) << message;
        for (const Entity entity : {a, b, c}) {
            EXPECT_NE(message.find(ecs::to_string(entity)), std::string::npos) << message;
        }
        EXPECT_EQ(message.find(ecs::to_string(bystander) + " "), std::string::npos) << message;
    }
    EXPECT_EQ(registry.count<WorldTransform>(), 0u) << "no half-written output";
}

TEST(UpdateWorldTransforms, SelfParentIsACycle) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<Transform>(entity, at({}, entity));
    EXPECT_THROW(update_world_transforms(registry), Error);
}

TEST(UpdateWorldTransforms, CycleBelowAValidPrefixIsFound) {
    Registry registry;
    // tail -> a -> b -> a: the walk enters the loop from outside it.
    const Entity tail = registry.create();
    const Entity a = registry.create();
    const Entity b = registry.create();
    registry.emplace<Transform>(tail, at({}, a));
    registry.emplace<Transform>(a, at({}, b));
    registry.emplace<Transform>(b, at({}, a));
    try {
        update_world_transforms(registry);
        FAIL() << "a parent cycle must throw";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(ecs::to_string(a)), std::string::npos) << message;
        EXPECT_EQ(message.find(ecs::to_string(tail)), std::string::npos)
            << "the tail is not part of the loop: " << message;
    }
}

TEST(UpdateWorldTransforms, DestroyedOrTransformlessParentMakesARoot) {
    Registry registry;
    const Entity parent = registry.create();
    registry.emplace<Transform>(parent, at({50.0f, 0.0f, 0.0f}));
    const Entity child = registry.create();
    registry.emplace<Transform>(child, at({1.0f, 0.0f, 0.0f}, parent));
    const Entity no_transform = registry.create();
    const Entity other_child = registry.create();
    registry.emplace<Transform>(other_child, at({0.0f, 2.0f, 0.0f}, no_transform));

    registry.destroy(parent);
    const Entity reuses_index = registry.create(); // same index, new generation: must not be adopted
    registry.emplace<Transform>(reuses_index, at({7.0f, 7.0f, 7.0f}));

    const TransformUpdateResult result = update_world_transforms(registry);
    EXPECT_EQ(result.orphans, 2u);
    EXPECT_EQ(result.updated, 3u);
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(child).matrix), {1.0f, 0.0f, 0.0f}));
    EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(other_child).matrix), {0.0f, 2.0f, 0.0f}));
}

TEST(UpdateWorldTransforms, ResultDoesNotDependOnCreationOrder) {
    // The same hierarchy built in two orders gives bit-identical matrices.
    const auto build = [](bool parents_first) {
        Registry registry;
        const Entity parent = registry.create();
        const Entity child = registry.create();
        Transform parent_transform = at({1.0f, 2.0f, 3.0f});
        parent_transform.rotation = glm::angleAxis(glm::radians(33.0f), glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)));
        parent_transform.scale = {1.5f, 2.0f, 0.5f};
        Transform child_transform = at({0.3f, -4.0f, 2.0f}, parent);
        child_transform.rotation = glm::angleAxis(glm::radians(-71.0f), glm::vec3(0.0f, 0.0f, 1.0f));
        if (parents_first) {
            registry.emplace<Transform>(parent, parent_transform);
            registry.emplace<Transform>(child, child_transform);
        } else {
            registry.emplace<Transform>(child, child_transform);
            registry.emplace<Transform>(parent, parent_transform);
        }
        update_world_transforms(registry);
        return registry.get<WorldTransform>(child).matrix;
    };
    EXPECT_EQ(build(true), build(false));
}

TEST(UpdateWorldTransforms, WideHierarchy) {
    Registry registry;
    const Entity root = registry.create();
    registry.emplace<Transform>(root, at({0.0f, 10.0f, 0.0f}));
    std::vector<Entity> children;
    for (int i = 0; i < 1000; ++i) {
        children.push_back(registry.create());
        const Entity parent = i == 0 ? root : children[static_cast<std::size_t>(i / 2)];
        registry.emplace<Transform>(children.back(), at({1.0f, 0.0f, 0.0f}, parent));
    }
    update_world_transforms(registry);
    // Child i's depth below the root is the number of halvings to reach 0, plus one.
    for (std::size_t i = 0; i < children.size(); ++i) {
        int depth = 1;
        for (std::size_t j = i; j != 0; j /= 2) ++depth;
        EXPECT_TRUE(near(world_position(registry.get<WorldTransform>(children[i]).matrix),
                         {static_cast<float>(depth), 10.0f, 0.0f}))
            << "child " << i;
    }
}

} // namespace
} // namespace engine::scene
