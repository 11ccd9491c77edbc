#pragma once
// Reflection probes, the two ways the frame uses them:
//  - the deferred reflections pass draws each visible probe's grown box over the pixels inside it,
//    in an order where the probe that should win is drawn last (order_probes_for_deferred), and
//    fades it out over the blend distance outside its box (deferred_probe_weight, mirrored by the
//    shader);
//  - the forward base pass, and the G-buffer pass under "Deferred Reflections: No Support", give
//    each object up to two probes and a blend weight (select_object_probes), as Unity does.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/render/frame_plan.hpp" // kNoProbe
#include "engine/render/render_data.hpp"
#include "engine/scene/bounds.hpp"

namespace engine::render {

// Deferred draw order for the probes in `visible` (indices into `probes`), written to `order`
// (replaced): lower importance first, then larger box volume first, then lower index, so small
// local probes overwrite large ones and a higher importance overrides size. The volume is the
// influence box's, without the blend distance.
void order_probes_for_deferred(const ProbeSoa& probes, std::span<const std::uint32_t> visible,
                               std::vector<std::uint32_t>& order);

// The probe's box grown by its blend distance on every side: what the deferred pass draws (cull
// this box, not the influence box) and what its box projection uses. A negative blend distance
// counts as 0.
[[nodiscard]] scene::Bounds grown_box(const ProbeSoa& probes, std::uint32_t probe);

// Deferred per-pixel strength of a probe at `point`: 1 inside `box` (the influence box, faces
// included), falling linearly to 0 at `blend_distance` outside it:
// saturate(1 - distance_outside_box / blend_distance). With blend_distance <= 0: 1 inside, 0 outside.
[[nodiscard]] float deferred_probe_weight(const scene::Bounds& box, float blend_distance, glm::vec3 point) noexcept;

// The probes one object samples, most important first; probe[i] and weight[i] are valid for
// i < count, the rest hold kNoProbe and 0. Weights of the valid entries sum to 1.
struct ObjectProbes {
    std::uint32_t probe[2];
    float weight[2];
    std::uint8_t count; // 0: no probe covers the object, the caller falls back to the skybox
};

// Unity's per-object rule. Candidates are the probes whose influence box shares volume with the
// object's bounds; they rank by importance (higher first), then by how much of the object the box
// contains (the intersection volume), then by index. The first gets all the weight when it is the
// only candidate or outranks the second by importance (count 1); for equal importance the two blend
// by their intersection volumes, w0 = v0 / (v0 + v1) (count 2).
//
// A flat object (a floor's zero-height bounds) would have zero intersection volume with every box,
// so an axis where the object has no extent counts as a factor of 1 when the object lies within
// the box on that axis, and 0 otherwise: the volume becomes the overlap area (or length).
[[nodiscard]] ObjectProbes select_object_probes(const ProbeSoa& probes, const scene::Bounds& object_bounds);

// The same for many objects: out (replaced) gets one entry per index in `objects`, for
// object_bounds[objects[i]], e.g. the visible indices cull_aabbs() wrote.
void select_object_probes(const ProbeSoa& probes, std::span<const scene::Bounds> object_bounds,
                          std::span<const std::uint32_t> objects, std::vector<ObjectProbes>& out);

} // namespace engine::render
