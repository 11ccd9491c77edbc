#include "engine/ecs/component_storage.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace engine::ecs {
namespace {

struct Health {
    int points = 0;
};

std::vector<Entity> entities_of(const SparseSet& set) { return {set.entities().begin(), set.entities().end()}; }

TEST(ComponentStorage, OrderVersionChangesWithTheEntityArrayOnly) {
    ComponentStorage<Health> a;
    ComponentStorage<Health> b;
    EXPECT_NE(a.order_version(), b.order_version()) << "no two sets share a version";
    const std::uint64_t empty = a.order_version();
    a.emplace(Entity{1, 0}, 10);
    const std::uint64_t one = a.order_version();
    EXPECT_NE(one, empty);
    a.emplace(Entity{1, 0}, 11); // replaced in place: same entities, same order
    a.get(Entity{1, 0}).points = 12;
    EXPECT_EQ(a.order_version(), one);
    a.emplace(Entity{2, 0}, 20);
    const std::uint64_t two = a.order_version();
    EXPECT_NE(two, one);
    EXPECT_FALSE(a.remove(Entity{9, 0}));
    EXPECT_EQ(a.order_version(), two) << "removing what is not there changes nothing";
    EXPECT_TRUE(a.remove(Entity{1, 0}));
    const std::uint64_t removed = a.order_version();
    EXPECT_NE(removed, two);
    a.clear();
    EXPECT_NE(a.order_version(), removed);
    for (const std::uint64_t v : {empty, one, two, removed}) EXPECT_NE(b.order_version(), v);
}

TEST(ComponentStorage, EmplaceAppendsInDenseOrder) {
    ComponentStorage<Health> storage;
    storage.emplace(Entity{7, 0}, 70);
    storage.emplace(Entity{2, 0}, 20);
    storage.emplace(Entity{5, 1}, 51);

    EXPECT_EQ(storage.size(), 3u);
    EXPECT_EQ(entities_of(storage), (std::vector<Entity>{{7, 0}, {2, 0}, {5, 1}}));
    ASSERT_EQ(storage.components().size(), 3u);
    EXPECT_EQ(storage.components()[0].points, 70);
    EXPECT_EQ(storage.components()[1].points, 20);
    EXPECT_EQ(storage.components()[2].points, 51);
    EXPECT_EQ(storage.find(Entity{2, 0}), 1u);
}

TEST(ComponentStorage, RemoveSwapsLastIntoTheHole) {
    ComponentStorage<Health> storage;
    for (std::uint32_t i = 0; i < 4; ++i) storage.emplace(Entity{i, 0}, static_cast<int>(i) * 10);

    EXPECT_TRUE(storage.remove(Entity{1, 0}));

    EXPECT_EQ(entities_of(storage), (std::vector<Entity>{{0, 0}, {3, 0}, {2, 0}}));
    EXPECT_EQ(storage.get(Entity{3, 0}).points, 30);
    EXPECT_EQ(storage.find(Entity{3, 0}), 1u);
    EXPECT_FALSE(storage.contains(Entity{1, 0}));
    EXPECT_FALSE(storage.remove(Entity{1, 0})) << "a second removal finds nothing";
}

TEST(ComponentStorage, RemoveLastAndOnlyElement) {
    ComponentStorage<Health> storage;
    storage.emplace(Entity{9, 0}, 1);
    EXPECT_TRUE(storage.remove(Entity{9, 0}));
    EXPECT_TRUE(storage.empty());
    EXPECT_FALSE(storage.contains(Entity{9, 0}));
    storage.emplace(Entity{9, 0}, 2);
    EXPECT_EQ(storage.get(Entity{9, 0}).points, 2);
}

TEST(ComponentStorage, StaleGenerationIsNotFound) {
    ComponentStorage<Health> storage;
    storage.emplace(Entity{4, 2}, 1);
    EXPECT_TRUE(storage.contains(Entity{4, 2}));
    EXPECT_FALSE(storage.contains(Entity{4, 1}));
    EXPECT_FALSE(storage.contains(Entity{4, 3}));
    EXPECT_EQ(storage.try_get(Entity{4, 1}), nullptr);
    EXPECT_FALSE(storage.remove(Entity{4, 1}));
    EXPECT_EQ(storage.size(), 1u);
}

TEST(ComponentStorage, NullAndFarIndicesAreNotFound) {
    ComponentStorage<Health> storage;
    storage.emplace(Entity{0, 0}, 1);
    EXPECT_FALSE(storage.contains(Entity::null()));
    EXPECT_FALSE(storage.contains(Entity{4'000'000'000u, 0}));
}

TEST(ComponentStorage, SparsePagesAreAllocatedOnDemand) {
    ComponentStorage<Health> storage;
    // Indices on different pages, far apart: only the touched pages exist, lookups stay exact.
    const std::vector<Entity> far{{1'000'000, 0}, {3, 0}, {SparseSet::page_size * 7 + 5, 0}};
    for (const Entity entity : far) storage.emplace(entity, static_cast<int>(entity.index));
    for (const Entity entity : far) EXPECT_EQ(storage.get(entity).points, static_cast<int>(entity.index));
    EXPECT_FALSE(storage.contains(Entity{1'000'001, 0}));
    EXPECT_FALSE(storage.contains(Entity{SparseSet::page_size * 6, 0}));
}

TEST(ComponentStorage, EmplaceOnExistingReplacesInPlace) {
    ComponentStorage<Health> storage;
    storage.emplace(Entity{1, 0}, 1);
    storage.emplace(Entity{2, 0}, 2);
    Health& replaced = storage.emplace(Entity{1, 0}, 100);
    EXPECT_EQ(replaced.points, 100);
    EXPECT_EQ(storage.size(), 2u);
    EXPECT_EQ(storage.find(Entity{1, 0}), 0u) << "replacing keeps the dense position";
}

TEST(ComponentStorage, NonAggregateComponentsUseConstructors) {
    ComponentStorage<std::string> storage;
    storage.emplace(Entity{0, 0}, 3u, 'x');
    EXPECT_EQ(storage.get(Entity{0, 0}), "xxx");
    storage.emplace(Entity{1, 0}, "hello");
    EXPECT_TRUE(storage.remove(Entity{0, 0}));
    EXPECT_EQ(storage.get(Entity{1, 0}), "hello") << "swap-and-pop moved the string intact";
}

TEST(ComponentStorage, ClearEmptiesEverything) {
    ComponentStorage<Health> storage;
    for (std::uint32_t i = 0; i < 10; ++i) storage.emplace(Entity{i, 0}, 1);
    storage.clear();
    EXPECT_TRUE(storage.empty());
    EXPECT_TRUE(storage.components().empty());
    for (std::uint32_t i = 0; i < 10; ++i) EXPECT_FALSE(storage.contains(Entity{i, 0}));
    storage.emplace(Entity{3, 0}, 5);
    EXPECT_EQ(storage.find(Entity{3, 0}), 0u);
}

} // namespace
} // namespace engine::ecs
