#include "engine/render/debug_view.hpp"

#include <array>
#include <utility>

namespace engine::render {

namespace {
constexpr std::array<std::pair<DebugView, std::string_view>, 18> kDebugViewNames = {{
    {DebugView::Shaded, "shaded"},
    {DebugView::Albedo, "albedo"},
    {DebugView::Specular, "specular"},
    {DebugView::Smoothness, "smoothness"},
    {DebugView::Normal, "normal"},
    {DebugView::Emission, "emission"},
    {DebugView::Depth, "depth"},
    {DebugView::LightOverdraw, "light-overdraw"},
    {DebugView::ShadowCascades, "shadow-cascades"},
    {DebugView::ProbeWeights, "probe-weights"},
    {DebugView::Rt0Rgb, "rt0"},
    {DebugView::Rt0Alpha, "rt0-alpha"},
    {DebugView::Rt1Rgb, "rt1"},
    {DebugView::Rt1Alpha, "rt1-alpha"},
    {DebugView::Rt2Rgb, "rt2"},
    {DebugView::Rt2Alpha, "rt2-alpha"},
    {DebugView::Rt3Rgb, "rt3"},
    {DebugView::Rt3Alpha, "rt3-alpha"},
}};
} // namespace

DebugView gbuffer_target_view(int target, bool alpha) {
    const int clamped = target < 0 ? 0 : (target > 3 ? 3 : target);
    return static_cast<DebugView>(static_cast<int>(DebugView::Rt0Rgb) + 2 * clamped + (alpha ? 1 : 0));
}

std::string_view debug_view_name(DebugView view) {
    for (const auto& [v, name] : kDebugViewNames) {
        if (v == view) return name;
    }
    return "shaded";
}

glm::vec3 probe_weight_colour(std::uint32_t probe) {
    // Red, green and blue as bits 0, 1 and 2: red, green, blue, yellow, magenta, cyan, white.
    constexpr std::array<std::uint32_t, 7> kColours = {1, 2, 4, 3, 5, 6, 7};
    const std::uint32_t rgb = kColours[probe % kColours.size()];
    return glm::vec3(rgb & 1u ? 1.0f : 0.0f, rgb & 2u ? 1.0f : 0.0f, rgb & 4u ? 1.0f : 0.0f);
}

std::optional<DebugView> parse_debug_view(std::string_view name) {
    for (const auto& [v, n] : kDebugViewNames) {
        if (n == name) return v;
    }
    return std::nullopt;
}

} // namespace engine::render
