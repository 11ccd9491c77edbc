#pragma once
// Light volumes for the deferred lights pass: per visible light the mesh that covers what it can
// light (a full-screen triangle, a scaled icosphere or an oriented pyramid), grouped into at most
// five batches the backend draws instanced. The deferred draw count therefore does not grow with
// lights: a stencil batch is two draws (stencil mark, then shade), any other batch one. Lights that
// cast shadows are the exception: each has its own maps to sample, so each is a batch of one.
//
// Order inside a batch does not matter for the image: every light adds into the accumulation
// target (HDR: One, One) or multiplies into it (LDR, exp2-encoded: DstColor, Zero), and both blends
// commute. The fixed order below only keeps plans deterministic, so reports and tests can compare them.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/render/frame_plan.hpp"
#include "engine/render/render_data.hpp"

namespace engine::render {

enum class LightVolumeKind : std::uint8_t {
    FullScreen, // directional lights
    Sphere,     // point lights: kLightSphere, make_icosphere(1.0f, kLightSphereSubdivisions)
    Pyramid,    // spot lights: kLightPyramid, make_spot_pyramid()
};

// The unit icosphere the backend must build kLightSphere from; icosphere_inradius() is measured on
// exactly this mesh, so a different one would leave gaps inside the light's range.
inline constexpr float kLightSphereRadius = 1.0f;
inline constexpr int kLightSphereSubdivisions = 1;

// Spot half angles are clamped to this: tan() grows without bound towards 90 degrees. The part of a
// wider cone the pyramid then misses lies within a degree of the cone's edge, where the spot falloff
// has already reached zero.
inline constexpr float kMaxSpotHalfAngleDegrees = 89.0f;

struct LightVolume {
    std::uint32_t light; // index into the LightSoa given
    LightVolumeKind kind;
    glm::mat4 model;         // unit mesh -> world (identity for FullScreen)
    bool crosses_near_plane; // then no stencil pass: draw back faces (or full screen)
};

struct LightVolumeBatch {
    LightVolumeKind kind;
    bool stencil;        // false for FullScreen and for volumes crossing the near plane
    std::uint32_t first; // range in LightVolumeSet::volumes
    std::uint32_t count;
    bool shadowed = false; // its one light casts shadows (a shadowed light is a batch of its own)
};

// Volumes are stored batch by batch, so each batch is one contiguous instance range.
struct LightVolumeSet {
    std::vector<LightVolume> volumes;
    std::vector<LightVolumeBatch> batches;
    std::vector<std::uint8_t> scratch; // build_light_volumes' own
};

// Replaces `out` (keeping its capacity, so a per-frame set stops allocating once warm). `visible`
// holds indices into `lights` (cull_lights' output), one volume each. Batches come in this order,
// the empty ones left out: FullScreen, Sphere with stencil, Sphere without, Pyramid with stencil,
// Pyramid without; inside a batch the volumes keep the order of `visible`. A light whose
// `light_shadow[light]` is not kNoShadow (per LightSoa light; empty: none) samples a shadow map of its own, so it is
// a batch of its own, after its kind's unshadowed batch. Stencil batches are two draws, others one.
void build_light_volumes(const LightSoa& lights, std::span<const std::uint32_t> visible, const ViewInfo& view,
                         LightVolumeSet& out, std::span<const std::uint32_t> light_shadow = {});

// Distance from the centre to the closest face plane of the unit light sphere mesh (its vertices lie
// on the unit sphere, so its flat faces cut inside it). Measured once, on first use, from the mesh.
[[nodiscard]] float icosphere_inradius();

// Model matrices of the volumes, as build_light_volumes() makes them. The point volume contains the
// sphere of radius `range`; the spot volume contains every point within `range` of `position` and
// within the half angle of `direction` (clamped to kMaxSpotHalfAngleDegrees).
[[nodiscard]] glm::mat4 point_light_volume_model(glm::vec3 position, float range);
[[nodiscard]] glm::mat4 spot_light_volume_model(glm::vec3 position, glm::vec3 direction, float range,
                                                float spot_angle_degrees);

} // namespace engine::render
