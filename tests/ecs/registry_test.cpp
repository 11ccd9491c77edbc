#include "engine/ecs/registry.hpp"

#include <gtest/gtest.h>

#include <set>

namespace engine::ecs {
namespace {

struct Position {
    float x = 0, y = 0, z = 0;
};
struct Velocity {
    float x = 0, y = 0, z = 0;
};
struct Frozen {}; // a tag: no data

TEST(Registry, CreateHandsOutDistinctLiveEntities) {
    Registry registry;
    std::set<Entity> seen;
    for (int i = 0; i < 100; ++i) {
        const Entity entity = registry.create();
        EXPECT_TRUE(registry.alive(entity));
        EXPECT_TRUE(seen.insert(entity).second);
    }
    EXPECT_EQ(registry.alive_count(), 100u);
    EXPECT_FALSE(registry.alive(Entity::null()));
}

TEST(Registry, DestroyedIndexComesBackWithNewGeneration) {
    Registry registry;
    const Entity first = registry.create();
    const Entity kept = registry.create();
    ASSERT_TRUE(registry.destroy(first));
    EXPECT_FALSE(registry.alive(first));

    const Entity reused = registry.create();
    EXPECT_EQ(reused.index, first.index) << "the freed index is reused";
    EXPECT_EQ(reused.generation, first.generation + 1);
    EXPECT_NE(reused, first);
    EXPECT_TRUE(registry.alive(reused));
    EXPECT_FALSE(registry.alive(first)) << "the stale handle does not alias the new entity";
    EXPECT_TRUE(registry.alive(kept));
}

TEST(Registry, StaleHandleSeesNoneOfTheNewEntitysComponents) {
    Registry registry;
    const Entity old_entity = registry.create();
    registry.emplace<Position>(old_entity, 1.0f, 2.0f, 3.0f);
    registry.destroy(old_entity);

    const Entity new_entity = registry.create();
    ASSERT_EQ(new_entity.index, old_entity.index);
    registry.emplace<Position>(new_entity, 9.0f, 9.0f, 9.0f);

    EXPECT_FALSE(registry.has<Position>(old_entity));
    EXPECT_EQ(registry.try_get<Position>(old_entity), nullptr);
    EXPECT_FALSE(registry.remove<Position>(old_entity));
    EXPECT_FALSE(registry.destroy(old_entity));
    EXPECT_TRUE(registry.alive(new_entity)) << "destroying the stale handle left the new entity alone";
    EXPECT_EQ(registry.get<Position>(new_entity).x, 9.0f);
}

TEST(Registry, FreedIndicesAreReusedLastInFirstOut) {
    Registry registry;
    const Entity a = registry.create();
    const Entity b = registry.create();
    const Entity c = registry.create();
    registry.destroy(a);
    registry.destroy(c);
    EXPECT_EQ(registry.create().index, c.index);
    EXPECT_EQ(registry.create().index, a.index);
    EXPECT_EQ(registry.create().index, 3u) << "then new indices";
    EXPECT_TRUE(registry.alive(b));
}

TEST(Registry, RepeatedRecyclingNeverRepeatsAHandle) {
    Registry registry;
    std::set<Entity> seen;
    for (int i = 0; i < 1000; ++i) {
        const Entity entity = registry.create();
        EXPECT_TRUE(seen.insert(entity).second);
        registry.destroy(entity);
    }
    EXPECT_EQ(registry.alive_count(), 0u);
    for (const Entity entity : seen) EXPECT_FALSE(registry.alive(entity));
}

TEST(Registry, EmplaceGetHasRemove) {
    Registry registry;
    const Entity entity = registry.create();
    EXPECT_FALSE(registry.has<Position>(entity));
    EXPECT_EQ(registry.try_get<Position>(entity), nullptr);

    Position& position = registry.emplace<Position>(entity, 1.0f, 2.0f, 3.0f);
    EXPECT_EQ(position.y, 2.0f);
    EXPECT_TRUE(registry.has<Position>(entity));
    EXPECT_FALSE(registry.has<Velocity>(entity));
    EXPECT_EQ(&registry.get<Position>(entity), &position);
    EXPECT_EQ(registry.try_get<Position>(entity), &position);

    registry.get<Position>(entity).z = 7.0f;
    EXPECT_EQ(registry.get<Position>(entity).z, 7.0f);

    EXPECT_TRUE(registry.remove<Position>(entity));
    EXPECT_FALSE(registry.has<Position>(entity));
    EXPECT_FALSE(registry.remove<Position>(entity));
    EXPECT_FALSE(registry.remove<Velocity>(entity)) << "a type never stored is simply absent";
    EXPECT_TRUE(registry.alive(entity)) << "removing components does not destroy the entity";
}

TEST(Registry, EmplaceOnExistingComponentReplacesIt) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<Position>(entity, 1.0f, 1.0f, 1.0f);
    registry.emplace<Position>(entity, 5.0f, 6.0f, 7.0f);
    EXPECT_EQ(registry.count<Position>(), 1u);
    EXPECT_EQ(registry.get<Position>(entity).x, 5.0f);
    EXPECT_EQ(registry.get<Position>(entity).z, 7.0f);
}

TEST(Registry, TagComponents) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<Frozen>(entity);
    EXPECT_TRUE(registry.has<Frozen>(entity));
    EXPECT_EQ(registry.count<Frozen>(), 1u);
}

TEST(Registry, DestroyRemovesAllComponents) {
    Registry registry;
    const Entity doomed = registry.create();
    const Entity other = registry.create();
    registry.emplace<Position>(doomed);
    registry.emplace<Velocity>(doomed);
    registry.emplace<Frozen>(doomed);
    registry.emplace<Position>(other, 4.0f, 0.0f, 0.0f);

    EXPECT_TRUE(registry.destroy(doomed));
    EXPECT_EQ(registry.count<Position>(), 1u);
    EXPECT_EQ(registry.count<Velocity>(), 0u);
    EXPECT_EQ(registry.count<Frozen>(), 0u);
    EXPECT_EQ(registry.get<Position>(other).x, 4.0f);
    EXPECT_EQ(registry.alive_count(), 1u);
}

TEST(Registry, CountsAndStorageAccess) {
    Registry registry;
    EXPECT_EQ(registry.count<Position>(), 0u);
    EXPECT_EQ(registry.find_storage<Position>(), nullptr) << "count/has do not create storages";

    for (int i = 0; i < 10; ++i) {
        const Entity entity = registry.create();
        registry.emplace<Position>(entity, static_cast<float>(i));
        if (i % 2 == 0) registry.emplace<Velocity>(entity);
    }
    EXPECT_EQ(registry.count<Position>(), 10u);
    EXPECT_EQ(registry.count<Velocity>(), 5u);

    ComponentStorage<Position>& positions = registry.storage<Position>();
    EXPECT_EQ(&positions, registry.find_storage<Position>());
    float sum = 0;
    for (const Position& position : positions.components()) sum += position.x;
    EXPECT_EQ(sum, 45.0f);
}

TEST(Registry, ConstAccess) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<Position>(entity, 3.0f);
    const Registry& read_only = registry;
    EXPECT_EQ(read_only.get<Position>(entity).x, 3.0f);
    EXPECT_NE(read_only.try_get<Position>(entity), nullptr);
    EXPECT_EQ(read_only.try_get<Velocity>(entity), nullptr);
    EXPECT_TRUE(read_only.has<Position>(entity));
}

TEST(Registry, ClearMakesEveryHandleStaleAndRestartsAtIndexZero) {
    Registry registry;
    std::vector<Entity> before;
    for (int i = 0; i < 5; ++i) {
        before.push_back(registry.create());
        registry.emplace<Position>(before.back());
    }
    registry.destroy(before[1]);

    registry.clear();
    EXPECT_EQ(registry.alive_count(), 0u);
    EXPECT_EQ(registry.count<Position>(), 0u);
    for (const Entity entity : before) EXPECT_FALSE(registry.alive(entity));

    for (std::uint32_t i = 0; i < 5; ++i) {
        const Entity entity = registry.create();
        EXPECT_EQ(entity.index, i);
        EXPECT_NE(entity, before[i]);
    }
    EXPECT_EQ(registry.create().index, 5u);
}

TEST(Registry, StoragesSurviveMovingTheRegistry) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<Position>(entity, 2.0f);
    const ComponentStorage<Position>* storage = registry.find_storage<Position>();

    Registry moved = std::move(registry);
    EXPECT_EQ(moved.find_storage<Position>(), storage);
    EXPECT_EQ(moved.get<Position>(entity).x, 2.0f);
}

// Assert checks: compiled only where asserts are enabled (every build but Release).
#if ENGINE_ENABLE_ASSERTS // death tests exist only where asserts are compiled in
TEST(RegistryDeathTest, GetOfMissingComponentAsserts) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<Position>(entity);
    registry.destroy(entity);
    EXPECT_DEATH(static_cast<void>(registry.get<Position>(entity)), "no such component");
}
#endif

#if ENGINE_ENABLE_ASSERTS // death tests exist only where asserts are compiled in
TEST(RegistryDeathTest, EmplaceOnDeadEntityAsserts) {
    Registry registry;
    const Entity entity = registry.create();
    registry.destroy(entity);
    EXPECT_DEATH(registry.emplace<Position>(entity), "not alive");
}
#endif

} // namespace
} // namespace engine::ecs
