#include "engine/render/shadow_cascades.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"

namespace engine::render {
namespace {

constexpr std::array<float, 1> kOneSplit = {1.0f};
constexpr std::array<float, 2> kTwoSplits = {1.0f / 3.0f, 1.0f};
constexpr std::array<float, 4> kFourSplits = {0.067f, 0.2f, 0.467f, 1.0f};

// The smallest sphere centred on the view axis that holds a frustum slice of the view depths n..f,
// whose corners lie sqrt(k) * depth off the axis (k = tan_x^2 + tan_y^2). It depends on n, f and
// the field of view alone, so turning the camera never changes its size. Returns the centre's
// depth and the radius.
std::pair<float, float> slice_sphere(float n, float f, float k) {
    // Equidistant from a near and a far corner: (c - n)^2 + n^2 k = (f - c)^2 + f^2 k.
    const float centre = std::min(f, 0.5f * (f + n) * (1.0f + k));
    const float radius = std::sqrt((f - centre) * (f - centre) + f * f * k);
    return {centre, radius};
}

} // namespace

std::span<const float> cascade_split_ratios(int cascades) {
    switch (cascades) {
        case 1:
            return kOneSplit;
        case 2:
            return kTwoSplits;
        case 4:
            return kFourSplits;
        default:
            throw Error("shadow cascades", std::to_string(cascades) + " cascades: Unity's are 1, 2 or 4");
    }
}

std::vector<ShadowCascade> directional_cascades(const ViewInfo& camera, glm::vec3 light_direction,
                                                const CascadeSettings& settings, const scene::Bounds& casters,
                                                std::uint32_t map) {
    const std::span<const float> ratios = cascade_split_ratios(settings.cascades);
    if (camera.orthographic) {
        throw Error("shadow cascades", "an orthographic camera has no cascades (it draws forward, as in Unity)");
    }
    if (!(glm::length(light_direction) > 0.0f)) throw Error("shadow cascades", "the light has no direction");
    if (settings.resolution < 2 || settings.resolution % 2 != 0) {
        throw Error("shadow cascades", "a cascade map of " + std::to_string(settings.resolution) +
                                           " texels: it must be even and at least 2");
    }
    const float shadow_distance = std::min(settings.shadow_distance, camera.far_plane);
    if (!(shadow_distance > camera.near_plane)) {
        throw Error("shadow cascades", "the shadow distance " + std::to_string(settings.shadow_distance) +
                                           " does not reach past the camera's near plane " +
                                           std::to_string(camera.near_plane));
    }
    // The field of view from the projection: x and y scale by 1 / tan(half angle) (y flipped).
    const float tan_x = 1.0f / std::abs(camera.projection[0][0]);
    const float tan_y = 1.0f / std::abs(camera.projection[1][1]);
    const float k = tan_x * tan_x + tan_y * tan_y;

    // The light's space: a fixed rotation for this light (no translation), so a texel grid in it
    // stays put while the camera moves.
    const glm::vec3 travel = glm::normalize(light_direction);
    const glm::vec3 up = std::abs(travel.y) > 0.99f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::mat4 light_view = glm::lookAt(glm::vec3(0.0f), travel, up);
    // Toward the light is +z there: the casters' highest z bounds how far back a view must reach.
    float casters_top = -std::numeric_limits<float>::max();
    if (!casters.is_empty()) {
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p(corner & 1 ? casters.max.x : casters.min.x, corner & 2 ? casters.max.y : casters.min.y,
                              corner & 4 ? casters.max.z : casters.min.z);
            casters_top = std::max(casters_top, (light_view * glm::vec4(p, 1.0f)).z);
        }
    }

    // The camera's axes, for the slices' corners (a point at view depth d lies within d tan_x and
    // d tan_y of the axis).
    const glm::mat4 camera_to_world = glm::inverse(camera.view);
    const glm::vec3 right(camera_to_world[0]);
    const glm::vec3 camera_up(camera_to_world[1]);
    // A world plane dot(n, p) + w >= 0 from light-space row `row` of light_view: sign * l[row] >= -w.
    const auto light_plane = [&](int row, float sign, float bound) {
        const glm::vec3 axis(light_view[0][row], light_view[1][row], light_view[2][row]);
        return glm::vec4(axis * sign, -sign * bound);
    };

    std::vector<ShadowCascade> cascades;
    float split_near = camera.near_plane;
    float previous_length = 0.0f;
    for (std::size_t i = 0; i < ratios.size(); ++i) {
        const float split_far = std::max(split_near, ratios[i] * shadow_distance);
        const auto [centre_depth, radius] = slice_sphere(split_near, split_far, k);
        const glm::vec3 centre = camera.position + camera.forward * centre_depth;
        const float texel = 2.0f * radius / static_cast<float>(settings.resolution);
        // Snap the centre to whole texels across the light: the map then moves in texel steps.
        glm::vec3 light_centre(light_view * glm::vec4(centre, 1.0f));
        light_centre.x = std::round(light_centre.x / texel) * texel;
        light_centre.y = std::round(light_centre.y / texel) * texel;
        const float top = std::max(light_centre.z + radius, casters_top) + settings.extra_reach;
        const float bottom = light_centre.z - radius;

        ShadowCascade cascade;
        cascade.split_near = split_near;
        cascade.split_far = split_far;
        cascade.sphere_centre = glm::vec3(glm::inverse(light_view) * glm::vec4(light_centre, 1.0f));
        cascade.sphere_radius = radius;
        cascade.texel_size = texel;
        DepthViewRequest& view = cascade.view;
        view.view = light_view;
        // Looking down -z: near and far are distances, -top and -bottom. Vulkan's clip y points down.
        const glm::mat4 flip_y = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f));
        view.projection = flip_y * glm::orthoRH_ZO(light_centre.x - radius, light_centre.x + radius,
                                                   light_centre.y - radius, light_centre.y + radius, -top, -bottom);
        view.near_plane = -top;
        view.far_plane = -bottom;
        view.orthographic = true;
        view.size = settings.resolution;
        view.layer = static_cast<std::uint32_t>(i);
        view.map = map;

        // Culling: the light-space box of the slice's eight corners, from the band before it on.
        const float cull_near = std::max(camera.near_plane, split_near - settings.blend * previous_length);
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (const float d : {cull_near, split_far}) {
            for (const float sx : {-1.0f, 1.0f}) {
                for (const float sy : {-1.0f, 1.0f}) {
                    const glm::vec3 corner =
                        camera.position + camera.forward * d + right * (sx * d * tan_x) + camera_up * (sy * d * tan_y);
                    const glm::vec3 l(light_view * glm::vec4(corner, 1.0f));
                    lo = glm::min(lo, l);
                    hi = glm::max(hi, l);
                }
            }
        }
        // Toward the light nothing is culled (casters there shadow the slice). In the near plane's
        // place, the slice's own near or far plane, whichever the light travels out of: a caster on
        // its outside only moves farther out along the light, so its shadow cannot reach the slice.
        const float eye_depth = glm::dot(camera.forward, camera.position);
        const glm::vec4 slice_plane = glm::dot(camera.forward, travel) <= 0.0f
                                          ? glm::vec4(camera.forward, -eye_depth - cull_near)
                                          : glm::vec4(-camera.forward, eye_depth + split_far);
        view.cull_planes = std::array<glm::vec4, 6>{light_plane(0, 1.0f, lo.x),
                                                    light_plane(0, -1.0f, hi.x),
                                                    light_plane(1, -1.0f, hi.y),
                                                    light_plane(1, 1.0f, lo.y),
                                                    slice_plane,
                                                    light_plane(2, 1.0f, lo.z)};
        cascades.push_back(cascade);
        previous_length = split_far - split_near;
        split_near = split_far;
    }
    return cascades;
}

} // namespace engine::render
