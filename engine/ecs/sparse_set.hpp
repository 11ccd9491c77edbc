#pragma once

// SparseSet: which entities are in a set, and where each one sits in a dense array.
//
//   sparse (paged, by entity index)        dense (contiguous, iteration order)
//   page 0: [ -, 2, -, 0, ... ]  ------->  entities: [ 3v0, 7v1, 1v0 ]
//   page 1: [ -, -, 1, ... ]               payload:  [ c0,  c1,  c2  ]  (ComponentStorage<T>)
//
// Insert appends to the back; remove swaps the last element into the hole and pops (O(1), order
// changes only at the hole). Pages of the sparse array are allocated on first use, so a set holding
// a few entities with large indices stays small. ComponentStorage<T> derives from this and keeps
// its payload array in the same order; the registry keeps all storages type-erased as SparseSets.

#include "engine/ecs/entity.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace engine::ecs {

namespace detail {
class WalkScope;
}

class SparseSet {
public:
    // Returned by find() for an entity that is not in the set.
    static constexpr std::uint32_t npos = std::numeric_limits<std::uint32_t>::max();
    static constexpr std::size_t page_size = 4096; // sparse entries per page: 16 KiB

    SparseSet(const SparseSet&) = delete;
    SparseSet& operator=(const SparseSet&) = delete;
    virtual ~SparseSet() = default;

    // Dense position of `entity`, or npos. A stale handle (older generation) is not found.
    [[nodiscard]] std::uint32_t find(Entity entity) const noexcept {
        const std::size_t page = entity.index / page_size;
        if (page >= pages_.size() || !pages_[page]) return npos;
        const std::uint32_t position = (*pages_[page])[entity.index % page_size];
        return position != npos && entities_[position] == entity ? position : npos;
    }
    [[nodiscard]] bool contains(Entity entity) const noexcept { return find(entity) != npos; }

    [[nodiscard]] std::size_t size() const noexcept { return entities_.size(); }
    [[nodiscard]] bool empty() const noexcept { return entities_.empty(); }

    // The dense entity array, in iteration order (views walk it from the back).
    [[nodiscard]] std::span<const Entity> entities() const noexcept { return entities_; }

    // Changes whenever the entity array does (insert, remove, clear) and is never handed out twice
    // in the process, by any set: two reads that give the same number saw the same entities in the
    // same order. Systems cache what they derive from the order (e.g. whether two sets line up).
    [[nodiscard]] std::uint64_t order_version() const noexcept { return order_version_; }

    // Swap-and-pop removal of the entity and its payload. Returns false if it was not in the set.
    bool remove(Entity entity);
    void clear();

protected:
    SparseSet() : order_version_(next_order_version()) {}

    // Appends `entity` (which must not be in the set) to the dense array; the caller appends its
    // payload in the same order.
    void insert_entity(Entity entity);
    void reserve_entities(std::size_t count);

    // Payload hooks: keep the payload array in step with the entity array.
    virtual void swap_and_pop_payload(std::size_t position, std::size_t last) = 0;
    virtual void clear_payload() noexcept = 0;

private:
    friend class detail::WalkScope;
    using Page = std::array<std::uint32_t, page_size>;
    static constexpr std::size_t not_walking = std::numeric_limits<std::size_t>::max();

    std::uint32_t& sparse_slot(std::uint32_t index) noexcept;
    static std::uint64_t next_order_version() noexcept;

    std::vector<std::unique_ptr<Page>> pages_;
    std::vector<Entity> entities_;
    std::uint64_t order_version_;
    // Assert-enabled builds only: the dense position a view is visiting while it walks this set, so remove()
    // can catch a removal that would break the walk (see view.hpp). Present in every build so the
    // class layout does not depend on ENGINE_ENABLE_ASSERTS.
    mutable std::size_t walk_position_ = not_walking;
};

namespace detail {

// Marks a set as being walked back to front by View::each (debug builds; empty otherwise).
// Scopes nest: an inner walk of the same set restores the outer position when it ends.
class WalkScope {
public:
    WalkScope(const SparseSet& set, bool track) noexcept : set_(track ? &set : nullptr) {
#if ENGINE_ENABLE_ASSERTS
        if (set_) saved_position_ = set_->walk_position_;
#endif
    }
    ~WalkScope() {
#if ENGINE_ENABLE_ASSERTS
        if (set_) set_->walk_position_ = saved_position_;
#endif
    }
    WalkScope(const WalkScope&) = delete;
    WalkScope& operator=(const WalkScope&) = delete;

    void visit([[maybe_unused]] std::size_t position) noexcept {
#if ENGINE_ENABLE_ASSERTS
        if (set_) set_->walk_position_ = position;
#endif
    }

private:
    const SparseSet* set_;
    [[maybe_unused]] std::size_t saved_position_ = SparseSet::not_walking;
};

} // namespace detail

} // namespace engine::ecs
