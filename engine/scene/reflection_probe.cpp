#include "engine/scene/reflection_probe.hpp"

#include <array>
#include <utility>

namespace engine::scene {
namespace {

constexpr std::array<std::pair<ProbeType, const char*>, 2> kTypes = {{
    {ProbeType::Baked, "baked"},
    {ProbeType::Realtime, "realtime"},
}};
constexpr std::array<std::pair<ProbeRefresh, const char*>, 2> kRefreshes = {{
    {ProbeRefresh::OnAwake, "onAwake"},
    {ProbeRefresh::EveryFrame, "everyFrame"},
}};
constexpr std::array<std::pair<ProbeTimeSlicing, const char*>, 3> kSlicings = {{
    {ProbeTimeSlicing::AllFacesAtOnce, "allFacesAtOnce"},
    {ProbeTimeSlicing::IndividualFaces, "individualFaces"},
    {ProbeTimeSlicing::NoTimeSlicing, "noTimeSlicing"},
}};

template <class Enum, std::size_t N>
const char* name_of(const std::array<std::pair<Enum, const char*>, N>& names, Enum value) noexcept {
    for (const auto& [e, name] : names) {
        if (e == value) return name;
    }
    return "?";
}

template <class Enum, std::size_t N>
std::optional<Enum> from_name(const std::array<std::pair<Enum, const char*>, N>& names,
                              std::string_view name) noexcept {
    for (const auto& [e, n] : names) {
        if (name == n) return e;
    }
    return std::nullopt;
}

} // namespace

bool valid_probe_resolution(std::uint32_t resolution) noexcept {
    return resolution >= kMinProbeResolution && resolution <= kMaxProbeResolution &&
           (resolution & (resolution - 1)) == 0;
}

Bounds probe_bounds(const ReflectionProbe& probe, const glm::mat4& world) noexcept {
    const glm::vec3 center = glm::vec3(world[3]) + probe.center_offset;
    const glm::vec3 half = probe.box_size * 0.5f;
    return Bounds{center - half, center + half};
}

const char* probe_type_name(ProbeType type) noexcept { return name_of(kTypes, type); }
std::optional<ProbeType> probe_type_from_name(std::string_view name) noexcept { return from_name(kTypes, name); }
const char* probe_refresh_name(ProbeRefresh refresh) noexcept { return name_of(kRefreshes, refresh); }
std::optional<ProbeRefresh> probe_refresh_from_name(std::string_view name) noexcept {
    return from_name(kRefreshes, name);
}
const char* probe_time_slicing_name(ProbeTimeSlicing slicing) noexcept { return name_of(kSlicings, slicing); }
std::optional<ProbeTimeSlicing> probe_time_slicing_from_name(std::string_view name) noexcept {
    return from_name(kSlicings, name);
}

} // namespace engine::scene
