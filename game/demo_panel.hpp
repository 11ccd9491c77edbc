#pragma once
// The demo's Dear ImGui windows: the settings panel, the stats and the frame debugger. They only
// read what the frame used and return Actions, which the run loop applies through the same
// apply() the keys use (so a panel change takes effect on the next frame, exactly like a key).
// Call between ImGui::NewFrame and ImGui::Render.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "demo_controls.hpp"
#include "editor/editor_panels.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/vulkan/backend.hpp"

namespace game {

// The latest frames' wall times for the Stats panel's graph (a few hundred bytes, shifted on push).
struct FrameTimeHistory {
    static constexpr std::size_t kFrames = 120;
    std::vector<float> ms;
    void push(float frame_ms) {
        if (ms.size() == kFrames) ms.erase(ms.begin());
        ms.push_back(frame_ms);
    }
    std::span<const float> oldest_first() const { return ms; }
};

// What the panels show about the last frame.
struct PanelFrame {
    const DemoSettings* settings = nullptr;
    const engine::render::FramePlan* plan = nullptr;
    const engine::vulkan::Backend* backend = nullptr;
    int active_tier = 0;
    engine::render::DeferredReflections reflections = engine::render::DeferredReflections::BuiltIn;
    double cpu_ms = 0.0;                               // planning + recording
    double frame_ms = 0.0;                             // wall time
    std::optional<double> gpu_ms;                      // timestamp queries; empty = n/a
    const engine::vulkan::FrameResult* last = nullptr; // the last rendered frame's counters
    std::uint64_t resident_bytes = 0;                  // the process's resident memory (0: unknown)
    std::span<const float> frame_ms_history;           // the latest frames' wall times, oldest first
    std::string status;                                // the last action's summary or error
    std::span<const std::string> scene_names;          // built-in scenes the picker lists
    const editor::EditorLayout* layout = nullptr;      // the editor's columns (null: floating windows)
};

// The panel's own state between frames (text being typed, the selected event).
struct PanelState {
    std::array<char, 512> scene_file{};
    int lights = 32;
    int selected_event = -1;
    int whole_frame_events = 0; // the events of the last frame rendered whole (the cut's slider range)
    bool show_stats = true;
    bool show_frame_debugger = true;
};

std::vector<Action> draw_panels(const PanelFrame& frame, PanelState& state);

// The Demo panel's "Feature settings" section (inside an ImGui window): every declared setting
// (DemoSettings::setting_decls) as a checkbox (bool) or a slider over its range (int, float), its
// description as the tooltip, and a "tier's" button where the user set it. No code per feature.
void feature_settings_section(const PanelFrame& frame, std::vector<Action>& out);
// What the section shows for `decl` (the frame's resolved value, else the tier's default), and
// the Action an edit to `edited` makes (clamped to the range: a float slider can step past it).
double shown_setting_value(const PanelFrame& frame, const engine::render::SettingDecl& decl);
Action setting_action(const engine::render::SettingDecl& decl, double edited);

} // namespace game
