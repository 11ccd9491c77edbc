#include "engine/render/probe_capture.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "engine/core/error.hpp"

namespace engine::render {
namespace {

struct FaceAxes {
    glm::vec3 forward, up;
};
// Each face's camera: looking along its axis, with the up that makes the rendered image the
// face's texels mirrored left to right (Vulkan's face table: s runs along -forward x up, t down
// along -up).
constexpr FaceAxes kFaceAxes[kCubeFaces] = {
    {{1, 0, 0}, {0, 1, 0}},  {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, -1}},
    {{0, -1, 0}, {0, 0, 1}}, {{0, 0, 1}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}},
};

} // namespace

ViewInfo cube_face_view(glm::vec3 position, std::uint32_t face, float near_plane, float far_plane) {
    if (face >= kCubeFaces) throw Error("probe capture", "cube face " + std::to_string(face) + " (0 to 5)");
    if (!(near_plane > 0.0f) || !(far_plane > near_plane)) {
        throw Error("probe capture", "near plane " + std::to_string(near_plane) + " and far plane " +
                                         std::to_string(far_plane) + " (need 0 < near < far)");
    }
    const FaceAxes& axes = kFaceAxes[face];
    ViewInfo view;
    view.view = glm::lookAtRH(position, position + axes.forward, axes.up);
    view.projection = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, near_plane, far_plane);
    view.projection[1][1] *= -1.0f; // Vulkan: framebuffer y points down, as every view
    view.view_projection = view.projection * view.view;
    view.position = position;
    view.forward = axes.forward;
    view.near_plane = near_plane;
    view.far_plane = far_plane;
    view.orthographic = false;
    return view;
}

glm::vec3 cube_texel_direction(std::uint32_t face, float s, float t) noexcept {
    const float sc = 2.0f * s - 1.0f;
    const float tc = 2.0f * t - 1.0f;
    switch (face) {
        case 0:
            return glm::vec3(1.0f, -tc, -sc);
        case 1:
            return glm::vec3(-1.0f, -tc, sc);
        case 2:
            return glm::vec3(sc, 1.0f, tc);
        case 3:
            return glm::vec3(sc, -1.0f, -tc);
        case 4:
            return glm::vec3(sc, -tc, 1.0f);
        default:
            return glm::vec3(-sc, -tc, -1.0f);
    }
}

float probe_mip_for_roughness(float perceptual_roughness) noexcept {
    const float r = std::clamp(perceptual_roughness, 0.0f, 1.0f);
    return r * (1.7f - 0.7f * r) * static_cast<float>(kProbeMipSteps);
}

float roughness_for_probe_mip(float mip) noexcept {
    // m / steps = 1.7 r - 0.7 r^2, the root in 0..1.
    const float m = std::clamp(mip / static_cast<float>(kProbeMipSteps), 0.0f, 1.0f);
    return (1.7f - std::sqrt(1.7f * 1.7f - 4.0f * 0.7f * m)) / (2.0f * 0.7f);
}

std::uint32_t probe_mip_levels(std::uint32_t resolution) noexcept {
    std::uint32_t levels = 1;
    while (levels <= kProbeMipSteps && (resolution >> levels) >= 1) ++levels;
    return levels;
}

void ProbeScheduler::schedule(const ProbeSoa& probes, std::vector<ProbeUpdate>& out) {
    out.clear();
    if (states_.size() != probes.size()) states_.assign(probes.size(), State{});
    for (std::uint32_t p = 0; p < probes.size(); ++p) {
        if (probe_map_slot(p) == kNoProbeMap) break;
        State& state = states_[p];
        const bool every_frame =
            probes.type[p] == scene::ProbeType::Realtime && probes.refresh[p] == scene::ProbeRefresh::EveryFrame;
        if (state.requested || (!every_frame && !state.captured)) {
            out.push_back({p, kAllCubeFaces, true});
            state = State{.captured = true};
            continue;
        }
        if (!every_frame) continue; // baked and on-awake probes: captured once
        switch (probes.time_slicing[p]) {
            case scene::ProbeTimeSlicing::NoTimeSlicing:
                out.push_back({p, kAllCubeFaces, true});
                state.captured = true;
                break;
            case scene::ProbeTimeSlicing::AllFacesAtOnce:
                if (state.faces_pending) {
                    out.push_back({p, 0, true});
                    state.captured = true;
                } else {
                    out.push_back({p, kAllCubeFaces, false});
                }
                state.faces_pending = !state.faces_pending;
                break;
            case scene::ProbeTimeSlicing::IndividualFaces: {
                const bool last = state.next_face + 1 == kCubeFaces;
                out.push_back({p, static_cast<std::uint8_t>(1u << state.next_face), last});
                state.captured |= last;
                state.next_face = last ? 0 : state.next_face + 1;
                break;
            }
        }
    }
}

void ProbeScheduler::request_capture(std::uint32_t probe) {
    // A probe the scheduler has not seen yet is captured whole on its first schedule anyway.
    if (probe < states_.size()) states_[probe].requested = true;
}

bool ProbeScheduler::captured(std::uint32_t probe) const { return probe < states_.size() && states_[probe].captured; }

void ProbeScheduler::reset() { states_.clear(); }

} // namespace engine::render
