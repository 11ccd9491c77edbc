#include "engine/ecs/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace engine::ecs {
namespace {

struct A {
    int value = 0;
};
struct B {
    int value = 0;
};
struct C {
    int value = 0;
};

std::vector<Entity> reversed(std::span<const Entity> entities) { return {entities.rbegin(), entities.rend()}; }

template <class... Ts>
std::vector<Entity> visits_of(const View<Ts...>& view) {
    std::vector<Entity> visited;
    view.each([&](Entity entity, Ts&...) { visited.push_back(entity); });
    return visited;
}

TEST(View, OneTypeVisitsEveryEntityBackToFront) {
    Registry registry;
    for (int i = 0; i < 5; ++i) registry.emplace<A>(registry.create(), i);

    std::vector<int> values;
    registry.view<A>().each([&](A& a) { values.push_back(a.value); });
    EXPECT_EQ(values, (std::vector<int>{4, 3, 2, 1, 0}));
    EXPECT_EQ(visits_of(registry.view<A>()), reversed(registry.storage<A>().entities()));
}

TEST(View, TwoTypesVisitOnlyEntitiesWithBoth) {
    Registry registry;
    std::vector<Entity> with_both;
    for (int i = 0; i < 20; ++i) {
        const Entity entity = registry.create();
        if (i % 2 == 0) registry.emplace<A>(entity, i);
        if (i % 3 == 0) registry.emplace<B>(entity, i * 10);
        if (i % 6 == 0) with_both.push_back(entity);
    }

    std::vector<Entity> visited;
    registry.view<A, B>().each([&](Entity entity, A& a, B& b) {
        EXPECT_EQ(b.value, a.value * 10) << "both components belong to the visited entity";
        visited.push_back(entity);
    });
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, with_both);
}

TEST(View, ThreeTypes) {
    Registry registry;
    std::vector<Entity> with_all;
    for (int i = 0; i < 60; ++i) {
        const Entity entity = registry.create();
        if (i % 2 == 0) registry.emplace<A>(entity, 1);
        if (i % 3 == 0) registry.emplace<B>(entity, 2);
        if (i % 5 == 0) registry.emplace<C>(entity, 3);
        if (i % 30 == 0) with_all.push_back(entity);
    }

    int sum = 0;
    std::vector<Entity> visited;
    registry.view<A, B, C>().each([&](Entity entity, A& a, B& b, C& c) {
        sum += a.value + b.value + c.value;
        visited.push_back(entity);
    });
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, with_all);
    EXPECT_EQ(sum, 6 * static_cast<int>(with_all.size()));
}

TEST(View, IsDrivenByTheSmallestSet) {
    Registry registry;
    std::vector<Entity> entities;
    for (int i = 0; i < 1000; ++i) {
        entities.push_back(registry.create());
        registry.emplace<A>(entities.back(), i);
    }
    // B on ten entities spread over the range, added in an order unlike A's.
    for (int i = 9; i >= 0; --i) registry.emplace<B>(entities[static_cast<std::size_t>(i) * 97], i);
    // C on three of those ten.
    for (const int i : {2, 5, 7}) registry.emplace<C>(entities[static_cast<std::size_t>(i) * 97]);

    // Only the driving set's entities are examined, whatever the order the types are listed in.
    EXPECT_EQ((registry.view<A, B>().candidate_count()), 10u);
    EXPECT_EQ((registry.view<B, A>().candidate_count()), 10u);
    EXPECT_EQ((registry.view<A, B, C>().candidate_count()), 3u);
    EXPECT_EQ(registry.view<A>().candidate_count(), 1000u);

    // The visit order is B's dense order reversed: B drove the walk, not A.
    const std::vector<Entity> b_order = reversed(registry.storage<B>().entities());
    EXPECT_EQ(visits_of(registry.view<A, B>()), b_order);
    EXPECT_EQ(visits_of(registry.view<B, A>()), b_order);
    EXPECT_EQ(visits_of(registry.view<A, B, C>()), reversed(registry.storage<C>().entities()));
}

TEST(View, EqualSizesDriveByTheFirstListedType) {
    Registry registry;
    const Entity first = registry.create();
    const Entity second = registry.create();
    registry.emplace<A>(first);
    registry.emplace<A>(second);
    registry.emplace<B>(second);
    registry.emplace<B>(first);
    EXPECT_EQ(visits_of(registry.view<A, B>()), (std::vector<Entity>{second, first}));
    EXPECT_EQ(visits_of(registry.view<B, A>()), (std::vector<Entity>{first, second}));
}

TEST(View, RangeForMatchesEach) {
    Registry registry;
    for (int i = 0; i < 50; ++i) {
        const Entity entity = registry.create();
        registry.emplace<A>(entity, i);
        if (i % 4 != 0) registry.emplace<B>(entity, -i);
    }

    std::vector<Entity> from_range_for;
    for (auto [entity, a, b] : registry.view<A, B>()) {
        static_assert(std::is_same_v<decltype(a), A&>);
        EXPECT_EQ(a.value, -b.value);
        a.value += 1000; // writes through to the storage
        from_range_for.push_back(entity);
    }
    EXPECT_EQ(from_range_for, visits_of(registry.view<A, B>()));
    EXPECT_EQ(from_range_for.size(), 37u);
    for (const Entity entity : from_range_for) EXPECT_GE(registry.get<A>(entity).value, 1000);
}

TEST(View, ConstTypesGiveConstReferences) {
    Registry registry;
    const Entity entity = registry.create();
    registry.emplace<A>(entity, 2);
    registry.emplace<B>(entity, 3);

    registry.view<A, const B>().each([](A& a, const B& b) { a.value *= b.value; });
    EXPECT_EQ(registry.get<A>(entity).value, 6);

    for (auto [e, a, b] : registry.view<const A, B>()) {
        static_assert(std::is_same_v<decltype(a), const A&>);
        static_assert(std::is_same_v<decltype(b), B&>);
        EXPECT_EQ(e, entity);
    }

    const Registry& read_only = registry;
    int visits = 0;
    read_only.view<const A, const B>().each([&](Entity, const A& a, const B&) {
        EXPECT_EQ(a.value, 6);
        ++visits;
    });
    EXPECT_EQ(visits, 1);
}

TEST(View, TypesNeverStoredGiveEmptyViews) {
    Registry registry;
    registry.emplace<A>(registry.create());

    const Registry& read_only = registry;
    EXPECT_EQ((read_only.view<const A, const C>().candidate_count()), 0u);
    EXPECT_TRUE(visits_of(read_only.view<const A, const C>()).empty());
    EXPECT_TRUE(read_only.view<const C>().begin() == read_only.view<const C>().end());
    EXPECT_TRUE(visits_of(registry.view<A, C>()).empty());
}

TEST(View, RemovingTheCurrentEntitysComponentsIsSafe) {
    Registry registry;
    std::vector<Entity> all;
    for (int i = 0; i < 100; ++i) {
        all.push_back(registry.create());
        registry.emplace<A>(all.back(), i);
        registry.emplace<B>(all.back(), i);
    }

    // Remove the driving type (A, first listed at equal size) from every visited entity, and B from
    // every third: each entity must still be visited exactly once.
    std::vector<Entity> visited;
    registry.view<A, B>().each([&](Entity entity, A& a, B&) {
        visited.push_back(entity);
        if (a.value % 3 == 0) registry.remove<B>(entity);
        registry.remove<A>(entity);
    });
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, all);
    EXPECT_EQ(registry.count<A>(), 0u);
    EXPECT_EQ(registry.count<B>(), 100u - 34u);
}

TEST(View, RemovingTheCurrentEntitysComponentsInRangeFor) {
    Registry registry;
    for (int i = 0; i < 64; ++i) {
        const Entity entity = registry.create();
        registry.emplace<A>(entity, i);
        registry.emplace<B>(entity, i);
    }
    int visits = 0;
    for (auto [entity, a, b] : registry.view<B, A>()) {
        if (b.value % 2 == 0) registry.remove<B>(entity);
        ++visits;
    }
    EXPECT_EQ(visits, 64);
    EXPECT_EQ(registry.count<B>(), 32u);
    for (const Entity entity : registry.storage<B>().entities()) EXPECT_EQ(registry.get<B>(entity).value % 2, 1);
}

TEST(View, DestroyingTheCurrentEntityIsSafe) {
    Registry registry;
    std::vector<Entity> survivors;
    for (int i = 0; i < 100; ++i) {
        const Entity entity = registry.create();
        registry.emplace<A>(entity, i);
        if (i % 2 == 0) registry.emplace<B>(entity, i);
        if (i % 5 != 0) survivors.push_back(entity);
    }

    int visits = 0;
    registry.view<A>().each([&](Entity entity, A& a) {
        ++visits;
        if (a.value % 5 == 0) {
            EXPECT_TRUE(registry.destroy(entity));
        }
    });
    EXPECT_EQ(visits, 100);
    EXPECT_EQ(registry.alive_count(), 80u);
    EXPECT_EQ(registry.count<A>(), 80u);
    EXPECT_EQ(registry.count<B>(), 40u);
    std::vector<Entity> remaining(registry.storage<A>().entities().begin(), registry.storage<A>().entities().end());
    std::sort(remaining.begin(), remaining.end());
    EXPECT_EQ(remaining, survivors);

    // Same through range-for, destroying everything.
    visits = 0;
    for (auto [entity, a] : registry.view<A>()) {
        registry.destroy(entity);
        ++visits;
    }
    EXPECT_EQ(visits, 80);
    EXPECT_EQ(registry.alive_count(), 0u);
}

TEST(View, EntitiesCreatedDuringIterationAreNotVisited) {
    Registry registry;
    for (int i = 0; i < 10; ++i) {
        const Entity entity = registry.create();
        registry.emplace<A>(entity, 1);
        registry.emplace<B>(entity, 1);
    }

    // Each visit spawns more matching entities: enough to reallocate both storages several times.
    int visits = 0;
    registry.view<A, B>().each([&](Entity, A& a, B&) {
        EXPECT_EQ(a.value, 1) << "only the original entities are visited";
        ++visits;
        for (int i = 0; i < 50; ++i) {
            const Entity spawned = registry.create();
            registry.emplace<A>(spawned, 2);
            registry.emplace<B>(spawned, 2);
        }
    });
    EXPECT_EQ(visits, 10);
    EXPECT_EQ(registry.count<A>(), 510u);

    visits = 0;
    for (auto [entity, a, b] : registry.view<A, B>()) {
        static_cast<void>(a);
        static_cast<void>(b);
        registry.emplace<A>(registry.create(), 3);
        ++visits;
    }
    EXPECT_EQ(visits, 510);
}

TEST(View, GainingTheDrivingComponentDuringIterationIsNotVisited) {
    Registry registry;
    std::vector<Entity> entities;
    for (int i = 0; i < 20; ++i) {
        entities.push_back(registry.create());
        registry.emplace<A>(entities.back(), i);
    }
    for (int i = 0; i < 5; ++i) registry.emplace<B>(entities[static_cast<std::size_t>(i)], i);

    // B (5) drives; giving B to the entities that lack it appends them behind the walk.
    std::vector<Entity> visited;
    registry.view<A, B>().each([&](Entity entity, A&, B&) {
        visited.push_back(entity);
        for (const Entity other : entities) {
            if (!registry.has<B>(other)) registry.emplace<B>(other, -1);
        }
    });
    EXPECT_EQ(visited.size(), 5u);
    EXPECT_EQ(registry.count<B>(), 20u);
    for (const Entity entity : visited) EXPECT_GE(registry.get<B>(entity).value, 0);
}

TEST(View, NestedViewsOverTheSameStorage) {
    Registry registry;
    for (int i = 0; i < 10; ++i) registry.emplace<A>(registry.create(), i);
    int pairs = 0;
    registry.view<A>().each(
        [&](A& outer) { registry.view<A>().each([&](A& inner) { pairs += outer.value < inner.value ? 1 : 0; }); });
    EXPECT_EQ(pairs, 45);
}

template <class Op>
std::vector<std::pair<Entity, int>> run_script(Op&& extra) {
    Registry registry;
    std::vector<Entity> entities;
    std::uint32_t state = 12345; // a tiny LCG: the same script every run (high bits: the low ones cycle)
    const auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return state >> 8;
    };
    for (int step = 0; step < 2000; ++step) {
        const std::uint32_t roll = next() % 10;
        if (roll < 4 || entities.empty()) {
            entities.push_back(registry.create());
            registry.emplace<A>(entities.back(), step);
            if (next() % 2 == 0) registry.emplace<B>(entities.back(), step);
        } else {
            const std::size_t pick = next() % entities.size();
            if (roll < 7) {
                registry.destroy(entities[pick]);
                entities.erase(entities.begin() + static_cast<std::ptrdiff_t>(pick));
            } else if (roll < 9) {
                registry.remove<B>(entities[pick]);
            } else {
                registry.emplace<B>(entities[pick], -step);
            }
        }
    }
    extra(registry);
    std::vector<std::pair<Entity, int>> order;
    registry.view<A, B>().each([&](Entity entity, A& a, B&) { order.emplace_back(entity, a.value); });
    return order;
}

TEST(View, OrderIsDeterministic) {
    const auto first = run_script([](Registry&) {});
    // A second registry, with an unrelated component type registered first, so type ids differ.
    const auto second = run_script([](Registry& registry) { registry.emplace<C>(registry.create()); });
    ASSERT_GT(first.size(), 50u);
    EXPECT_EQ(first, second);
}

#if ENGINE_ENABLE_ASSERTS // death tests exist only where asserts are compiled in
TEST(ViewDeathTest, RemovingAnUnvisitedEntityDuringEachAsserts) {
    Registry registry;
    std::vector<Entity> entities;
    for (int i = 0; i < 4; ++i) {
        entities.push_back(registry.create());
        registry.emplace<A>(entities.back(), i);
    }
    // The walk starts at the back (entity 3); entity 0 has not been visited yet.
    EXPECT_DEATH(registry.view<A>().each([&](Entity entity, A&) {
        if (entity == entities[3]) registry.destroy(entities[0]);
    }),
                 "not visited yet");
}
#endif

TEST(View, RemovingAnAlreadyVisitedEntityDoesNotBreakTheWalk) {
    Registry registry;
    std::vector<Entity> entities;
    for (int i = 0; i < 4; ++i) {
        entities.push_back(registry.create());
        registry.emplace<A>(entities.back(), i);
    }
    // Not a documented permission, but it cannot corrupt the walk, so it must not assert.
    int visits = 0;
    registry.view<A>().each([&](Entity entity, A&) {
        ++visits;
        if (entity == entities[0]) registry.remove<A>(entities[3]);
    });
    EXPECT_EQ(visits, 4);
    EXPECT_EQ(registry.count<A>(), 3u);
}

} // namespace
} // namespace engine::ecs
