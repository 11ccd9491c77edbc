#pragma once

// Entity: a 64-bit handle, 32-bit slot index + 32-bit generation. The registry bumps a slot's
// generation whenever the entity in it is destroyed, so an old handle never names the entity that
// later reuses the slot: it is simply "not alive" and owns no components.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace engine::ecs {

struct Entity {
    static constexpr std::uint32_t null_index = std::numeric_limits<std::uint32_t>::max();

    std::uint32_t index = null_index;
    std::uint32_t generation = 0;

    // The handle that names no entity; it is also what a default-constructed Entity is.
    [[nodiscard]] static constexpr Entity null() noexcept { return Entity{}; }
    [[nodiscard]] constexpr bool is_null() const noexcept { return index == null_index; }

    friend constexpr bool operator==(Entity, Entity) noexcept = default;
    // Orders by index, then generation: handy for sorted containers, says nothing about age.
    friend constexpr auto operator<=>(Entity, Entity) noexcept = default;
};

// "12v3" (index 12, generation 3) or "null": for error messages and logs.
[[nodiscard]] std::string to_string(Entity entity);

} // namespace engine::ecs

template <>
struct std::hash<engine::ecs::Entity> {
    std::size_t operator()(engine::ecs::Entity entity) const noexcept {
        return std::hash<std::uint64_t>{}((std::uint64_t{entity.generation} << 32) | entity.index);
    }
};
