#pragma once

// Registry: owns the entities and one ComponentStorage per component type.
//
//   Entity e = registry.create();
//   registry.emplace<Position>(e, 1.0f, 2.0f, 3.0f);
//   registry.view<Position, const Velocity>().each([](Position& p, const Velocity& v) { p.x += v.x; });
//   registry.destroy(e);  // removes all of e's components; e is stale from now on
//
// Entities: create() reuses the most recently freed index (LIFO) with its generation bumped, so a
// destroyed entity's handle never aliases a new one. A slot whose generation would wrap is retired
// instead of reused. Storages are created on first use and never move, so views stay valid.
// emplace() on an entity that already has the component replaces it in place (same dense position).
// Stale handles are safe: alive/has are false, try_get is null, remove/destroy return false; get()
// on a missing component is a programmer mistake and asserts. Single-threaded: concurrent reads of
// const views are fine, anything that mutates needs exclusive access.

#include "engine/core/assert.hpp"
#include "engine/ecs/component_storage.hpp"
#include "engine/ecs/entity.hpp"
#include "engine/ecs/sparse_set.hpp"
#include "engine/ecs/type_id.hpp"
#include "engine/ecs/view.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace engine::ecs {

class Registry {
public:
    Registry() = default;
    Registry(Registry&&) noexcept = default;
    Registry& operator=(Registry&&) noexcept = default;
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;
    ~Registry() = default;

    // --- Entities ----------------------------------------------------------------------------------
    [[nodiscard]] Entity create();
    // Removes all of the entity's components and frees its index. False if the handle was not alive.
    bool destroy(Entity entity);
    [[nodiscard]] bool alive(Entity entity) const noexcept {
        return entity.index < slots_.size() && slots_[entity.index].state == SlotState::Alive &&
               slots_[entity.index].generation == entity.generation;
    }
    [[nodiscard]] std::size_t alive_count() const noexcept { return alive_count_; }
    // Destroys every entity (all handles become stale) and empties every storage.
    void clear();
    void reserve(std::size_t entity_count);

    // --- Components --------------------------------------------------------------------------------
    // Adds T to a live entity, or replaces the T it already has. Returns the stored component.
    template <class T, class... Args>
    T& emplace(Entity entity, Args&&... args) {
        ENGINE_ASSERT(alive(entity), "emplace on an entity that is not alive");
        return storage<T>().emplace(entity, std::forward<Args>(args)...);
    }

    // Removes T from the entity. False if it had none (or the handle is stale).
    template <class T>
    bool remove(Entity entity) {
        ComponentStorage<T>* components = find_storage<T>();
        return components != nullptr && components->remove(entity);
    }

    template <class T>
    [[nodiscard]] bool has(Entity entity) const noexcept {
        const ComponentStorage<T>* components = find_storage<T>();
        return components != nullptr && components->contains(entity);
    }

    // The entity's T; it must have one (asserts). Use try_get when it may not.
    template <class T>
    [[nodiscard]] T& get(Entity entity) noexcept {
        ComponentStorage<T>* components = find_storage<T>();
        ENGINE_ASSERT(components != nullptr, "no entity has this component type yet");
        return components->get(entity);
    }
    template <class T>
    [[nodiscard]] const T& get(Entity entity) const noexcept {
        const ComponentStorage<T>* components = find_storage<T>();
        ENGINE_ASSERT(components != nullptr, "no entity has this component type yet");
        return components->get(entity);
    }

    template <class T>
    [[nodiscard]] T* try_get(Entity entity) noexcept {
        ComponentStorage<T>* components = find_storage<T>();
        return components != nullptr ? components->try_get(entity) : nullptr;
    }
    template <class T>
    [[nodiscard]] const T* try_get(Entity entity) const noexcept {
        const ComponentStorage<T>* components = find_storage<T>();
        return components != nullptr ? components->try_get(entity) : nullptr;
    }

    // How many entities have T.
    template <class T>
    [[nodiscard]] std::size_t count() const noexcept {
        const ComponentStorage<T>* components = find_storage<T>();
        return components != nullptr ? components->size() : 0;
    }

    // --- Storages and views ------------------------------------------------------------------------
    // The storage of T, created on first use. Its address never changes.
    template <class T>
    [[nodiscard]] ComponentStorage<T>& storage() {
        const std::uint32_t id = detail::component_type_id<T>();
        if (id >= storages_.size()) storages_.resize(id + 1);
        if (!storages_[id]) storages_[id] = std::make_unique<ComponentStorage<T>>();
        return static_cast<ComponentStorage<T>&>(*storages_[id]);
    }

    // The storage of T, or null if T was never stored. Never creates one.
    template <class T>
    [[nodiscard]] ComponentStorage<T>* find_storage() noexcept {
        const std::uint32_t id = detail::component_type_id<T>();
        return id < storages_.size() ? static_cast<ComponentStorage<T>*>(storages_[id].get()) : nullptr;
    }
    template <class T>
    [[nodiscard]] const ComponentStorage<T>* find_storage() const noexcept {
        const std::uint32_t id = detail::component_type_id<T>();
        return id < storages_.size() ? static_cast<const ComponentStorage<T>*>(storages_[id].get()) : nullptr;
    }

    // Entities with all of Ts; see view.hpp for the iteration rules. Creates missing storages.
    template <class... Ts>
    [[nodiscard]] View<Ts...> view() {
        return View<Ts...>(&storage<std::remove_const_t<Ts>>()...);
    }
    // Read-only view of a const registry: every type must be const (view<const A, const B>()).
    template <class... Ts>
    [[nodiscard]] View<Ts...> view() const noexcept {
        static_assert((std::is_const_v<Ts> && ...), "a const Registry only gives views of const component types");
        return View<Ts...>(find_storage<std::remove_const_t<Ts>>()...);
    }

private:
    enum class SlotState : std::uint8_t {
        Free,    // in free_indices_; `generation` is what the next entity here gets
        Alive,   // holds the entity {index, generation}
        Retired, // every generation was used; never handed out again
    };
    struct Slot {
        std::uint32_t generation = 0;
        SlotState state = SlotState::Free;
    };

    // Bumps the slot's generation and puts its index on the free list (or retires it).
    void free_slot(std::uint32_t index);

    std::vector<Slot> slots_;                 // by entity index
    std::vector<std::uint32_t> free_indices_; // destroyed indices, reused last-in first-out
    std::size_t alive_count_ = 0;
    std::vector<std::unique_ptr<SparseSet>> storages_; // by component type id; null = never used
};

} // namespace engine::ecs
