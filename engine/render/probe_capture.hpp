#pragma once
// Reflection probe capture, the CPU's part: the views a cube map is rendered from, the map slots
// the shaders sample, the prefilter's mip for a roughness, and which probe faces to capture this
// frame (ProbeScheduler: baked and on-awake probes once, every-frame ones as their time slicing
// spreads the work).
//
// A capture is a frame plan of its own per face (PlanRequest::capture): the forward path in HDR,
// from the probe's position, with the lights, sky and emission, and without probes (objects in a
// capture reflect the sky: the first bounce). The backend renders it into the face, then
// prefilters the cube into its GGX mip chain.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/render/render_data.hpp"

namespace engine::render {

inline constexpr std::uint32_t kCubeFaces = 6; // +X, -X, +Y, -Y, +Z, -Z (Vulkan's layer order)
inline constexpr std::uint8_t kAllCubeFaces = 0x3F;

// The view of cube face `face` from `position`: 90 degrees, square, right-handed like every other
// view. Its image is the face's texels mirrored left to right (a cube map's faces are seen from
// inside): the backend flips it as it copies it into the face. Throws engine::Error past face 5
// or for near/far planes that do not make a perspective view.
[[nodiscard]] ViewInfo cube_face_view(glm::vec3 position, std::uint32_t face, float near_plane, float far_plane);

// The world direction a cube map sample at texel coordinates (s, t) in 0..1 of `face` reads
// (Vulkan's cube map face selection, inverted): what box projection and the tests check against.
[[nodiscard]] glm::vec3 cube_texel_direction(std::uint32_t face, float s, float t) noexcept;

// The environment maps the shaders sample (shaders/environment.glsl's environment_maps[]): the
// sky's at slot 0, probe p's at slot 1 + p. Probes past the last slot reflect the sky.
inline constexpr std::uint32_t kEnvironmentMaps = 16;
inline constexpr std::uint32_t kSkyMap = 0;
inline constexpr std::uint32_t kNoProbeMap = 0xFFFFFFFFu;
[[nodiscard]] constexpr std::uint32_t probe_map_slot(std::uint32_t probe) noexcept {
    return probe + 1 < kEnvironmentMaps ? probe + 1 : kNoProbeMap;
}

// The prefiltered mip chain: mip m holds GGX for the perceptual roughness whose Unity mip,
// r * (1.7 - 0.7 r) * kProbeMipSteps, is m. Mip 0 is the mirror; a cube keeps at most
// kProbeMipSteps + 1 levels (fewer when its faces are smaller than 64 texels: then the last
// level serves the roughest).
inline constexpr std::uint32_t kProbeMipSteps = 6;
[[nodiscard]] float probe_mip_for_roughness(float perceptual_roughness) noexcept;
[[nodiscard]] float roughness_for_probe_mip(float mip) noexcept; // its inverse on 0..kProbeMipSteps
[[nodiscard]] std::uint32_t probe_mip_levels(std::uint32_t resolution) noexcept;

// What to do for one probe this frame.
struct ProbeUpdate {
    std::uint32_t probe = 0; // ProbeSoa index
    std::uint8_t faces = 0;  // bit f: capture face f
    bool prefilter = false;  // after the faces: convolve the cube into the map the shaders sample
};

class ProbeScheduler {
public:
    // This frame's updates (out is replaced), for the probes as extracted: baked and on-awake
    // probes once (all faces and the prefilter in one frame), every-frame ones by their time
    // slicing (reflection_probe.hpp), and any probe asked for by request_capture whole. A
    // different probe count (another scene, a probe added or removed) starts over. Probes without
    // a map slot get nothing.
    void schedule(const ProbeSoa& probes, std::vector<ProbeUpdate>& out);
    // Capture this probe again, whole, on the next schedule (the panel's "capture now").
    void request_capture(std::uint32_t probe);
    // Whether the probe's map has been prefiltered at least once: until then it reflects the sky.
    [[nodiscard]] bool captured(std::uint32_t probe) const;
    void reset();

private:
    struct State {
        bool captured = false;
        bool requested = false;
        std::uint8_t next_face = 0; // individual faces: the face this frame captures
        bool faces_pending = false; // all faces at once: captured, the prefilter is next
    };
    std::vector<State> states_;
};

} // namespace engine::render
