#pragma once
// The editor's Dear ImGui panels (part of game_demo, which links ImGui): the Hierarchy and the
// Inspector, in columns beside the scene view (Debian's ImGui 1.86 has no docking, so the layout
// is computed here), and the view's clicks (picking) and keys (Ctrl+Z, Ctrl+Shift+Z, Ctrl+S).
// Every change goes through the SceneEditor, as the --edit script's do, and is logged alike.
// Call between ImGui::NewFrame and ImGui::Render.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "editor/scene_editor.hpp"

namespace game::editor {

struct PanelRect {
    float x = 0, y = 0, width = 0, height = 0;
};

// Where each panel and the scene view go in a window `width` x `height` pixels large: the
// Hierarchy over the Demo panel on the left, the Inspector over Stats and the frame debugger on
// the right, the view between them. Hidden panels (Tab): the view is the whole window.
struct EditorLayout {
    PanelRect hierarchy, demo, inspector, stats, frame_debugger;
    PanelRect view;
};
EditorLayout editor_layout(float width, float height, bool panels_shown);

struct EditorPanelState {
    std::string last_result; // the last refused edit's reason, or what was saved
    std::array<char, 512> save_path{};
    std::array<char, 128> name{}; // the Inspector's name field, for the entity it was filled for
    std::uint32_t name_of = 0;
    int handle_mode = 0;        // 0 move (W), 1 rotate (E), 2 scale (T)
    bool local_handles = false; // the selection's own axes (X toggles); scale always uses them
    int drag_axis = -1;         // the handle being dragged (0 x, 1 y, 2 z), -1: none
    glm::vec2 drag_from{0.0f};
    bool capture_requested = false; // the Inspector's "capture" of a stale probe: the demo's probe updater does it
    std::vector<int> injected_keys; // what inject_window_input pressed last frame, released this one
    bool injected_modifiers = false;
};

// The --edit script's window input ({"op": "click", "pixel": [x, y]} in window pixels, {"op":
// "key", "keys": "ctrl+shift+z"}), given to ImGui as if the user did it, so it goes through the
// panels' own handling (a click on a panel does not pick). Call after Backend::begin_ui_frame
// and before ImGui::NewFrame, every frame (it releases what the last frame pressed). Returns why
// a command cannot be injected, empty when it was.
std::string inject_window_input(EditorPanelState& state, const nlohmann::json& command);
void release_window_input(EditorPanelState& state);

// Draws the two panels and handles the view's clicks and the editor's keys. `edits` gets one
// entry a command, as the report's "edits".
void draw_editor_panels(SceneEditor& editor, SceneWorld& world, const EditorLayout& layout, EditorPanelState& state,
                        nlohmann::json& edits);

} // namespace game::editor
