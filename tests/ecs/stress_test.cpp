#include "engine/ecs/registry.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace engine::ecs {
namespace {

struct Position {
    float x = 0, y = 0, z = 0;
};
struct Velocity {
    float x = 0, y = 0, z = 0;
};

constexpr std::uint32_t entity_count = 100'000;
constexpr bool has_velocity(std::uint32_t i) { return i % 3 != 0; }

TEST(Stress, HundredThousandEntities) {
    Registry registry;
    std::vector<Entity> entities;
    entities.reserve(entity_count);
    for (std::uint32_t i = 0; i < entity_count; ++i) {
        const Entity entity = registry.create();
        entities.push_back(entity);
        registry.emplace<Position>(entity, static_cast<float>(i), 0.0f, 0.0f);
        if (has_velocity(i)) registry.emplace<Velocity>(entity, 1.0f, static_cast<float>(i), 0.0f);
    }
    ASSERT_EQ(registry.alive_count(), entity_count);
    ASSERT_EQ(registry.count<Velocity>(), 66'666u);

    // Destroy every odd-numbered entity: half of them, scattered through the dense arrays.
    for (std::uint32_t i = 1; i < entity_count; i += 2) ASSERT_TRUE(registry.destroy(entities[i]));
    EXPECT_EQ(registry.alive_count(), 50'000u);
    EXPECT_EQ(registry.count<Position>(), 50'000u);
    std::size_t survivors_with_velocity = 0;
    for (std::uint32_t i = 0; i < entity_count; i += 2) {
        if (has_velocity(i)) ++survivors_with_velocity;
    }
    EXPECT_EQ(survivors_with_velocity, 33'333u);
    EXPECT_EQ(registry.count<Velocity>(), survivors_with_velocity);

    std::size_t visits = 0;
    registry.view<Position, const Velocity>().each([&](Entity entity, Position& position, const Velocity& velocity) {
        ++visits;
        EXPECT_EQ(entity.index % 2, 0u);
        EXPECT_TRUE(has_velocity(entity.index));
        EXPECT_EQ(position.x, static_cast<float>(entity.index)) << "the component moved with its entity";
        EXPECT_EQ(velocity.y, static_cast<float>(entity.index));
        position.x += velocity.x;
    });
    EXPECT_EQ(visits, survivors_with_velocity);

    for (std::uint32_t i = 0; i < entity_count; ++i) {
        if (i % 2 == 1) {
            EXPECT_FALSE(registry.alive(entities[i]));
            EXPECT_FALSE(registry.has<Position>(entities[i]));
        } else {
            const float moved = has_velocity(i) ? 1.0f : 0.0f;
            EXPECT_EQ(registry.get<Position>(entities[i]).x, static_cast<float>(i) + moved);
        }
    }

    // Refill: the freed indices come back with a new generation and start empty.
    for (std::uint32_t i = 0; i < 50'000; ++i) {
        const Entity entity = registry.create();
        EXPECT_EQ(entity.generation, 1u);
        EXPECT_FALSE(registry.has<Position>(entity));
    }
    EXPECT_EQ(registry.alive_count(), entity_count);
}

} // namespace
} // namespace engine::ecs
