#pragma once

// Component type ids without RTTI: each component type gets the next number from one counter the
// first time it is used. Ids are small and dense, so the registry indexes a plain vector with them.
// The numbers depend on the order types are first used, which is fine: they only key storages and
// never decide an iteration order.

#include <cstdint>
#include <type_traits>

namespace engine::ecs::detail {

std::uint32_t next_component_type_id() noexcept;

template <class T>
[[nodiscard]] std::uint32_t component_type_id() noexcept {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "ids are for unqualified component types");
    static const std::uint32_t id = next_component_type_id();
    return id;
}

} // namespace engine::ecs::detail
