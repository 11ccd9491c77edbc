#pragma once

// Decal: a picture projected onto the surfaces inside a box, drawn into the deferred path's
// G-buffer after the opaque geometry and before the lighting (the classic deferred decal of
// Unity's built-in path, drawn there by a command buffer). The box is the entity's unit cube
// (-0.5..0.5 on each local axis) under its world transform. It projects along the entity's local
// Y axis: a surface point p inside the box takes the texel at UV = local(p).xz + 0.5, so a decal
// with no rotation lies on the floor, its texture's u along world X and v along world Z. What
// it changes is the surface's albedo, and with a normal map, its normal; lights, shadows and
// reflections then see the decal's surface. A renderer that receives no decals
// (MeshRef::receive_decals false) keeps its own surface. The forward path draws no decals.

#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "engine/scene/handles.hpp"

namespace engine::scene {

struct Decal {
    glm::vec4 color{1.0f};        // linear RGBA; multiplies albedo_texture, alpha is coverage
    TextureHandle albedo_texture; // none: the colour alone
    TextureHandle normal_map;     // tangent space along the box's local X (u) and Z (v); none: normals stay
    float opacity = 1.0f;         // 0..1, multiplies the coverage
    // Fade by the angle (degrees) between a surface's normal and the box's local +Y: full
    // strength up to angle_fade.x, none from angle_fade.y (0 <= x <= y <= 180). The default
    // fades nothing, so the decal also paints surfaces facing away from +Y inside its box.
    glm::vec2 angle_fade{180.0f, 180.0f};
};

// Why a decal's values cannot be used ("opacity must be within 0..1"), or nothing when they can.
[[nodiscard]] std::optional<std::string> decal_problem(const Decal& decal);

// How much of a decal a surface facing `angle_degrees` away from the box's +Y takes (1 full, 0 none).
[[nodiscard]] float decal_angle_fade(const Decal& decal, float angle_degrees) noexcept;

} // namespace engine::scene
