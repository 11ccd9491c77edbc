#pragma once
// The scene editor's model: the selection, and every edit as a command that can be undone and
// redone. No window, no device: the panel, the --edit script and the tests drive the same calls.
//
//   SceneEditor editor(world);
//   editor.select_named("Point light A");
//   editor.set("Light", "range", 6.0);        // {applied, reason}; refused values change nothing
//   editor.undo();                            // the world as it was, component for component
//
// A command holds the state of the entities it touched before and after (every component, the
// parent by the entity's EditorId), and the materials it changed, so undo restores exactly,
// deleted entities included. Entities are named by EditorId in commands: an entity deleted and
// brought back by undo has a new ecs::Entity but the same id. Edits of one field while a drag
// lasts (set with merge) are one command; end_merge() closes it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "engine/ecs/entity.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"

namespace game {
struct SceneWorld;
}

namespace game::editor {

// The editor's stable name of an entity (0: none), on every entity of an edited world.
struct EditorId {
    std::uint32_t value = 0;
};

// What an edit did: applied, or refused with the reason (and then nothing changed).
struct EditResult {
    bool applied = false;
    std::string reason;
    explicit operator bool() const { return applied; }
};

// Every component an entity can carry, as plain values; the parent by its EditorId.
struct EntityState {
    std::uint32_t id = 0;
    bool exists = true;
    std::uint32_t parent = 0;
    std::optional<engine::scene::Name> name;
    std::optional<engine::scene::Transform> transform; // its parent handle is not used: `parent` is
    std::optional<engine::scene::MeshRef> mesh;
    std::optional<engine::scene::MaterialRef> material;
    std::optional<engine::scene::Light> light;
    std::optional<engine::scene::ReflectionProbe> probe;
    std::optional<engine::scene::Camera> camera;
    std::optional<engine::scene::Decal> decal;
};

struct MaterialChange {
    engine::scene::MaterialHandle handle;
    engine::scene::Material before, after;
};

struct Command {
    std::string label;     // "Light.range = 6", "delete Cube", ...
    std::string merge_key; // non-empty: later merged edits of the same key join this command
    std::vector<EntityState> before, after;
    std::vector<MaterialChange> materials;
};

// What create() makes (Unity's GameObject menu).
inline constexpr const char* kCreatableKinds[] = {"empty",           "pointLight", "spotLight", "directionalLight",
                                                  "reflectionProbe", "decal",      "cube",      "sphere",
                                                  "plane",           "camera"};

class SceneEditor {
public:
    // Gives every entity of the world an EditorId (in entity order).
    explicit SceneEditor(SceneWorld& world);

    // Selection. The entity, or null when none is selected (or it was deleted).
    engine::ecs::Entity selected() const;
    EditResult select(engine::ecs::Entity entity); // null: select nothing
    EditResult select_named(const std::string& name);
    // The first entity of that name, in hierarchy order (null: none).
    engine::ecs::Entity find_named(const std::string& name) const;
    std::string selected_name() const; // empty when none

    // Edits of the selection (each a command; refused ones change nothing and push none).
    EditResult set(const std::string& component, const std::string& field, const nlohmann::json& value,
                   bool merge = false);
    void end_merge(); // the drag is over: the next merged edit starts a command of its own
    EditResult rename(const std::string& name);
    // Reparents the selection under `parent` (null: a root), keeping its world transform.
    EditResult reparent(engine::ecs::Entity parent);
    // Creates an entity of a kind (kCreatableKinds) in front of `where`, named `name` (or the
    // kind's name), and selects it.
    EditResult create(const std::string& kind, const std::string& name, const glm::vec3& where);
    EditResult duplicate(); // the selection and its children; the copy is selected
    EditResult remove();    // the selection and its children
    EditResult add_component(const std::string& component);
    EditResult remove_component(const std::string& component);

    EditResult undo();
    EditResult redo();
    bool can_undo() const { return !done_.empty(); }
    bool can_redo() const { return !undone_.empty(); }
    const std::vector<Command>& history() const { return done_; }

    // The entity of an id (null when it is not alive).
    engine::ecs::Entity entity_of(std::uint32_t id) const;
    std::uint32_t id_of(engine::ecs::Entity entity) const;
    // The world's entities with a Transform, parents before children, each with its depth.
    std::vector<std::pair<engine::ecs::Entity, int>> hierarchy() const;
    // Whether the last applied command changed anything a scene file holds since the last save.
    bool dirty() const { return dirty_; }
    void mark_saved() { dirty_ = false; }

    // Baked probes whose capture the edits made out of date (as Unity marks baked lighting): the
    // probe itself changed, or a mesh or light whose bounds (before or after the edit) reach into
    // its box. Realtime probes capture again by themselves and are never stale.
    bool probe_stale(engine::ecs::Entity probe) const;
    std::vector<engine::ecs::Entity> stale_probes() const;
    void mark_probes_captured() { stale_.clear(); }

private:
    EntityState capture(std::uint32_t id) const;
    void restore(const std::vector<EntityState>& states, const std::vector<MaterialChange>& materials, bool after);
    std::vector<std::uint32_t> subtree(std::uint32_t id) const;
    EditResult push(Command command);
    EditResult refuse(std::string reason) const { return {false, std::move(reason)}; }
    std::uint32_t next_id();
    void mark_stale(const std::vector<EntityState>& states);

    SceneWorld& world_;
    std::uint32_t selected_ = 0;
    std::uint32_t last_id_ = 0;
    std::vector<Command> done_, undone_;
    bool merging_ = false;
    bool dirty_ = false;
    std::vector<std::uint32_t> stale_; // baked probes, by id
};

} // namespace game::editor
