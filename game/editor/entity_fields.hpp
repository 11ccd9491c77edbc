#pragma once
// Every field the editor edits, by the names scene files and the report use (camelCase): read as
// JSON, written from JSON with its valid range checked first. A refused value changes nothing
// and says why; the inspector, the --edit script and the tests all go through here.
//
//   read_field(world, entity, "Light", "range")          -> 6.0
//   write_field(world, entity, "Light", "range", -1.0)   -> "Light.range must be > 0, got -1"
//
// Material fields edit the material the entity's MaterialRef names, which other entities may
// share (as Unity's shared materials).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/ecs/entity.hpp"

namespace game {
struct SceneWorld;
}

namespace game::editor {

// What a field holds, for the inspector's widget and its range.
enum class FieldType { Number, Integer, Bool, Vec2, Vec3, Color, Color4, Quat, Choice, Text, Texture };

struct FieldInfo {
    std::string_view component;
    std::string_view name;
    FieldType type;
    double min = 0.0; // Number, Integer, Vec*, Color*: the valid range (inclusive unless exclusive)
    double max = 0.0;
    bool min_exclusive = false;
    std::vector<std::string_view> choices; // Choice: the names
};

// The components the editor knows, in the inspector's order.
const std::vector<std::string_view>& component_names();
// The fields of one component, in the inspector's order; empty for an unknown component.
const std::vector<FieldInfo>& fields_of(std::string_view component);

// Whether the entity has the component (Material: a MaterialRef).
bool has_component(const SceneWorld& world, engine::ecs::Entity entity, std::string_view component);

// The field's value; throws engine::Error for an unknown component or field, or an entity without it.
nlohmann::json read_field(const SceneWorld& world, engine::ecs::Entity entity, std::string_view component,
                          std::string_view field);

// Writes the field; returns why it refused (an unknown component or field, an entity without the
// component, a value of the wrong type, NaN, out of range), and then nothing changed.
std::optional<std::string> write_field(SceneWorld& world, engine::ecs::Entity entity, std::string_view component,
                                       std::string_view field, const nlohmann::json& value);

} // namespace game::editor
