#pragma once

// ReflectionProbe: a captured environment used for reflections inside a box around the entity.
// The box is axis-aligned in world space, centred at the entity's world position + center_offset;
// the entity's rotation and scale do not affect it (as in Unity). Where boxes overlap, the higher
// `importance` wins, and equal ones blend. The probe captures its cube map from the entity's
// position: baked probes once, when the scene loads; realtime ones as `refresh` and
// `time_slicing` say (Unity's names and meanings).

#include <cstdint>
#include <optional>
#include <string_view>

#include "engine/scene/bounds.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace engine::scene {

enum class ProbeType : std::uint8_t { Baked, Realtime };
enum class ProbeRefresh : std::uint8_t {
    OnAwake,    // captured once, when the probe first appears
    EveryFrame, // captured again and again, as its time slicing spreads the work
};
enum class ProbeTimeSlicing : std::uint8_t {
    AllFacesAtOnce,  // the six faces in one frame, the prefilter in the next: an update every 2 frames
    IndividualFaces, // one face a frame, the prefilter with the sixth: an update every 6 frames
    NoTimeSlicing,   // faces and prefilter in one frame: an update every frame
};

struct ReflectionProbe {
    glm::vec3 box_size{10.0f};     // full size of the influence box, world units
    glm::vec3 center_offset{0.0f}; // box centre relative to the entity's position, world axes
    int importance = 1;
    float blend_distance = 1.0f; // the box grows by this on every side; the probe fades out linearly over it (deferred)
    bool box_projection = false; // parallax-correct the lookup against the box (rooms, corridors)
    std::uint32_t resolution = 128; // cube face size in texels: a power of two, 16 to 2048
    ProbeType type = ProbeType::Baked;
    ProbeRefresh refresh = ProbeRefresh::OnAwake; // realtime probes only
    ProbeTimeSlicing time_slicing = ProbeTimeSlicing::AllFacesAtOnce;
    float near_plane = 0.3f; // of the capture's cube faces (Unity's defaults)
    float far_plane = 1000.0f;
};

inline constexpr std::uint32_t kMinProbeResolution = 16;
inline constexpr std::uint32_t kMaxProbeResolution = 2048;
[[nodiscard]] bool valid_probe_resolution(std::uint32_t resolution) noexcept;

// The probe's influence box in world space.
[[nodiscard]] Bounds probe_bounds(const ReflectionProbe& probe, const glm::mat4& world) noexcept;

// The names scene files use: "baked" | "realtime"; "onAwake" | "everyFrame"; "allFacesAtOnce" |
// "individualFaces" | "noTimeSlicing".
[[nodiscard]] const char* probe_type_name(ProbeType type) noexcept;
[[nodiscard]] std::optional<ProbeType> probe_type_from_name(std::string_view name) noexcept;
[[nodiscard]] const char* probe_refresh_name(ProbeRefresh refresh) noexcept;
[[nodiscard]] std::optional<ProbeRefresh> probe_refresh_from_name(std::string_view name) noexcept;
[[nodiscard]] const char* probe_time_slicing_name(ProbeTimeSlicing slicing) noexcept;
[[nodiscard]] std::optional<ProbeTimeSlicing> probe_time_slicing_from_name(std::string_view name) noexcept;

} // namespace engine::scene
