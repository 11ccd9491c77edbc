#pragma once
// The demo's switches as plain data, and every way to change them: keys, the panel and scripted
// runs all produce Actions and go through apply(), so a test that drives actions exercises exactly
// what a key press does. No Vulkan, no ImGui, no GLFW here.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demo_options.hpp"
#include "engine/platform/window.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/vulkan/backend.hpp"

namespace game {

// What the next frame renders with. Zero / empty means "the tier's" (or the device's tier).
struct DemoSettings {
    std::string scene = "demo";
    int lights = 32; // manylights only
    int tier = 0;    // 1..3; 0 = the device's
    PathChoice path = PathChoice::UseTier;
    std::optional<bool> hdr;
    std::optional<engine::render::DeferredReflections> reflections;
    int msaa = 0;         // forward MSAA samples
    int pixel_lights = 0; // forward per-pixel lights
    engine::render::DebugView view = engine::render::DebugView::Shaded;
    bool fxaa = false;
    engine::render::ShadowSwitch shadows = engine::render::ShadowSwitch::Scene;
    std::optional<engine::render::LightingMode> lighting;          // nullopt: the tier's
    std::optional<engine::render::DeferredPasses> deferred_passes; // nullopt: the tier's
    std::optional<engine::render::HdrFormat> hdr_format;           // nullopt: the tier's
    int brdf = 0;                                                  // 1..3; 0 = the tier's
    int until_event = -1; // the frame debugger: render up to this event (0-based); -1 = the whole frame
    int shown_probe = -1; // a reflection probe whose cube map is shown instead of the image; -1 = none
    int shown_probe_mip = 0;
    bool panel = true; // the ImGui panel (window runs only)
    // The features' declared settings (DemoOptions::setting_decls) and the ones the user set
    // (--set, the panel); the others are their tier's default.
    std::vector<engine::render::SettingDecl> setting_decls;
    engine::render::SettingValues feature_settings;
};

DemoSettings settings_from(const DemoOptions& options);

enum class ActionKind : std::uint8_t {
    SetTier,           // value 1..3
    TogglePath,        // forward <-> deferred, from the path the last frame used
    SetPath,           // value: PathChoice
    ToggleHdr,         // from the last frame's HDR
    SetHdr,            // value: -1 = the tier's, 0 off, 1 on
    ToggleReflections, // deferred reflections built-in <-> no support
    SetReflections,    // value: -1 = the tier's, else DeferredReflections
    CycleView,         // shaded -> albedo -> ... -> light overdraw -> shaded
    SetView,           // value: DebugView
    SetMsaa,           // value: samples, 0 = the tier's
    SetPixelLights,    // value: count, 0 = the tier's
    SetShadows,        // value: engine::render::ShadowSwitch
    SetLighting,       // value: -1 = the tier's, else engine::render::LightingMode (deferred lights)
    SetDeferredPasses, // value: -1 = the tier's, else engine::render::DeferredPasses
    SetBrdf,           // value: 1..3, 0 = the tier's (the Standard shader's BRDF)
    SetHdrFormat,      // value: -1 = the tier's, else engine::render::HdrFormat
    SetLights,         // value: manylights' point lights
    SetScene,          // text: a built-in scene name or a file
    ToggleFxaa,
    SetUntilEvent,   // value: the last event to render, -1 = the whole frame
    ShowProbe,       // value: the reflection probe whose cube map to show, -1 = the image
    SetProbeMip,     // value: the shown map's mip, 0..6
    RecaptureProbes, // value: the reflection probe (extraction order) to capture again, -1 = every one
    SetSetting,      // text: a declared feature setting, number: its value (bools 0 / 1)
    ResetSetting,    // text: a feature setting back to its tier's default; empty: every one
    TogglePanel,
    Screenshot,
    Quit,
};

struct Action {
    ActionKind kind = ActionKind::Quit;
    int value = 0;
    std::string text;
    double number = 0.0; // SetSetting's value
};

// What the last frame actually used, for the toggles (the tier may have chosen the path, a fallback
// may have overruled it).
struct FrameState {
    engine::render::RenderingPath path = engine::render::RenderingPath::Forward;
    bool hdr = false;
    engine::render::DeferredReflections reflections = engine::render::DeferredReflections::BuiltIn;
};

// What the caller has to do besides re-planning (every change takes effect on the next frame).
struct Effect {
    bool reload_scene = false; // scene or light count changed: open the world again
    bool screenshot = false;
    bool quit = false;
    std::optional<int> recapture_probe; // a probe to capture again (-1: every one): the caller's updater does it
    std::string summary;                // e.g. "tier 1", "path deferred": for logs and the report's action list
};

// Throws engine::Error for a value out of range (tier 4, lights -1, ...), leaving `settings` as it was.
Effect apply(DemoSettings& settings, const Action& action, const FrameState& now);

// The demo's keys: F1-F3 tier, F4 path, F5 re-capture the probes, H HDR, R reflections, V view, F12 screenshot, Tab
// panel, Escape quit. Keys the fly camera uses (WASD QE, shift) map to nothing.
std::optional<Action> key_action(engine::platform::Key key);
struct KeyHelp {
    std::string_view keys;
    std::string_view what;
};
// For the panel and the README: every key and what it does.
std::vector<KeyHelp> key_help();

// --script "F1@5,F4@10,V@15,F12@29": key presses injected at frame numbers (0-based) into the same
// handler as the window's. Throws engine::Error naming the bad entry.
struct ScriptedKey {
    int frame = 0;
    engine::platform::Key key = engine::platform::Key::Escape;
};
std::vector<ScriptedKey> parse_script(std::string_view script);

// --size "WxH": each side a decimal number 1..kMaxOutputSide (Vulkan's guaranteed image size on
// the devices we run on); nullopt for anything else.
inline constexpr std::uint32_t kMaxOutputSide = 16384;
struct OutputSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};
std::optional<OutputSize> parse_size(std::string_view text);

// The quality settings and overrides a frame is planned with.
engine::render::QualitySettings make_quality(const DemoSettings& settings, const engine::render::DeviceCaps& caps);
engine::render::ViewOverrides make_overrides(const DemoSettings& settings);

} // namespace game
