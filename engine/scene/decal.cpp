#include "engine/scene/decal.hpp"

#include <cmath>

namespace engine::scene {

std::optional<std::string> decal_problem(const Decal& decal) {
    for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(decal.color[c]) || decal.color[c] < 0.0f) {
            return "color must be four finite values of at least 0";
        }
    }
    if (!(decal.opacity >= 0.0f && decal.opacity <= 1.0f)) return "opacity must be within 0..1";
    const glm::vec2 fade = decal.angle_fade;
    if (!(fade.x >= 0.0f && fade.x <= fade.y && fade.y <= 180.0f)) {
        return "angleFade must be [start, end] in degrees with 0 <= start <= end <= 180";
    }
    return std::nullopt;
}

float decal_angle_fade(const Decal& decal, float angle_degrees) noexcept {
    const float start = decal.angle_fade.x, end = decal.angle_fade.y;
    if (angle_degrees <= start || start >= 180.0f) return 1.0f;
    if (angle_degrees >= end) return 0.0f;
    return (end - angle_degrees) / (end - start);
}

} // namespace engine::scene
