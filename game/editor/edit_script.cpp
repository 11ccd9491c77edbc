#include "editor/edit_script.hpp"

#include <fstream>

#include "builtin_scenes.hpp"
#include "editor/gizmo.hpp"
#include "editor/picking.hpp"
#include "editor/scene_file.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/transform.hpp"

namespace game::editor {
namespace {

using nlohmann::json;

// The members each op needs, and their JSON types.
struct OpSpec {
    const char* op;
    std::vector<std::pair<const char*, json::value_t>> members;
};

const std::vector<OpSpec>& op_specs() {
    static const std::vector<OpSpec> specs{
        {"pick", {{"pixel", json::value_t::array}}},
        {"select", {{"name", json::value_t::null}}}, // a string or null
        {"set",
         {{"component", json::value_t::string}, {"field", json::value_t::string}, {"value", json::value_t::null}}},
        {"create", {{"kind", json::value_t::string}}},
        {"duplicate", {}},
        {"delete", {}},
        {"rename", {{"name", json::value_t::string}}},
        {"reparent", {{"parent", json::value_t::null}}}, // a string or null
        {"addComponent", {{"component", json::value_t::string}}},
        {"removeComponent", {{"component", json::value_t::string}}},
        {"undo", {}},
        {"redo", {}},
        {"save", {{"path", json::value_t::string}}},
        {"drag", {{"axis", json::value_t::string}, {"from", json::value_t::array}, {"to", json::value_t::array}}},
        // A window's input, which the demo gives the panels (editor_panels.hpp), not run_edit.
        {"click", {{"pixel", json::value_t::array}}},
        {"capture", {}}, // every probe captured again (the demo's probe updater), stale marks cleared
        {"key", {{"keys", json::value_t::string}}},
    };
    return specs;
}

glm::vec3 position_of(const json& command, const SceneWorld& world) {
    if (command.contains("position") && command["position"].is_array() && command["position"].size() == 3) {
        return {command["position"][0].get<float>(), command["position"][1].get<float>(),
                command["position"][2].get<float>()};
    }
    // Unity puts a new object in front of the scene view's camera.
    const glm::mat4& camera = world.registry.get<engine::scene::WorldTransform>(world.camera).matrix;
    return engine::scene::world_position(camera) + engine::scene::world_forward(camera) * 5.0f;
}

} // namespace

std::string malformed_edit(const json& command) {
    if (!command.is_object()) return "a command must be an object, got " + command.dump();
    if (!command.contains("op") || !command["op"].is_string()) return "a command needs an \"op\" string";
    if (command.contains("frame") && !command["frame"].is_number_unsigned()) {
        return "\"frame\" must be a frame number >= 0, got " + command["frame"].dump();
    }
    const std::string op = command["op"].get<std::string>();
    for (const OpSpec& spec : op_specs()) {
        if (op != spec.op) continue;
        for (const auto& [member, type] : spec.members) {
            if (!command.contains(member)) return "\"" + op + "\" needs \"" + member + "\"";
            // null in the table: any type (a value, or a name that may be null)
            if (type != json::value_t::null && command[member].type() != type) {
                return "\"" + op + "\": \"" + member + "\" has the wrong type: " + command[member].dump();
            }
        }
        for (const char* member : {"pixel", "from", "to"}) {
            if (!command.contains(member)) continue;
            const json& p = command[member];
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
                return "\"" + op + "\": \"" + member + "\" must be [x, y], got " + p.dump();
            }
        }
        return {};
    }
    std::string known;
    for (const OpSpec& spec : op_specs()) known += (known.empty() ? "" : ", ") + std::string(spec.op);
    return "no op \"" + op + "\" (" + known + ")";
}

std::vector<ScriptedEdit> load_edit_script(const std::string& path) {
    std::ifstream file(path);
    if (!file) throw engine::Error("--edit: cannot open '" + path + "'");
    json script;
    try {
        script = json::parse(file);
    } catch (const json::parse_error& error) {
        throw engine::Error("--edit: '" + path + "' is not JSON: " + error.what());
    }
    if (!script.is_array()) throw engine::Error("--edit: '" + path + "' must hold an array of commands");
    std::vector<ScriptedEdit> edits;
    for (std::size_t i = 0; i < script.size(); ++i) {
        if (const std::string problem = malformed_edit(script[i]); !problem.empty()) {
            throw engine::Error("--edit: '" + path + "', command " + std::to_string(i) + ": " + problem);
        }
        edits.push_back({script[i].value("frame", 0), script[i]});
    }
    return edits;
}

EditResult run_edit(SceneEditor& editor, SceneWorld& world, const json& command, glm::vec2 view_size) {
    if (const std::string problem = malformed_edit(command); !problem.empty()) return {false, problem};
    const std::string op = command["op"].get<std::string>();
    if (op == "pick") {
        const glm::vec2 pixel{command["pixel"][0].get<float>(), command["pixel"][1].get<float>()};
        if (pixel.x < 0 || pixel.y < 0 || pixel.x >= view_size.x || pixel.y >= view_size.y) {
            return {false, "pixel " + command["pixel"].dump() + " is outside the view"};
        }
        const std::optional<Hit> hit = pick(world, ray_through_pixel(world, pixel, view_size));
        return editor.select(hit ? hit->entity : engine::ecs::Entity::null());
    }
    if (op == "select") {
        if (command["name"].is_null()) return editor.select(engine::ecs::Entity::null());
        if (!command["name"].is_string()) return {false, "\"select\": \"name\" must be a string or null"};
        return editor.select_named(command["name"].get<std::string>());
    }
    if (op == "set") {
        return editor.set(command["component"].get<std::string>(), command["field"].get<std::string>(),
                          command["value"], command.value("merge", false));
    }
    if (op == "create") {
        return editor.create(command["kind"].get<std::string>(), command.value("name", std::string()),
                             position_of(command, world));
    }
    if (op == "duplicate") return editor.duplicate();
    if (op == "delete") return editor.remove();
    if (op == "rename") return editor.rename(command["name"].get<std::string>());
    if (op == "reparent") {
        const json& name = command["parent"];
        if (name.is_null()) return editor.reparent(engine::ecs::Entity::null());
        const engine::ecs::Entity parent =
            name.is_string() ? editor.find_named(name.get<std::string>()) : engine::ecs::Entity::null();
        if (parent.is_null()) return {false, "no entity is named " + name.dump()};
        return editor.reparent(parent);
    }
    if (op == "addComponent") return editor.add_component(command["component"].get<std::string>());
    if (op == "removeComponent") return editor.remove_component(command["component"].get<std::string>());
    if (op == "drag") {
        // The move gizmo: the selection along a world axis by the cursor's move, one command.
        const std::optional<glm::vec3> axis = axis_named(command["axis"].get<std::string>());
        if (!axis) return {false, "\"drag\": \"axis\" must be x, y or z, got " + command["axis"].dump()};
        const auto pixel = [](const json& p) { return glm::vec2(p[0].get<float>(), p[1].get<float>()); };
        const EditResult result = drag_along_axis(editor, world, *axis, pixel(command["from"]), pixel(command["to"]),
                                                  view_size, command.value("snap", 0.0f));
        editor.end_merge();
        return result;
    }
    if (op == "capture") return {false, "\"capture\" needs the demo's probe updater"};
    if (op == "click" || op == "key")
        return {false, "\"" + op + "\" is a window's input: it needs the demo in a window"};
    if (op == "undo") return editor.undo();
    if (op == "redo") return editor.redo();
    // save
    try {
        save_world(world, command["path"].get<std::string>());
        editor.mark_saved();
        return {true, {}};
    } catch (const engine::Error& error) {
        return {false, error.what()};
    }
}

} // namespace game::editor
