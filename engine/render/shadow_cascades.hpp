#pragma once
// Cascaded shadow maps for a directional light, as Unity's built-in pipeline fits them with "Stable
// Fit": the camera's view up to the shadow distance is cut into 1, 2 or 4 slices (Unity's split
// ratios); each slice gets an orthographic depth view looking along the light that holds the
// slice's bounding sphere. The sphere's size depends only on the slice's distances and the
// camera's field of view, not on where the camera looks, and its centre is snapped to whole
// shadow-map texels in the light's space, so a moving or turning camera does not make the shadows
// shimmer. Toward the light each view reaches to the casters' bounds, so casters outside the
// camera's view (between the slice and the light) still cast.
//
// Plain data in, depth views out: the planner turns them into views of the frame (their shadow
// casters culled against each view's volume), and tests check the geometry without a device.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/render/depth_view.hpp"
#include "engine/render/render_data.hpp"
#include "engine/scene/bounds.hpp"

namespace engine::render {

struct CascadeSettings {
    float shadow_distance = 150.0f;  // Unity's default: shadows reach this far from the camera
    int cascades = 4;                // 1, 2 or 4
    std::uint32_t resolution = 2048; // each cascade's map, square
    // How much farther toward the light than the casters' bounds every view reaches (world units).
    float extra_reach = 0.0f;
    // The band at a cascade's far end blended into the next one (fraction of the cascade's depth
    // range): the next cascade's casters are culled to a slice reaching back over it.
    float blend = 0.1f;
};

// Unity's split ratios: where each cascade ends, as a fraction of the shadow distance. Two cascades
// end at 1/3 and 1; four at 0.067, 0.2, 0.467 and 1. Throws engine::Error for another count.
std::span<const float> cascade_split_ratios(int cascades);

struct ShadowCascade {
    DepthViewRequest view;   // orthographic, looking along the light; size = resolution, layer = index
    float split_near = 0.0f; // the slice of the camera's view it covers: view depths split_near..split_far
    float split_far = 0.0f;
    glm::vec3 sphere_centre{0.0f}; // the slice's bounding sphere (world), texel-snapped
    float sphere_radius = 0.0f;
    float texel_size = 0.0f; // world units per shadow-map texel
};
// view.cull_planes hold every caster whose shadow can fall on the camera view's depths
// cull_near..split_far (cull_near reaches back over the previous cascade's blend band): the
// slice's light-space box, open toward the light, and the one of the slice's near and far planes
// that the light travels out of.

// The cascades of one directional light travelling along `light_direction` (need not be unit
// length; zero is an error), for the camera `camera` (perspective: orthographic cameras draw
// forward without cascades in Unity and are an error here). `casters` bounds every shadow caster
// (empty: the views reach just past the spheres). `map` is stored in each view (the light's
// depth map; cascade i draws into layer i). Throws engine::Error for bad settings.
std::vector<ShadowCascade> directional_cascades(const ViewInfo& camera, glm::vec3 light_direction,
                                                const CascadeSettings& settings, const scene::Bounds& casters,
                                                std::uint32_t map = 0);

} // namespace engine::render
