#pragma once

// ComponentStorage<T>: a SparseSet plus a dense std::vector<T> kept in the same order, so
// components()[i] belongs to entities()[i]. Data-oriented loops can walk both spans directly.
//
// Any insertion may reallocate the payload array and any removal moves the last component into the
// hole: a T& or span obtained earlier is valid only until the next emplace/remove on this storage.

#include "engine/core/assert.hpp"
#include "engine/ecs/sparse_set.hpp"

#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace engine::ecs {

template <class T>
class ComponentStorage final : public SparseSet {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "components are plain, unqualified types");
    static_assert(std::is_move_constructible_v<T> && std::is_move_assignable_v<T>, "swap-and-pop moves components");

public:
    ComponentStorage() = default;

    // Adds a component, or replaces the existing one in place (its dense position is kept).
    // Aggregates are brace-initialised, so emplace(e, 1.0f, 2.0f) works for a plain struct.
    template <class... Args>
    T& emplace(Entity entity, Args&&... args) {
        if (const std::uint32_t position = find(entity); position != npos) {
            components_[position] = make(std::forward<Args>(args)...);
            return components_[position];
        }
        components_.push_back(make(std::forward<Args>(args)...));
        try {
            insert_entity(entity);
        } catch (...) {
            components_.pop_back();
            throw;
        }
        return components_.back();
    }

    [[nodiscard]] T& get(Entity entity) noexcept {
        const std::uint32_t position = find(entity);
        ENGINE_ASSERT(position != npos, "entity has no such component (or the handle is stale)");
        return components_[position];
    }
    [[nodiscard]] const T& get(Entity entity) const noexcept {
        const std::uint32_t position = find(entity);
        ENGINE_ASSERT(position != npos, "entity has no such component (or the handle is stale)");
        return components_[position];
    }

    [[nodiscard]] T* try_get(Entity entity) noexcept {
        const std::uint32_t position = find(entity);
        return position != npos ? &components_[position] : nullptr;
    }
    [[nodiscard]] const T* try_get(Entity entity) const noexcept {
        const std::uint32_t position = find(entity);
        return position != npos ? &components_[position] : nullptr;
    }

    // The dense payload array, in the same order as entities().
    [[nodiscard]] std::span<T> components() noexcept { return components_; }
    [[nodiscard]] std::span<const T> components() const noexcept { return components_; }

    void reserve(std::size_t count) {
        reserve_entities(count);
        components_.reserve(count);
    }

private:
    template <class... Args>
    static T make(Args&&... args) {
        if constexpr (std::is_aggregate_v<T>) {
            return T{std::forward<Args>(args)...};
        } else {
            return T(std::forward<Args>(args)...);
        }
    }

    void swap_and_pop_payload(std::size_t position, std::size_t last) override {
        if (position != last) components_[position] = std::move(components_[last]);
        components_.pop_back();
    }
    void clear_payload() noexcept override { components_.clear(); }

    std::vector<T> components_;
};

} // namespace engine::ecs
