#pragma once
// Frustum culling over raw arrays: arrays in, indices of what is visible out. Nothing here allocates
// per object or keeps state between calls, so a view can cull renderables, lights and probes with
// the same few functions, and tests can call them with hand-made data.
//
// Conservative everywhere: a shape reported culled is certainly outside the frustum; a shape reported
// visible may still be just outside it near a frustum corner (the plane tests do not check edges).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/render/render_data.hpp"
#include "engine/scene/bounds.hpp"

namespace engine::render {

// Six planes (xyz = normal, w = distance), normalised and pointing inwards: a point p is inside
// when dot(plane.xyz, p) + plane.w >= 0 for all six.
struct Frustum {
    // Plane order. Top and bottom are the image's: Vulkan's y flip puts clip y = -w at the top.
    static constexpr int kLeft = 0;   // clip x = -w
    static constexpr int kRight = 1;  // clip x = +w
    static constexpr int kTop = 2;    // clip y = -w
    static constexpr int kBottom = 3; // clip y = +w
    static constexpr int kNear = 4;   // clip z = 0
    static constexpr int kFar = 5;    // clip z = w
    static constexpr int kPlaneCount = 6;

    glm::vec4 planes[kPlaneCount];
};

// Gribb-Hartmann extraction for our Vulkan clip space (x, y in [-w, w], z in [0, w]). The near plane
// is row 2 alone (z >= 0), not row 3 + row 2 as for OpenGL's z in [-w, w]. Planes are in the space
// the matrix maps from: world space for a view-projection matrix.
[[nodiscard]] Frustum frustum_from_view_projection(const glm::mat4& view_projection) noexcept;

// Appends to visible_indices the index of every box that is inside or intersects the frustum, in
// increasing order. Boxes must be finite; empty ones (Bounds::empty()) are culled. Runs per
// renderable per frame: one pass, no branches on the result, no allocation once visible_indices
// has the capacity.
void cull_aabbs(const Frustum& frustum, std::span<const scene::Bounds> boxes,
                std::vector<std::uint32_t>& visible_indices);

// The frustum's planes as the box test uses them: normals, their absolute values and twice the
// distance, one array per component (the test runs across boxes in SIMD lanes). Made once per view.
struct CullPlanes {
    float nx[Frustum::kPlaneCount], ny[Frustum::kPlaneCount], nz[Frustum::kPlaneCount];
    float ax[Frustum::kPlaneCount], ay[Frustum::kPlaneCount], az[Frustum::kPlaneCount];
    float w2[Frustum::kPlaneCount];
    // The same seven numbers per plane, each repeated in eight lanes: the block test reads them
    // as vector operands instead of broadcasting 42 numbers for every eight boxes.
    static constexpr int kLanes = 8;
    alignas(32) float lanes[7][Frustum::kPlaneCount][kLanes];
};
[[nodiscard]] CullPlanes cull_planes(const Frustum& frustum) noexcept;

// The boxes cull_block tests at once.
inline constexpr std::size_t kCullBlock = 32;

// A block of boxes as the plane test reads them: doubled centres (min + max) and doubled extents
// (max - min), one array per axis, so the tests run across boxes in SIMD lanes.
struct BoxColumns {
    float cx[kCullBlock], cy[kCullBlock], cz[kCullBlock];
    float ex[kCullBlock], ey[kCullBlock], ez[kCullBlock];
};

// box[0..length) into columns, 1 <= length <= kCullBlock; a short block is padded with its last box.
void to_box_columns(const scene::Bounds* box, std::size_t length, BoxColumns& out) noexcept;

// The plane test of cull_aabbs on a block of columns: writes `first + j` for every visible box j
// < length to `out`, in increasing order, and returns how many. `out` must have room for `length`.
std::size_t cull_box_columns(const CullPlanes& planes, const BoxColumns& boxes, std::size_t length, std::uint32_t first,
                             std::uint32_t* out) noexcept;

// The same test as a mask: bit j set when box j < length is visible (one bit a box: kCullBlock is 32).
// For a receiver that tests one block against several views and wants sets it can combine.
std::uint32_t cull_box_mask(const CullPlanes& planes, const BoxColumns& boxes, std::size_t length) noexcept;

// Both, on at most kCullBlock boxes.
std::size_t cull_block(const CullPlanes& planes, const scene::Bounds* box, std::size_t length, std::uint32_t first,
                       std::uint32_t* out) noexcept;

[[nodiscard]] bool sphere_visible(const Frustum& frustum, glm::vec3 centre, float radius) noexcept;

// A sphere that contains a spot cone: every point within `range` of the apex and within
// `half_angle_radians` of `direction` (the spherical sector a spot light reaches).
struct BoundingSphere {
    glm::vec3 centre;
    float radius;
};
// Half angles up to 45 degrees: the sphere through the apex and the rim of the cone's base (the
// circle at distance `range` from the apex), centred on the axis; it holds the spherical cap beyond
// the rim too. Wider cones: the sphere of radius `range` at the apex. `direction` need not be unit
// length; a zero direction is treated as -Z.
[[nodiscard]] BoundingSphere cone_bounding_sphere(glm::vec3 apex, glm::vec3 direction, float range,
                                                  float half_angle_radians) noexcept;

// Conservative: tests cone_bounding_sphere().
[[nodiscard]] bool cone_visible(const Frustum& frustum, glm::vec3 apex, glm::vec3 direction, float range,
                                float half_angle_radians) noexcept;

// Appends the indices of the lights that can light something in the frustum, in increasing order:
// directional lights always, point lights by their range sphere, spot lights by their cone. Point and
// spot lights with a range <= 0 light nothing and are culled.
void cull_lights(const Frustum& frustum, const LightSoa& lights, std::vector<std::uint32_t>& visible_indices);

} // namespace engine::render
