#include "engine/scene/material.hpp"

#include "engine/core/assert.hpp"

namespace engine::scene {

MaterialHandle MaterialTable::add(const Material& material) {
    ENGINE_ASSERT(materials_.size() < MaterialHandle::invalid_id, "material table is full");
    materials_.push_back(material);
    return MaterialHandle{static_cast<std::uint32_t>(materials_.size() - 1)};
}

const Material& MaterialTable::get(MaterialHandle handle) const noexcept {
    ENGINE_ASSERT(contains(handle), "material handle is not from this table");
    return materials_[handle.id];
}

Material& MaterialTable::get(MaterialHandle handle) noexcept {
    ENGINE_ASSERT(contains(handle), "material handle is not from this table");
    return materials_[handle.id];
}

} // namespace engine::scene
