#include "engine/ecs/registry.hpp"

#include "engine/core/error.hpp"

#include <limits>

namespace engine::ecs {
namespace {

// Every generation of a slot is handed out once; when they run out the slot is retired for good.
constexpr std::uint32_t last_generation = std::numeric_limits<std::uint32_t>::max();

} // namespace

Entity Registry::create() {
    std::uint32_t index = 0;
    if (!free_indices_.empty()) {
        index = free_indices_.back();
        free_indices_.pop_back();
    } else {
        if (slots_.size() >= Entity::null_index)
            throw Error("ecs::Registry::create", "all 2^32-1 entity indices are in use");
        index = static_cast<std::uint32_t>(slots_.size());
        slots_.emplace_back();
    }
    Slot& slot = slots_[index];
    slot.state = SlotState::Alive;
    ++alive_count_;
    return Entity{index, slot.generation};
}

void Registry::free_slot(std::uint32_t index) {
    Slot& slot = slots_[index];
    if (slot.generation == last_generation) {
        slot.state = SlotState::Retired;
    } else {
        ++slot.generation;
        slot.state = SlotState::Free;
        free_indices_.push_back(index);
    }
}

bool Registry::destroy(Entity entity) {
    if (!alive(entity)) return false;
    for (const std::unique_ptr<SparseSet>& components : storages_) {
        if (components) components->remove(entity);
    }
    free_slot(entity.index);
    --alive_count_;
    return true;
}

void Registry::clear() {
    for (const std::unique_ptr<SparseSet>& components : storages_) {
        if (components) components->clear();
    }
    // The free list is rebuilt from the highest index down, so the next create() calls hand out
    // indices 0, 1, 2, ... again (each with a new generation).
    free_indices_.clear();
    for (std::uint32_t index = static_cast<std::uint32_t>(slots_.size()); index-- > 0;) {
        switch (slots_[index].state) {
            case SlotState::Alive:
                free_slot(index);
                break;
            case SlotState::Free:
                free_indices_.push_back(index);
                break;
            case SlotState::Retired:
                break;
        }
    }
    alive_count_ = 0;
}

void Registry::reserve(std::size_t entity_count) { slots_.reserve(entity_count); }

} // namespace engine::ecs
