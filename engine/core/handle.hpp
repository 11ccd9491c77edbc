#pragma once

// Handle<Tag>: a typed 32-bit id into a table (meshes, textures, materials). The tag makes a
// MeshHandle and a TextureHandle different types, so one cannot be passed for the other. Handles
// are plain data: components store them instead of pointers into other storage.

#include <cstdint>
#include <functional>
#include <limits>

namespace engine {

template <class Tag>
struct Handle {
    static constexpr std::uint32_t invalid_id = std::numeric_limits<std::uint32_t>::max();

    std::uint32_t id = invalid_id; // default-constructed handles refer to nothing

    [[nodiscard]] constexpr bool valid() const noexcept { return id != invalid_id; }
    friend constexpr bool operator==(Handle, Handle) noexcept = default;
};

} // namespace engine

template <class Tag>
struct std::hash<engine::Handle<Tag>> {
    std::size_t operator()(engine::Handle<Tag> handle) const noexcept { return std::hash<std::uint32_t>{}(handle.id); }
};
