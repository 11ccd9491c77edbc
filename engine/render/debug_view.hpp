#pragma once
// Unity's scene view draw modes for the deferred path, as plain data: the frame plan carries the
// one a frame shows (FramePlan::debug_view), and the backend draws it.
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

namespace engine::render {

// What a deferred frame shows (a view setting of the frame plan, like FXAA): the shaded image, or one G-buffer target
// made visible (Unity's scene view draw modes). Forward frames have no G-buffer and always show the shaded image.
enum class DebugView : std::uint8_t {
    Shaded,
    Albedo,        // RT0 rgb: diffuse colour
    Specular,      // RT1 rgb: specular colour
    Smoothness,    // RT1 a, as grey
    Normal,        // RT2 rgb: world normal * 0.5 + 0.5
    Emission,      // RT3 before the lights: emission + ambient (decoded in LDR)
    Depth,         // distance from the camera: near is bright, background black
    LightOverdraw, // how many lights shaded each pixel: black none, blue 1 ... red 8 or more
    // The shaded image tinted by the main light's shadow cascade at each pixel: red, green, blue,
    // yellow for cascades 1..4; untinted beyond the shadow distance or without a shadowed main light.
    ShadowCascades,
    // Which reflection probes shade each pixel, as the deferred reflections pass weighs them: each
    // probe's colour (probe_weight_colour) times its weight over what was drawn before, black for
    // the sky alone. Black everywhere when that pass does not run (forward, "no support").
    ProbeWeights,
    // One G-buffer target as stored, after the lights (the frame debugger's target view): RT0..RT3,
    // colour or alpha as grey. RT3 in LDR holds exp2(-light), so it looks inverted.
    Rt0Rgb,
    Rt0Alpha,
    Rt1Rgb,
    Rt1Alpha,
    Rt2Rgb,
    Rt2Alpha,
    Rt3Rgb,
    Rt3Alpha,
};
// The views V cycles through (Shaded .. ProbeWeights); the RT views follow them.
inline constexpr int kSceneViewCount = 10;
// The target view of RT `target` (0..3), colour or alpha.
DebugView gbuffer_target_view(int target, bool alpha);
// The command-line names: shaded, albedo, specular, smoothness, normal, emission, depth, light-overdraw,
// shadow-cascades, then rt0, rt0-alpha, ... rt3-alpha.
std::string_view debug_view_name(DebugView view);
// The probe-weights view's colour of probe `probe` (FramePlan::probes' order): red, green, blue,
// yellow, magenta, cyan, white, then again (shaders/deferred_reflections.frag has the same).
glm::vec3 probe_weight_colour(std::uint32_t probe);
std::optional<DebugView> parse_debug_view(std::string_view name);

} // namespace engine::render
