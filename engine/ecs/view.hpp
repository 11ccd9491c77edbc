#pragma once

// View<Ts...>: every entity that has all of Ts. Get one with registry.view<A, B>().
//
//   registry.view<Position, const Velocity>().each([](Entity e, Position& p, const Velocity& v) {...});
//   for (auto [e, p, v] : registry.view<Position, const Velocity>()) {...}
//
// How it iterates: when a pass starts, the view picks the smallest of its sets (the driving set;
// ties go to the type listed first), walks that set's dense array from the back to the front and
// looks each entity up in the other sets, one sparse lookup per set; entities missing from any of
// them are skipped. A pass costs O(size of the smallest set x number of types).
//
// Rules during a pass (each() and range-for alike):
//  - The current entity may lose any of its components, or be destroyed: the walk goes back to
//    front, so swap-and-pop only ever moves an already-visited entity into the hole.
//  - Adding components to any entity, and creating entities, is allowed. Entities created during
//    the pass are never visited in it (their components land behind the walk). An existing entity
//    that starts matching mid-pass may or may not be visited, depending on where the walk is.
//  - Other entities must not lose components of the iterated types, nor be destroyed; collect
//    their handles and act after the pass. In debug builds each() asserts when such a removal hits
//    an unvisited entity of the driving set (the case that would visit an entity twice).
//  - References handed out are valid until the next add to or removal from their storage; after a
//    structural change, fetch again with registry.get<T>(e).
//  - The order is deterministic: it depends only on the sequence of registry operations.
//  - A const component type (view<const A, B>) hands out const A&; views of only const types can be
//    taken from a const Registry and iterated from several threads at once.

#include "engine/ecs/component_storage.hpp"
#include "engine/ecs/entity.hpp"
#include "engine/ecs/sparse_set.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

namespace engine::ecs {

template <class... Ts>
class View {
    static_assert(sizeof...(Ts) > 0, "a view needs at least one component type");

public:
    // A const T in the view reads through a const storage.
    template <class T>
    using StorageOf =
        std::conditional_t<std::is_const_v<T>, const ComponentStorage<std::remove_const_t<T>>, ComponentStorage<T>>;
    // What range-for yields: for (auto [entity, a, b] : view).
    using value_type = std::tuple<Entity, Ts&...>;

    class Iterator;

    // A null storage (a type the registry has never stored) makes the view empty.
    explicit View(StorageOf<Ts>*... storages) noexcept : storages_{storages...}, sets_{storages...} {}

    // How many entities the next pass examines: the size of the driving set. An upper bound on visits.
    [[nodiscard]] std::size_t candidate_count() const noexcept {
        const std::size_t driver = driving_set();
        return driver == no_driver ? 0 : sets_[driver]->size();
    }

    // Calls visit(Entity, Ts&...) or visit(Ts&...) for every matching entity.
    template <class F>
    void each(F&& visit) const {
        const std::size_t driver = driving_set();
        if (driver == no_driver) return;
        const SparseSet& set = *sets_[driver];
        // Tracked only when the view may write the driving type: read-only views may run concurrently.
        detail::WalkScope walk(set, is_writable[driver]);
        Positions positions{};
        // `next` counts the positions still ahead of the walk; clamping it to the set's size after each
        // visit keeps the walk in bounds whatever the callback removed.
        for (std::size_t next = set.size(); next > 0; next = std::min(next - 1, set.size())) {
            const std::size_t position = next - 1;
            if (!match(driver, position, positions)) continue;
            walk.visit(position);
            call(visit, set.entities()[position], positions, std::index_sequence_for<Ts...>{});
        }
    }

    [[nodiscard]] Iterator begin() const noexcept {
        const std::size_t driver = driving_set();
        if (driver == no_driver) return end();
        return Iterator(this, driver, sets_[driver]->size());
    }
    [[nodiscard]] Iterator end() const noexcept { return Iterator(); }

private:
    static constexpr std::size_t type_count = sizeof...(Ts);
    static constexpr std::size_t no_driver = type_count;
    static constexpr std::array<bool, type_count> is_writable{!std::is_const_v<Ts>...};
    using Positions = std::array<std::uint32_t, type_count>; // dense position of the entity in each set

    [[nodiscard]] std::size_t driving_set() const noexcept {
        std::size_t smallest = no_driver;
        for (std::size_t i = 0; i < type_count; ++i) {
            if (sets_[i] == nullptr) return no_driver;
            if (smallest == no_driver || sets_[i]->size() < sets_[smallest]->size()) smallest = i;
        }
        return smallest;
    }

    // Whether the entity at `position` of the driving set is in every other set; fills `positions`.
    [[nodiscard]] bool match(std::size_t driver, std::size_t position, Positions& positions) const noexcept {
        const Entity entity = sets_[driver]->entities()[position];
        for (std::size_t i = 0; i < type_count; ++i) {
            positions[i] = i == driver ? static_cast<std::uint32_t>(position) : sets_[i]->find(entity);
            if (positions[i] == SparseSet::npos) return false;
        }
        return true;
    }

    template <class F, std::size_t... I>
    void call(F& visit, Entity entity, const Positions& positions, std::index_sequence<I...>) const {
        if constexpr (std::is_invocable_v<F&, Entity, Ts&...>) {
            visit(entity, std::get<I>(storages_)->components()[positions[I]]...);
        } else {
            static_assert(std::is_invocable_v<F&, Ts&...>, "each() takes f(Entity, Ts&...) or f(Ts&...)");
            visit(std::get<I>(storages_)->components()[positions[I]]...);
        }
    }

    template <std::size_t... I>
    [[nodiscard]] value_type fetch(Entity entity, const Positions& positions, std::index_sequence<I...>) const {
        return value_type(entity, std::get<I>(storages_)->components()[positions[I]]...);
    }

    std::tuple<StorageOf<Ts>*...> storages_;
    std::array<const SparseSet*, type_count> sets_;
};

// Input iterator over a view, same walk and rules as each() (without the debug walk check).
// Dereference it once per step: it yields (Entity, Ts&...) looked up when the iterator arrived.
template <class... Ts>
class View<Ts...>::Iterator {
public:
    using value_type = View::value_type;
    using reference = value_type;
    using difference_type = std::ptrdiff_t;

    Iterator() noexcept = default; // the end of every view

    [[nodiscard]] value_type operator*() const {
        return view_->fetch(entity_, positions_, std::index_sequence_for<Ts...>{});
    }

    Iterator& operator++() noexcept {
        next_ = std::min(next_ - 1, view_->sets_[driver_]->size());
        settle();
        return *this;
    }
    void operator++(int) noexcept { ++*this; }

    // Iterators of one view are equal when they have as many positions left to walk.
    friend bool operator==(const Iterator& a, const Iterator& b) noexcept { return a.next_ == b.next_; }

private:
    friend class View;

    Iterator(const View* view, std::size_t driver, std::size_t next) noexcept
        : view_(view), driver_(driver), next_(next) {
        settle();
    }

    // Moves back to the next matching position, or to the end.
    void settle() noexcept {
        const SparseSet& set = *view_->sets_[driver_];
        for (next_ = std::min(next_, set.size()); next_ > 0; --next_) {
            if (view_->match(driver_, next_ - 1, positions_)) {
                entity_ = set.entities()[next_ - 1];
                return;
            }
        }
    }

    const View* view_ = nullptr;
    std::size_t driver_ = 0;
    std::size_t next_ = 0; // positions still ahead, the current one included; 0 at the end
    Positions positions_{};
    Entity entity_;
};

} // namespace engine::ecs
