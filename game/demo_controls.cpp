#include "demo_controls.hpp"

#include <charconv>
#include <span>

#include "builtin_scenes.hpp"
#include "engine/core/error.hpp"

namespace game {
namespace {

using engine::platform::Key;
using engine::render::DebugView;
using engine::render::DeferredReflections;
using engine::render::RenderingPath;

std::string_view path_choice_name(PathChoice path) {
    switch (path) {
        case PathChoice::Forward:
            return "forward";
        case PathChoice::Deferred:
            return "deferred";
        case PathChoice::UseTier:
            break;
    }
    return "use-tier";
}

void require(bool ok, const std::string& what, const std::string& why) {
    if (!ok) throw engine::Error(what, why);
}

} // namespace

DemoSettings settings_from(const DemoOptions& options) {
    DemoSettings s;
    s.scene = options.scene;
    s.lights = options.lights;
    s.tier = options.tier;
    s.path = options.path;
    s.hdr = options.hdr;
    s.msaa = options.msaa;
    s.pixel_lights = options.pixel_lights;
    const auto shadows = engine::render::shadow_switch_from_name(options.shadows);
    if (!shadows) throw engine::Error("demo options", "--shadows '" + options.shadows + "' is not scene, on or off");
    s.shadows = *shadows;
    if (options.lighting != "tier") {
        s.lighting = engine::render::lighting_mode_from_name(options.lighting);
        if (!s.lighting) {
            throw engine::Error("demo options", "--lighting '" + options.lighting + "' is not volumes, tiled or tier");
        }
    }
    if (options.deferred_passes != "tier") {
        s.deferred_passes = engine::render::deferred_passes_from_name(options.deferred_passes);
        if (!s.deferred_passes) {
            throw engine::Error("demo options",
                                "--deferred-passes '" + options.deferred_passes + "' is not unity, fused or tier");
        }
    }
    if (options.brdf < 0 || options.brdf > 3) throw engine::Error("--brdf", "expected 1, 2, 3 or 0 (the tier's)");
    s.brdf = options.brdf;
    if (options.hdr_format != "tier") {
        s.hdr_format = engine::render::hdr_format_from_name(options.hdr_format);
        if (!s.hdr_format) {
            throw engine::Error("demo options",
                                "--hdr-format '" + options.hdr_format + "' is not rgba16f, r11g11b10f or tier");
        }
    }
    const std::optional<DebugView> view = engine::render::parse_debug_view(options.view);
    if (!view)
        throw engine::Error(
            "--view " + options.view,
            "not a view (shaded, albedo, specular, smoothness, "
            "normal, emission, depth, light-overdraw, shadow-cascades, probe-weights, rt0 .. rt3-alpha)");
    s.view = *view;
    s.fxaa = options.fxaa;
    if (options.until_event < -1) throw engine::Error("--until-event", "expected an event number (0 or more)");
    s.until_event = options.until_event;
    s.shown_probe = options.show_probe;
    s.shown_probe_mip = options.probe_mip;
    if (options.setting_decls) {
        s.setting_decls = *options.setting_decls;
    } else {
        const std::span<const engine::render::SettingDecl> declared = engine::vulkan::declared_settings();
        s.setting_decls.assign(declared.begin(), declared.end());
    }
    // Checked now, as --set is (main.cpp): a bad one is the run's error, not a frame's.
    engine::render::resolve_settings(s.setting_decls, 1, options.settings);
    s.feature_settings = options.settings;
    return s;
}

Effect apply(DemoSettings& settings, const Action& action, const FrameState& now) {
    Effect effect;
    const std::string what = "action";
    switch (action.kind) {
        case ActionKind::SetTier:
            require(action.value >= 1 && action.value <= 3, what,
                    "tier " + std::to_string(action.value) + " is not 1, 2 or 3");
            settings.tier = action.value;
            effect.summary = "tier " + std::to_string(action.value);
            break;
        case ActionKind::TogglePath:
            settings.path = now.path == RenderingPath::Forward ? PathChoice::Deferred : PathChoice::Forward;
            effect.summary = "path " + std::string(path_choice_name(settings.path));
            break;
        case ActionKind::SetPath:
            require(action.value >= 0 && action.value <= 2, what, "path value " + std::to_string(action.value));
            settings.path = static_cast<PathChoice>(action.value);
            effect.summary = "path " + std::string(path_choice_name(settings.path));
            break;
        case ActionKind::ToggleHdr:
            settings.hdr = !now.hdr;
            effect.summary = *settings.hdr ? "hdr on" : "hdr off";
            break;
        case ActionKind::SetHdr:
            require(action.value >= -1 && action.value <= 1, what, "hdr value " + std::to_string(action.value));
            settings.hdr = action.value < 0 ? std::nullopt : std::optional<bool>(action.value == 1);
            effect.summary = !settings.hdr ? "hdr tier" : (*settings.hdr ? "hdr on" : "hdr off");
            break;
        case ActionKind::ToggleReflections:
            settings.reflections = now.reflections == DeferredReflections::BuiltIn ? DeferredReflections::NoSupport
                                                                                   : DeferredReflections::BuiltIn;
            effect.summary = *settings.reflections == DeferredReflections::BuiltIn ? "reflections built-in"
                                                                                   : "reflections no-support";
            break;
        case ActionKind::SetReflections:
            require(action.value >= -1 && action.value <= 1, what, "reflections value " + std::to_string(action.value));
            settings.reflections =
                action.value < 0 ? std::nullopt
                                 : std::optional<DeferredReflections>(static_cast<DeferredReflections>(action.value));
            effect.summary = "reflections " + std::to_string(action.value);
            break;
        case ActionKind::CycleView: {
            // Only the scene view modes cycle; from a raw target view the cycle starts over.
            const int next = (static_cast<int>(settings.view) + 1) % engine::render::kSceneViewCount;
            settings.view =
                static_cast<DebugView>(static_cast<int>(settings.view) >= engine::render::kSceneViewCount ? 0 : next);
            effect.summary = "view " + std::string(engine::render::debug_view_name(settings.view));
            break;
        }
        case ActionKind::SetView:
            require(action.value >= 0 && action.value <= static_cast<int>(DebugView::Rt3Alpha), what,
                    "view value " + std::to_string(action.value));
            settings.view = static_cast<DebugView>(action.value);
            effect.summary = "view " + std::string(engine::render::debug_view_name(settings.view));
            break;
        case ActionKind::SetMsaa:
            require(
                action.value == 0 || action.value == 1 || action.value == 2 || action.value == 4 || action.value == 8,
                what, "MSAA " + std::to_string(action.value) + " is not 0, 1, 2, 4 or 8");
            settings.msaa = action.value;
            effect.summary = "msaa " + std::to_string(action.value);
            break;
        case ActionKind::SetPixelLights:
            require(action.value >= 0 && action.value <= 64, what,
                    "pixel light count " + std::to_string(action.value) + " is not 0..64");
            settings.pixel_lights = action.value;
            effect.summary = "pixel lights " + std::to_string(action.value);
            break;
        case ActionKind::SetShadows:
            require(action.value >= 0 && action.value <= static_cast<int>(engine::render::ShadowSwitch::Off), what,
                    "shadows value " + std::to_string(action.value));
            settings.shadows = static_cast<engine::render::ShadowSwitch>(action.value);
            effect.summary = "shadows " + std::string(engine::render::shadow_switch_name(settings.shadows));
            break;
        case ActionKind::SetLighting:
            require(action.value >= -1 && action.value <= static_cast<int>(engine::render::LightingMode::Tiled), what,
                    "lighting value " + std::to_string(action.value));
            settings.lighting.reset();
            if (action.value >= 0) settings.lighting = static_cast<engine::render::LightingMode>(action.value);
            effect.summary =
                "lighting " + (settings.lighting ? std::string(engine::render::lighting_mode_name(*settings.lighting))
                                                 : std::string("the tier's"));
            break;
        case ActionKind::SetDeferredPasses:
            require(action.value >= -1 && action.value <= static_cast<int>(engine::render::DeferredPasses::Fused), what,
                    "deferred passes value " + std::to_string(action.value));
            settings.deferred_passes.reset();
            if (action.value >= 0) settings.deferred_passes = static_cast<engine::render::DeferredPasses>(action.value);
            effect.summary =
                "deferred passes " + (settings.deferred_passes
                                          ? std::string(engine::render::deferred_passes_name(*settings.deferred_passes))
                                          : std::string("the tier's"));
            break;
        case ActionKind::SetBrdf:
            require(action.value >= 0 && action.value <= 3, what, "BRDF " + std::to_string(action.value));
            settings.brdf = action.value;
            effect.summary = action.value == 0 ? "BRDF the tier's" : "BRDF" + std::to_string(action.value);
            break;
        case ActionKind::SetHdrFormat:
            require(action.value >= -1 && action.value <= static_cast<int>(engine::render::HdrFormat::Rg11B10F), what,
                    "HDR format value " + std::to_string(action.value));
            settings.hdr_format.reset();
            if (action.value >= 0) settings.hdr_format = static_cast<engine::render::HdrFormat>(action.value);
            effect.summary = "HDR format " + (settings.hdr_format
                                                  ? std::string(engine::render::hdr_format_name(*settings.hdr_format))
                                                  : std::string("the tier's"));
            break;
        case ActionKind::SetLights:
            require(action.value >= 0 && action.value <= kMaxManyLights, what,
                    "light count " + std::to_string(action.value) + " is not 0.." + std::to_string(kMaxManyLights));
            effect.reload_scene = settings.lights != action.value && settings.scene == "manylights";
            settings.lights = action.value;
            effect.summary = "lights " + std::to_string(action.value);
            break;
        case ActionKind::SetScene:
            require(!action.text.empty(), what, "an empty scene name");
            effect.reload_scene = true;
            settings.scene = action.text;
            effect.summary = "scene " + action.text;
            break;
        case ActionKind::ToggleFxaa:
            settings.fxaa = !settings.fxaa;
            effect.summary = settings.fxaa ? "fxaa on" : "fxaa off";
            break;
        case ActionKind::SetUntilEvent:
            require(action.value >= -1, what, "an event number below 0");
            settings.until_event = action.value;
            effect.summary = action.value < 0 ? "whole frame" : "until event " + std::to_string(action.value);
            break;
        case ActionKind::ShowProbe:
            require(action.value >= -1, what, "a probe number below 0");
            settings.shown_probe = action.value;
            effect.summary = action.value < 0 ? "probe map hidden" : "show probe " + std::to_string(action.value);
            break;
        case ActionKind::SetProbeMip:
            require(action.value >= 0 && action.value <= 6, what, "mip " + std::to_string(action.value) + " (0 to 6)");
            settings.shown_probe_mip = action.value;
            effect.summary = "probe mip " + std::to_string(action.value);
            break;
        case ActionKind::RecaptureProbes:
            require(action.value >= -1, what, "a probe number below 0");
            effect.recapture_probe = action.value;
            effect.summary =
                action.value < 0 ? "re-capture every probe" : "re-capture probe " + std::to_string(action.value);
            break;
        case ActionKind::SetSetting: {
            const engine::render::SettingDecl* decl = engine::render::find_setting(settings.setting_decls, action.text);
            require(decl != nullptr, what, "no feature declares a setting '" + action.text + "'");
            const std::string value = engine::render::format_setting_value(*decl, action.number);
            const std::string problem = engine::render::setting_value_problem(*decl, action.number);
            require(problem.empty(), what, "setting " + decl->name + "=" + value + ": " + problem);
            settings.feature_settings.set(decl->name, action.number);
            effect.summary = "setting " + decl->name + "=" + value;
            break;
        }
        case ActionKind::ResetSetting:
            if (action.text.empty()) {
                settings.feature_settings.clear();
                effect.summary = "every setting the tier's";
            } else {
                require(engine::render::find_setting(settings.setting_decls, action.text) != nullptr, what,
                        "no feature declares a setting '" + action.text + "'");
                settings.feature_settings.erase(action.text);
                effect.summary = "setting " + action.text + " the tier's";
            }
            break;
        case ActionKind::TogglePanel:
            settings.panel = !settings.panel;
            effect.summary = settings.panel ? "panel shown" : "panel hidden";
            break;
        case ActionKind::Screenshot:
            effect.screenshot = true;
            effect.summary = "screenshot";
            break;
        case ActionKind::Quit:
            effect.quit = true;
            effect.summary = "quit";
            break;
    }
    return effect;
}

std::optional<Action> key_action(Key key) {
    switch (key) {
        case Key::F1:
            return Action{ActionKind::SetTier, 1};
        case Key::F2:
            return Action{ActionKind::SetTier, 2};
        case Key::F3:
            return Action{ActionKind::SetTier, 3};
        case Key::F4:
            return Action{ActionKind::TogglePath};
        case Key::F5:
            return Action{ActionKind::RecaptureProbes, -1};
        case Key::H:
            return Action{ActionKind::ToggleHdr};
        case Key::R:
            return Action{ActionKind::ToggleReflections};
        case Key::V:
            return Action{ActionKind::CycleView};
        case Key::F12:
            return Action{ActionKind::Screenshot};
        case Key::Tab:
            return Action{ActionKind::TogglePanel};
        case Key::Escape:
            return Action{ActionKind::Quit};
        default:
            return std::nullopt;
    }
}

std::vector<KeyHelp> key_help() {
    return {
        {"F1 / F2 / F3", "graphics emulation: tier 1 / 2 / 3"},
        {"F4", "rendering path: forward <-> deferred"},
        {"F5", "capture every reflection probe again"},
        {"H", "HDR on / off"},
        {"R", "deferred reflections: built-in <-> no support"},
        {"V",
         "cycle the view: shaded, albedo, specular, smoothness, normal, emission, depth, light overdraw, shadow "
         "cascades, probe weights"},
        {"F12", "screenshot (PNG, without the panel)"},
        {"Tab", "show / hide the panel"},
        {"W A S D, Q E", "fly: forward, left, back, right; down, up"},
        {"right mouse button", "hold to look around"},
        {"Shift, mouse wheel", "move faster; change the flying speed"},
        {"Escape", "quit"},
    };
}

std::vector<ScriptedKey> parse_script(std::string_view script) {
    std::vector<ScriptedKey> keys;
    std::size_t start = 0;
    while (start <= script.size() && !script.empty()) {
        const std::size_t comma = script.find(',', start);
        const std::string_view entry =
            script.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        const std::string where = "--script entry '" + std::string(entry) + "'";
        const std::size_t at = entry.find('@');
        if (at == std::string_view::npos) throw engine::Error(where, "expected KEY@FRAME, e.g. F1@5");
        const std::optional<Key> key = engine::platform::parse_key(entry.substr(0, at));
        if (!key) throw engine::Error(where, "unknown key (W, A, S, D, Q, E, H, R, V, Tab, Escape, F1..F12)");
        const std::string_view number = entry.substr(at + 1);
        int frame = -1;
        const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), frame);
        if (error != std::errc() || end != number.data() + number.size() || frame < 0) {
            throw engine::Error(where, "the frame must be a number >= 0");
        }
        keys.push_back({frame, *key});
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return keys;
}

std::optional<OutputSize> parse_size(std::string_view text) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    const auto side = [](std::string_view digits) -> std::optional<std::uint32_t> {
        std::uint32_t value = 0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        // from_chars takes no sign or space, so "+5" and " 5" are refused along with "5px".
        if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
        if (value < 1 || value > kMaxOutputSide) return std::nullopt;
        return value;
    };
    const std::optional<std::uint32_t> width = side(text.substr(0, x));
    const std::optional<std::uint32_t> height = side(text.substr(x + 1));
    if (!width || !height) return std::nullopt;
    return OutputSize{*width, *height};
}

engine::render::QualitySettings make_quality(const DemoSettings& settings, const engine::render::DeviceCaps& caps) {
    engine::render::QualitySettings quality(caps);
    if (settings.tier != 0) quality.emulate(settings.tier);
    engine::render::TierSettings& tier = quality.tier(quality.active_tier());
    if (settings.pixel_lights > 0) tier.pixel_light_count = settings.pixel_lights;
    if (settings.msaa > 0) tier.msaa_samples = settings.msaa;
    if (settings.reflections) tier.deferred_reflections = *settings.reflections;
    return quality;
}

engine::render::ViewOverrides make_overrides(const DemoSettings& settings) {
    engine::render::ViewOverrides overrides;
    if (settings.path == PathChoice::Forward) overrides.path = RenderingPath::Forward;
    if (settings.path == PathChoice::Deferred) overrides.path = RenderingPath::Deferred;
    overrides.hdr = settings.hdr;
    overrides.shadows = settings.shadows;
    overrides.lighting = settings.lighting;
    overrides.deferred_passes = settings.deferred_passes;
    overrides.hdr_format = settings.hdr_format;
    if (settings.brdf != 0) overrides.brdf = settings.brdf;
    overrides.settings = settings.feature_settings;
    return overrides;
}

} // namespace game
