#pragma once
#include <optional>
#include <string>

// Camera: how an entity's view is projected. The camera looks down its local -Z axis with +Y up
// (right-handed view space, as in glTF); its WorldTransform places it.
//
// Matrices are built for Vulkan clip space:
//  - depth 0..1: near plane -> 0, far plane -> 1 (glm's *_ZO functions; no GLM_FORCE_* define is
//    needed or relied on);
//  - y down: Vulkan's framebuffer y grows downwards, so the projection flips y (proj[1][1] *= -1)
//    and world "up" still lands at the top of the image. The image is then upright, so triangles
//    wound counter-clockwise as seen by the camera (glTF's front faces) stay counter-clockwise on
//    screen: the pipelines' front face is counter-clockwise.

#include <cstdint>

#include <glm/mat4x4.hpp>

namespace engine::scene {

// Which rendering path a camera uses: the quality tier's choice, or a forced one.
enum class RenderingPathOverride : std::uint8_t { UseTier, Forward, Deferred };

struct Camera {
    float fov_y_degrees = 60.0f; // perspective: full vertical field of view
    float near_plane = 0.1f;
    float far_plane = 1000.0f;
    bool orthographic = false;
    float ortho_size = 5.0f; // orthographic: half the vertical extent, world units
    bool hdr = true;         // render to a floating-point target before tone mapping
    RenderingPathOverride path = RenderingPathOverride::UseTier;
};

// Why `camera` cannot be rendered, or nullopt: a field of view outside (0, 180) degrees, a near
// plane that is not positive (perspective) or negative (orthographic), a far plane not beyond it,
// a size that is not positive, anything not finite, or a projection that overflows. Scenes are
// checked with it when they are made (assets::check_scene_asset), so projection_matrix may assert.
[[nodiscard]] std::optional<std::string> camera_problem(const Camera& camera);

// World -> view: the inverse of the camera's world matrix (which must be affine; keep cameras
// unscaled, or the scale shows up in view space).
[[nodiscard]] glm::mat4 view_matrix(const glm::mat4& camera_world) noexcept;

// View -> Vulkan clip space (depth 0..1, y down), perspective or orthographic. aspect = width/height.
[[nodiscard]] glm::mat4 projection_matrix(const Camera& camera, float aspect) noexcept;

} // namespace engine::scene
