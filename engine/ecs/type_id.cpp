#include "engine/ecs/type_id.hpp"

#include <atomic>

namespace engine::ecs::detail {

// One counter for the whole program (this is the only definition), safe to call from any thread.
std::uint32_t next_component_type_id() noexcept {
    static std::atomic<std::uint32_t> next_id{0};
    return next_id.fetch_add(1, std::memory_order_relaxed);
}

} // namespace engine::ecs::detail
