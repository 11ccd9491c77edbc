#include "engine/ecs/sparse_set.hpp"

#include "engine/core/assert.hpp"

#include <algorithm>
#include <atomic>

namespace engine::ecs {

std::uint32_t& SparseSet::sparse_slot(std::uint32_t index) noexcept {
    return (*pages_[index / page_size])[index % page_size];
}

std::uint64_t SparseSet::next_order_version() noexcept {
    // Process-wide, so a version names one set's order and no other set's (relaxed: uniqueness is
    // all that is needed, not ordering with other memory).
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

void SparseSet::insert_entity(Entity entity) {
    ENGINE_ASSERT(!entity.is_null(), "inserting the null entity");
    ENGINE_ASSERT(!contains(entity), "entity is already in the set");
    ENGINE_ASSERT(entities_.size() < npos, "sparse set is full");

    const std::size_t page = entity.index / page_size;
    if (page >= pages_.size()) pages_.resize(page + 1);
    if (!pages_[page]) {
        pages_[page] = std::make_unique<Page>();
        pages_[page]->fill(npos);
    }
    entities_.push_back(entity);
    sparse_slot(entity.index) = static_cast<std::uint32_t>(entities_.size() - 1);
    order_version_ = next_order_version();
}

void SparseSet::reserve_entities(std::size_t count) { entities_.reserve(count); }

bool SparseSet::remove(Entity entity) {
    const std::uint32_t position = find(entity);
    if (position == npos) return false;
    // A view walking this set has already visited every position above walk_position_; moving one of
    // those into a lower hole would make the walk visit it twice (and skip the removed slot's owner).
    ENGINE_ASSERT(walk_position_ == not_walking || position >= walk_position_,
                  "removed a component of an entity the view has not visited yet; during iteration only "
                  "the current entity may lose components of the iterated types");

    const std::size_t last = entities_.size() - 1;
    swap_and_pop_payload(position, last);
    const Entity moved = entities_[last];
    entities_[position] = moved;
    sparse_slot(moved.index) = position;
    entities_.pop_back();
    sparse_slot(entity.index) = npos; // after the move: when position == last, moved == entity
    order_version_ = next_order_version();
    return true;
}

void SparseSet::clear() {
    ENGINE_ASSERT(walk_position_ == not_walking, "clearing a set while a view walks it");
    for (const Entity entity : entities_) sparse_slot(entity.index) = npos;
    entities_.clear();
    clear_payload();
    order_version_ = next_order_version();
}

} // namespace engine::ecs
