#pragma once
// Forward path per-pixel light selection (Unity's Pixel Light Count): the base pass of every
// object uses the main directional light; each further light that reaches the object adds one
// additive pass, up to the pixel light count (main light included). Lights past the limit are
// dropped from per-pixel lighting, chosen by importance: directional lights first (brightest
// first), then by intensity over distance to the object.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/render/frame_plan.hpp"
#include "engine/render/render_data.hpp"

namespace engine::render {

// The brightest directional light among `visible` (index into `lights`), or kNoLight.
std::uint32_t pick_main_light(const LightSoa& lights, std::span<const std::uint32_t> visible);

// Compressed rows: object k (the k-th visible object) has additive lights
// lights[first[k] .. first[k] + count[k]), most important first.
struct ObjectLightLists {
    std::vector<std::uint32_t> first;
    std::vector<std::uint8_t> count;
    std::vector<std::uint32_t> lights;
    // Per visible object: per-pixel lights in total (main light included); the batcher reads it
    // because objects lit by more than one light are not dynamically batched.
    std::vector<std::uint8_t> per_pixel;
    void clear();
};

void select_pixel_lights(const RenderableSoa& renderables, std::span<const std::uint32_t> visible_objects,
                         const LightSoa& lights, std::span<const std::uint32_t> visible_lights,
                         std::uint32_t main_light, int pixel_light_count, ObjectLightLists& out);

// Whether a light's range reaches a world-space box (directional lights reach everything).
bool light_reaches(const LightSoa& lights, std::uint32_t light, const scene::Bounds& box);

} // namespace engine::render
