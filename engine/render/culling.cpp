#include "engine/render/culling.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/core/assert.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace engine::render {
namespace {

constexpr float kQuarterPi = 0.785398163397448309616f;

glm::vec4 matrix_row(const glm::mat4& m, int row) noexcept { return {m[0][row], m[1][row], m[2][row], m[3][row]}; }

glm::vec4 normalise_plane(const glm::vec4& plane) noexcept { return plane / glm::length(glm::vec3(plane)); }

glm::vec3 unit_direction(glm::vec3 direction) noexcept {
    const float length_squared = glm::dot(direction, direction);
    // A zero direction comes from a zero-scaled transform; -Z is a light's local forward.
    if (!(length_squared > 0.0f)) return {0.0f, 0.0f, -1.0f};
    return direction / std::sqrt(length_squared);
}

} // namespace

Frustum frustum_from_view_projection(const glm::mat4& view_projection) noexcept {
    const glm::vec4 r0 = matrix_row(view_projection, 0);
    const glm::vec4 r1 = matrix_row(view_projection, 1);
    const glm::vec4 r2 = matrix_row(view_projection, 2);
    const glm::vec4 r3 = matrix_row(view_projection, 3);
    Frustum frustum{};
    frustum.planes[Frustum::kLeft] = normalise_plane(r3 + r0);
    frustum.planes[Frustum::kRight] = normalise_plane(r3 - r0);
    frustum.planes[Frustum::kTop] = normalise_plane(r3 + r1);
    frustum.planes[Frustum::kBottom] = normalise_plane(r3 - r1);
    frustum.planes[Frustum::kNear] = normalise_plane(r2); // Vulkan depth 0..1: z >= 0
    frustum.planes[Frustum::kFar] = normalise_plane(r3 - r2);
    return frustum;
}

CullPlanes cull_planes(const Frustum& frustum) noexcept {
    CullPlanes planes{};
    for (int p = 0; p < Frustum::kPlaneCount; ++p) {
        const glm::vec4& plane = frustum.planes[p];
        planes.nx[p] = plane.x;
        planes.ny[p] = plane.y;
        planes.nz[p] = plane.z;
        planes.ax[p] = std::abs(plane.x);
        planes.ay[p] = std::abs(plane.y);
        planes.az[p] = std::abs(plane.z);
        planes.w2[p] = 2.0f * plane.w;
        const float values[7] = {planes.nx[p], planes.ny[p], planes.nz[p], planes.ax[p],
                                 planes.ay[p], planes.az[p], planes.w2[p]};
        for (int k = 0; k < 7; ++k) std::fill_n(planes.lanes[k][p], CullPlanes::kLanes, values[k]);
    }
    return planes;
}

// Built twice where the compiler can (GCC's function multiversioning): for CPUs with AVX2 the
// loads get the VEX encoding; the loader picks the version once at start-up.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("arch=x86-64-v3", "default")]]
#endif
void to_box_columns(const scene::Bounds* box, std::size_t length, BoxColumns& out) noexcept {
    ENGINE_ASSERT(length >= 1 && length <= kCullBlock, "a block holds 1 to kCullBlock boxes");
    const auto to_columns = [&](std::size_t j, const scene::Bounds& b) {
        out.cx[j] = b.min.x + b.max.x;
        out.cy[j] = b.min.y + b.max.y;
        out.cz[j] = b.min.z + b.max.z;
        out.ex[j] = b.max.x - b.min.x;
        out.ey[j] = b.max.y - b.min.y;
        out.ez[j] = b.max.z - b.min.z;
    };
    if (length < kCullBlock) {
        // Past the end of a short block, a repeat of the last box: computed, never written.
        for (std::size_t j = 0; j < kCullBlock; ++j) to_columns(j, box[std::min(j, length - 1)]);
        return;
    }
#if defined(__SSE2__)
    // Every block but the last, four boxes at a time: each box's 2c and 2e from two loads (the
    // compiler leaves a scalar loop for the 24-byte stride), then into columns by a transpose.
    static_assert(sizeof(scene::Bounds) == 24 && kCullBlock % 4 == 0);
    // One box's (2c, 2e), written out per box so both stay in registers for the transpose.
    const auto doubled = [](const scene::Bounds& box, __m128& c, __m128& e) {
        const __m128 lo = _mm_loadu_ps(&box.min.x);   // min.x min.y min.z max.x
        const __m128 high = _mm_loadu_ps(&box.min.z); // min.z max.x max.y max.z
        const __m128 hi = _mm_shuffle_ps(high, high, _MM_SHUFFLE(3, 3, 2, 1));
        c = _mm_add_ps(lo, hi);
        e = _mm_sub_ps(hi, lo);
    };
    for (std::size_t j = 0; j < kCullBlock; j += 4) {
        __m128 c0, c1, c2, c3, e0, e1, e2, e3;
        doubled(box[j], c0, e0);
        doubled(box[j + 1], c1, e1);
        doubled(box[j + 2], c2, e2);
        doubled(box[j + 3], c3, e3);
        _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
        _MM_TRANSPOSE4_PS(e0, e1, e2, e3);
        _mm_storeu_ps(out.cx + j, c0);
        _mm_storeu_ps(out.cy + j, c1);
        _mm_storeu_ps(out.cz + j, c2);
        _mm_storeu_ps(out.ex + j, e0);
        _mm_storeu_ps(out.ey + j, e1);
        _mm_storeu_ps(out.ez + j, e2);
    }
#else
    for (std::size_t j = 0; j < kCullBlock; ++j) to_columns(j, box[j]);
#endif
}

namespace {

// The plane test of cull_aabbs on a block of columns: inside[j] is -1 for a visible box j, 0 for a
// culled one; returns whether every box is visible. Inlined into both functions below (and
// built with their targets).
[[gnu::always_inline]] inline bool test_box_columns(const CullPlanes& planes, const BoxColumns& boxes,
                                                    std::int32_t* inside) noexcept {
    // The plane tests run across boxes, eight a vector (GCC's vector extension: one AVX register,
    // or two SSE ones), all six planes before the next eight so the result stays in a register.
    using Float8 = float __attribute__((vector_size(32)));
    using Int8 = std::int32_t __attribute__((vector_size(32)));
    static_assert(CullPlanes::kLanes == 8 && kCullBlock % 8 == 0);
    // (Loads through memcpy: the arrays are plain floats. Written to a reference, not returned, so
    // the SSE build passes no 32-byte vector by value.)
    const auto load_to = [](Float8& v, const float* from) { std::memcpy(&v, from, sizeof v); };
    enum { kNx, kNy, kNz, kAx, kAy, kAz, kW2 };
    Int8 all = Int8{} == Int8{}; // lanes stay true while every box so far in that lane is inside
    for (std::size_t j = 0; j < kCullBlock; j += 8) {
        Float8 cx, cy, cz, ex, ey, ez;
        load_to(cx, boxes.cx + j);
        load_to(cy, boxes.cy + j);
        load_to(cz, boxes.cz + j);
        load_to(ex, boxes.ex + j);
        load_to(ey, boxes.ey + j);
        load_to(ez, boxes.ez + j);
        Int8 in = Int8{} == Int8{}; // all lanes true (-1)
        for (int p = 0; p < Frustum::kPlaneCount; ++p) {
            Float8 nx, ny, nz, ax, ay, az, w2;
            load_to(nx, planes.lanes[kNx][p]);
            load_to(ny, planes.lanes[kNy][p]);
            load_to(nz, planes.lanes[kNz][p]);
            load_to(ax, planes.lanes[kAx][p]);
            load_to(ay, planes.lanes[kAy][p]);
            load_to(az, planes.lanes[kAz][p]);
            load_to(w2, planes.lanes[kW2][p]);
            const Float8 distance = nx * cx + ny * cy + nz * cz + ax * ex + ay * ey + az * ez + w2;
            // An empty box (min = +inf, max = -inf): NaN centre, the comparison fails, culled.
            in &= distance >= Float8{};
        }
        std::memcpy(inside + j, &in, sizeof in);
        all &= in;
    }
    std::int32_t all_inside = -1;
    for (int lane = 0; lane < 8; ++lane) all_inside &= all[lane];
    return all_inside != 0;
}

} // namespace

// For CPUs with AVX2 and FMA the plane tests run eight boxes a lane group.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("arch=x86-64-v3", "default")]]
#endif
std::size_t
cull_box_columns(const CullPlanes& planes, const BoxColumns& boxes, std::size_t length, std::uint32_t first,
                 std::uint32_t* out) noexcept {
    ENGINE_ASSERT(length <= kCullBlock, "a block holds at most kCullBlock boxes");
    std::int32_t inside[kCullBlock];
    // A block wholly inside (the usual case in the middle of a view): its indices in one go.
    if (test_box_columns(planes, boxes, inside)) {
        for (std::size_t j = 0; j < length; ++j) out[j] = first + static_cast<std::uint32_t>(j);
        return length;
    }
    // Otherwise branch-free compaction: every index is written, and the write position advances
    // only for a visible box (visibility is data-dependent and would mispredict a branch).
    std::size_t count = 0;
    for (std::size_t j = 0; j < length; ++j) {
        out[count] = first + static_cast<std::uint32_t>(j);
        count += static_cast<std::size_t>(inside[j] & 1);
    }
    return count;
}

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("arch=x86-64-v3", "default")]]
#endif
std::uint32_t
cull_box_mask(const CullPlanes& planes, const BoxColumns& boxes, std::size_t length) noexcept {
    static_assert(kCullBlock == 32, "one bit a box in a 32-bit mask");
    ENGINE_ASSERT(length <= kCullBlock, "a block holds at most kCullBlock boxes");
    std::int32_t inside[kCullBlock];
    const std::uint32_t boxes_in_block = length == kCullBlock ? ~0u : (1u << length) - 1u;
    if (test_box_columns(planes, boxes, inside)) return boxes_in_block;
    std::uint32_t mask = 0;
    for (std::size_t j = 0; j < kCullBlock; ++j) mask |= static_cast<std::uint32_t>(inside[j] & 1) << j;
    return mask & boxes_in_block;
}

std::size_t cull_block(const CullPlanes& planes, const scene::Bounds* box, std::size_t length, std::uint32_t first,
                       std::uint32_t* out) noexcept {
    if (length == 0) return 0;
    BoxColumns columns;
    to_box_columns(box, length, columns);
    return cull_box_columns(planes, columns, length, first, out);
}

void cull_aabbs(const Frustum& frustum, std::span<const scene::Bounds> boxes,
                std::vector<std::uint32_t>& visible_indices) {
    ENGINE_ASSERT(boxes.size() <= std::numeric_limits<std::uint32_t>::max(), "box indices must fit in 32 bits");
    const CullPlanes planes = cull_planes(frustum);
    const std::size_t n = boxes.size();
    const std::size_t base = visible_indices.size();
    visible_indices.resize(base + n);
    std::uint32_t* out = visible_indices.data() + base;
    std::size_t count = 0;
    for (std::size_t first = 0; first < n; first += kCullBlock) {
        const std::size_t length = std::min(kCullBlock, n - first);
        count += cull_block(planes, boxes.data() + first, length, static_cast<std::uint32_t>(first), out + count);
    }
    visible_indices.resize(base + count);
}

bool sphere_visible(const Frustum& frustum, glm::vec3 centre, float radius) noexcept {
    bool inside = true;
    for (const glm::vec4& plane : frustum.planes) {
        inside &= glm::dot(glm::vec3(plane), centre) + plane.w >= -radius;
    }
    return inside;
}

BoundingSphere cone_bounding_sphere(glm::vec3 apex, glm::vec3 direction, float range,
                                    float half_angle_radians) noexcept {
    if (half_angle_radians <= kQuarterPi) {
        // The centre t along the axis is as far from the apex as from the rim, which lies at
        // range * (cos a, sin a) in (axial, radial) terms: t^2 = (range cos a - t)^2 + (range sin a)^2.
        // The cap beyond the rim is inside too: its points are at angle <= a, so at most t away.
        const float t = range / (2.0f * std::cos(half_angle_radians));
        return {apex + unit_direction(direction) * t, t};
    }
    // Past 45 degrees the sphere above grows beyond range * 0.707 while the cone fills more of the
    // range sphere; the range sphere is simple and always holds the whole cone.
    return {apex, range};
}

bool cone_visible(const Frustum& frustum, glm::vec3 apex, glm::vec3 direction, float range,
                  float half_angle_radians) noexcept {
    const BoundingSphere sphere = cone_bounding_sphere(apex, direction, range, half_angle_radians);
    return sphere_visible(frustum, sphere.centre, sphere.radius);
}

void cull_lights(const Frustum& frustum, const LightSoa& lights, std::vector<std::uint32_t>& visible_indices) {
    const std::size_t n = lights.size();
    ENGINE_ASSERT(n <= std::numeric_limits<std::uint32_t>::max(), "light indices must fit in 32 bits");
    // Lights are few (tens to hundreds), so a plain loop with a switch is enough here.
    for (std::size_t i = 0; i < n; ++i) {
        bool visible = false;
        switch (lights.type[i]) {
            case scene::LightType::Directional:
                visible = true;
                break;
            case scene::LightType::Point:
                visible = lights.range[i] > 0.0f && sphere_visible(frustum, lights.position[i], lights.range[i]);
                break;
            case scene::LightType::Spot:
                visible = lights.range[i] > 0.0f &&
                          cone_visible(frustum, lights.position[i], lights.direction[i], lights.range[i],
                                       glm::radians(lights.spot_angle_degrees[i] * 0.5f));
                break;
        }
        if (visible) visible_indices.push_back(static_cast<std::uint32_t>(i));
    }
}

} // namespace engine::render
