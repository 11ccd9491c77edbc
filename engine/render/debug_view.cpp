#include "engine/render/debug_view.hpp"

#include <array>
#include <utility>

namespace engine::render {

namespace {
constexpr std::array<std::pair<DebugView, std::string_view>, 17> kDebugViewNames = {{
    {DebugView::Shaded, "shaded"},
    {DebugView::Albedo, "albedo"},
    {DebugView::Specular, "specular"},
    {DebugView::Smoothness, "smoothness"},
    {DebugView::Normal, "normal"},
    {DebugView::Emission, "emission"},
    {DebugView::Depth, "depth"},
    {DebugView::LightOverdraw, "light-overdraw"},
    {DebugView::ShadowCascades, "shadow-cascades"},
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

std::optional<DebugView> parse_debug_view(std::string_view name) {
    for (const auto& [v, n] : kDebugViewNames) {
        if (n == name) return v;
    }
    return std::nullopt;
}

} // namespace engine::render
