#pragma once

// Light: a light source placed by the entity's WorldTransform. Directional and spot lights shine
// along the entity's forward axis, -Z (world_forward() in transform.hpp, as in glTF); directional
// lights ignore position, point lights ignore rotation.

#include "engine/scene/transform.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace engine::scene {

enum class LightType : std::uint8_t { Directional, Point, Spot };

enum class ShadowMode : std::uint8_t {
    None,
    Hard, // one shadow-map tap
    Soft, // filtered (PCF)
};

struct Light {
    LightType type = LightType::Point;
    glm::vec3 color{1.0f}; // linear RGB
    float intensity = 1.0f;
    float range = 10.0f;              // point and spot: distance at which the light reaches zero
    float spot_angle_degrees = 30.0f; // spot: the full apex angle of the cone (not the half angle)
    ShadowMode shadows = ShadowMode::None;
    // Unity's per-light shadow settings: how dark a full shadow is (0 none .. 1 black), and the
    // depth and normal biases (in shadow-map texels, scaled by the map's texel size as Unity does)
    // that keep a lit surface from shadowing itself (acne).
    float shadow_strength = 1.0f;
    float shadow_bias = 0.05f;
    float shadow_normal_bias = 0.4f;
};

// The names scene files use for ShadowMode ("none", "hard", "soft").
[[nodiscard]] const char* shadow_mode_name(ShadowMode mode) noexcept;
[[nodiscard]] std::optional<ShadowMode> shadow_mode_from_name(std::string_view name) noexcept;

// The direction light travels, in world space: the entity's -Z axis.
[[nodiscard]] inline glm::vec3 light_direction(const glm::mat4& world) noexcept { return world_forward(world); }

} // namespace engine::scene
