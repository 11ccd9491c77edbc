#pragma once
// A depth-only view of the frame (a shadow cascade, a spot light's map, a point light's cube face),
// as the planner is asked for it (PlanRequest::depth_views, or the shadow plan's own views).
#include <array>
#include <cstdint>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace engine::render {

// A depth-only view planned with the camera's (a shadow cascade, a spot light's map, a cube face):
// it becomes a ViewPlan of kind Depth and one Shadows pass of the opaque and cutout objects in its
// frustum, visible to the camera or not (casters outside the camera's view still cast).
struct DepthViewRequest {
    glm::mat4 view{1.0f};       // world -> view (looks down -Z)
    glm::mat4 projection{1.0f}; // Vulkan clip, depth 0..1 (orthographic or perspective)
    // For the view's depth sort (front to back along its forward axis): the depth buckets span
    // near..far. far_plane must be beyond near_plane.
    float near_plane = 0.1f, far_plane = 100.0f;
    bool orthographic = false;
    std::uint32_t size = 1024; // the square depth map's texels
    std::uint32_t layer = 0;   // its array layer / cube face
    std::uint32_t map = 0;     // which depth map (a light's cascades share one, a layer each)
    // Shadow casters' biases and what the map stores (ViewConstants::depth_params): casters move in
    // along their normals by normal_offset world units (times the distance from the eye when
    // offset_grows_with_distance: a perspective map's texels grow with it); a point light's face
    // stores distance / far_plane instead of depth.
    float normal_offset = 0.0f;
    bool offset_grows_with_distance = false;
    bool stores_distance = false;
    // The volume its casters are culled against instead of its frustum (world planes, inward, in
    // Frustum's order: left, right, top, bottom, near, far). A cascade's: the light-space box of
    // its slice of the camera's view, open toward the light (the backend clamps the depth of
    // casters before the near plane), so casters whose shadow falls outside the slice are not
    // drawn into it although its square map would hold them, and those toward the light are.
    std::optional<std::array<glm::vec4, 6>> cull_planes;
};

} // namespace engine::render
