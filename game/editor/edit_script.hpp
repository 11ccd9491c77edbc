#pragma once
// The editor's commands as JSON: what --edit FILE.json runs headless (and the tests), one object
// each, at its "frame" (default 0, the first):
//
//   {"op": "pick", "pixel": [x, y]}                    select what the pixel shows (the sky: nothing)
//   {"op": "select", "name": "Cube"}                   or "name": null for nothing
//   {"op": "set", "component": "Light", "field": "range", "value": 6, "merge": false}
//   {"op": "create", "kind": "pointLight", "name": "Fill", "position": [0, 2, 0]}
//   {"op": "duplicate"}  {"op": "delete"}  {"op": "rename", "name": "Key light"}
//   {"op": "reparent", "parent": "Table"}              or "parent": null for a root
//   {"op": "addComponent", "component": "Light"}  {"op": "removeComponent", "component": "Light"}
//   {"op": "undo"}  {"op": "redo"}  {"op": "save", "path": "out.gltf"}
//   {"op": "drag", "axis": "x", "from": [x, y], "to": [x, y], "snap": 0.25}   the move gizmo
//   {"op": "capture"}                              every probe captured again (a stale baked one's fix)
//   {"op": "click", "pixel": [x, y]}  {"op": "key", "keys": "ctrl+z"}   a window's input, given to the
//                                                  panels as the user's (the demo in a window only)
//
// Every op but select, pick, create and save acts on the selection. A command that cannot be
// carried out (nothing selected, a refused value, a file that cannot be written) is reported
// with its reason and changes nothing; the run goes on.
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "editor/scene_editor.hpp"

namespace game::editor {

struct ScriptedEdit {
    int frame = 0;
    nlohmann::json command;
};

// Reads and checks a script: every command an object with a known op and the members it needs.
// Throws engine::Error naming the file and the command's index.
std::vector<ScriptedEdit> load_edit_script(const std::string& path);
// The same checks for one command; returns why it is malformed, empty when it is not.
std::string malformed_edit(const nlohmann::json& command);

// Carries out one command. `view_size` is the view's size in pixels (pick's pixels are in it).
EditResult run_edit(SceneEditor& editor, SceneWorld& world, const nlohmann::json& command, glm::vec2 view_size);

} // namespace game::editor
