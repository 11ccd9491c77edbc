#include "engine/ecs/entity.hpp"

#include <gtest/gtest.h>

#include <unordered_set>

namespace engine::ecs {
namespace {

TEST(Entity, DefaultConstructedIsNull) {
    EXPECT_TRUE(Entity{}.is_null());
    EXPECT_EQ(Entity{}, Entity::null());
    EXPECT_FALSE((Entity{0, 0}.is_null()));
}

TEST(Entity, EqualityNeedsIndexAndGeneration) {
    EXPECT_EQ((Entity{3, 1}), (Entity{3, 1}));
    EXPECT_NE((Entity{3, 1}), (Entity{3, 2}));
    EXPECT_NE((Entity{3, 1}), (Entity{4, 1}));
    EXPECT_LT((Entity{3, 9}), (Entity{4, 0}));
    EXPECT_LT((Entity{3, 1}), (Entity{3, 2}));
}

TEST(Entity, HashSeparatesGenerations) {
    std::unordered_set<Entity> set;
    for (std::uint32_t generation = 0; generation < 4; ++generation) {
        for (std::uint32_t index = 0; index < 64; ++index) set.insert(Entity{index, generation});
    }
    EXPECT_EQ(set.size(), 256u);
    EXPECT_TRUE(set.contains(Entity{5, 3}));
    EXPECT_FALSE(set.contains(Entity{5, 4}));
}

TEST(Entity, ToStringNamesIndexAndGeneration) {
    EXPECT_EQ(to_string(Entity{12, 3}), "12v3");
    EXPECT_EQ(to_string(Entity::null()), "null");
}

} // namespace
} // namespace engine::ecs
