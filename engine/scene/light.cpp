#include "engine/scene/light.hpp"

namespace engine::scene {

const char* shadow_mode_name(ShadowMode mode) noexcept {
    switch (mode) {
        case ShadowMode::None:
            return "none";
        case ShadowMode::Hard:
            return "hard";
        case ShadowMode::Soft:
            return "soft";
    }
    return "none";
}

std::optional<ShadowMode> shadow_mode_from_name(std::string_view name) noexcept {
    for (const ShadowMode mode : {ShadowMode::None, ShadowMode::Hard, ShadowMode::Soft}) {
        if (name == shadow_mode_name(mode)) return mode;
    }
    return std::nullopt;
}

} // namespace engine::scene
