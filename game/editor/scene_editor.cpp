#include "editor/scene_editor.hpp"

#include <algorithm>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include "builtin_scenes.hpp"
#include "editor/entity_fields.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/scene/bounds.hpp"

#include <glm/vector_relational.hpp>

namespace game::editor {
namespace {

using engine::ecs::Entity;
using engine::scene::Transform;

// The world matrix from the Transforms themselves (WorldTransform may be a frame old).
glm::mat4 world_matrix(const engine::ecs::Registry& registry, Entity entity) {
    glm::mat4 matrix(1.0f);
    for (int depth = 0; !entity.is_null() && depth < 1024; ++depth) {
        const Transform* transform = registry.try_get<Transform>(entity);
        if (transform == nullptr) break;
        matrix = engine::scene::local_matrix(*transform) * matrix;
        entity = transform->parent;
    }
    return matrix;
}

template <class T>
void put(engine::ecs::Registry& registry, Entity entity, const std::optional<T>& value) {
    if (value) {
        registry.emplace<T>(entity, *value);
    } else {
        registry.remove<T>(entity);
    }
}

template <class T>
std::optional<T> taken(const engine::ecs::Registry& registry, Entity entity) {
    const T* value = registry.try_get<T>(entity);
    return value ? std::optional<T>(*value) : std::nullopt;
}

} // namespace

SceneEditor::SceneEditor(SceneWorld& world) : world_(world) {
    std::vector<Entity> entities;
    for (auto [entity, transform] : world_.registry.view<Transform>()) entities.push_back(entity);
    std::sort(entities.begin(), entities.end(), [](Entity a, Entity b) { return a.index < b.index; });
    for (auto [entity, id] : world_.registry.view<const EditorId>()) last_id_ = std::max(last_id_, id.value);
    for (Entity entity : entities) {
        if (!world_.registry.has<EditorId>(entity)) world_.registry.emplace<EditorId>(entity, EditorId{next_id()});
    }
}

// Ids only grow: undo brings an entity back under its old id, never a new one's.
std::uint32_t SceneEditor::next_id() { return ++last_id_; }

Entity SceneEditor::entity_of(std::uint32_t id) const {
    if (id == 0) return Entity::null();
    for (auto [entity, editor_id] : const_cast<engine::ecs::Registry&>(world_.registry).view<const EditorId>()) {
        if (editor_id.value == id) return entity;
    }
    return Entity::null();
}

std::uint32_t SceneEditor::id_of(Entity entity) const {
    const EditorId* id = entity.is_null() ? nullptr : world_.registry.try_get<EditorId>(entity);
    return id ? id->value : 0;
}

Entity SceneEditor::selected() const { return entity_of(selected_); }

EditResult SceneEditor::select(Entity entity) {
    if (entity.is_null()) {
        selected_ = 0;
        return {true, {}};
    }
    const std::uint32_t id = id_of(entity);
    if (id == 0) return refuse("that entity is not in the edited scene");
    selected_ = id;
    end_merge();
    return {true, {}};
}

Entity SceneEditor::find_named(const std::string& name) const {
    for (const auto& [entity, depth] : hierarchy()) {
        const auto* entity_name = world_.registry.try_get<engine::scene::Name>(entity);
        if (entity_name && entity_name->text == name) return entity;
    }
    return Entity::null();
}

EditResult SceneEditor::select_named(const std::string& name) {
    const Entity entity = find_named(name);
    return entity.is_null() ? refuse("no entity is named '" + name + "'") : select(entity);
}

std::string SceneEditor::selected_name() const {
    const Entity entity = selected();
    const auto* name = entity.is_null() ? nullptr : world_.registry.try_get<engine::scene::Name>(entity);
    return name ? name->text : std::string();
}

EntityState SceneEditor::capture(std::uint32_t id) const {
    EntityState state;
    state.id = id;
    const Entity entity = entity_of(id);
    if (entity.is_null()) {
        state.exists = false;
        return state;
    }
    const auto& registry = world_.registry;
    state.name = taken<engine::scene::Name>(registry, entity);
    state.transform = taken<Transform>(registry, entity);
    if (state.transform) state.parent = id_of(state.transform->parent);
    state.mesh = taken<engine::scene::MeshRef>(registry, entity);
    state.material = taken<engine::scene::MaterialRef>(registry, entity);
    state.light = taken<engine::scene::Light>(registry, entity);
    state.probe = taken<engine::scene::ReflectionProbe>(registry, entity);
    state.camera = taken<engine::scene::Camera>(registry, entity);
    state.decal = taken<engine::scene::Decal>(registry, entity);
    return state;
}

void SceneEditor::restore(const std::vector<EntityState>& states, const std::vector<MaterialChange>& materials,
                          bool after) {
    auto& registry = world_.registry;
    for (const MaterialChange& change : materials) {
        world_.materials.get(change.handle) = after ? change.after : change.before;
    }
    // Entities first (made or destroyed), then their parents, which may be among them.
    for (const EntityState& state : states) {
        Entity entity = entity_of(state.id);
        if (!state.exists) {
            if (!entity.is_null()) registry.destroy(entity);
            continue;
        }
        if (entity.is_null()) {
            entity = registry.create();
            registry.emplace<EditorId>(entity, EditorId{state.id});
        }
        put(registry, entity, state.name);
        put(registry, entity, state.transform);
        put(registry, entity, state.mesh);
        put(registry, entity, state.material);
        put(registry, entity, state.light);
        put(registry, entity, state.probe);
        put(registry, entity, state.camera);
        put(registry, entity, state.decal);
    }
    for (const EntityState& state : states) {
        if (!state.exists || !state.transform) continue;
        registry.get<Transform>(entity_of(state.id)).parent = entity_of(state.parent);
    }
}

std::vector<std::uint32_t> SceneEditor::subtree(std::uint32_t id) const {
    std::vector<std::uint32_t> ids{id};
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const Entity parent = entity_of(ids[i]);
        for (const auto& [entity, depth] : hierarchy()) {
            const Transform& transform = world_.registry.get<Transform>(entity);
            if (transform.parent == parent && !parent.is_null()) ids.push_back(id_of(entity));
        }
    }
    return ids;
}

std::vector<std::pair<Entity, int>> SceneEditor::hierarchy() const {
    auto& registry = const_cast<engine::ecs::Registry&>(world_.registry);
    std::map<std::uint32_t, std::vector<Entity>> children; // by the parent's index
    std::vector<Entity> roots;
    for (auto [entity, transform] : registry.view<const Transform>()) {
        if (transform.parent.is_null() || !registry.alive(transform.parent)) {
            roots.push_back(entity);
        } else {
            children[transform.parent.index].push_back(entity);
        }
    }
    const auto by_index = [](Entity a, Entity b) { return a.index < b.index; };
    std::sort(roots.begin(), roots.end(), by_index);
    for (auto& [parent, list] : children) std::sort(list.begin(), list.end(), by_index);
    std::vector<std::pair<Entity, int>> out;
    std::vector<std::pair<Entity, int>> stack;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root) stack.emplace_back(*root, 0);
    while (!stack.empty()) {
        const auto [entity, depth] = stack.back();
        stack.pop_back();
        out.emplace_back(entity, depth);
        const auto found = children.find(entity.index);
        if (found == children.end()) continue;
        for (auto child = found->second.rbegin(); child != found->second.rend(); ++child) {
            stack.emplace_back(*child, depth + 1);
        }
    }
    return out;
}

void SceneEditor::mark_stale(const std::vector<EntityState>& states) {
    auto& registry = world_.registry;
    // Where each state's mesh or light reaches in the world (a directional light: everywhere).
    std::vector<engine::scene::Bounds> reached;
    std::vector<std::uint32_t> probes_changed;
    for (const EntityState& state : states) {
        if (!state.exists || !state.transform) continue;
        const Entity parent = entity_of(state.parent);
        const glm::mat4 world = (parent.is_null() ? glm::mat4(1.0f) : world_matrix(registry, parent)) *
                                engine::scene::local_matrix(*state.transform);
        if (state.probe) probes_changed.push_back(state.id);
        if (state.mesh) reached.push_back(engine::scene::transform_bounds(state.mesh->local_bounds, world));
        if (state.light) {
            const glm::vec3 at = engine::scene::world_position(world);
            const float range =
                state.light->type == engine::scene::LightType::Directional ? 1.0e30f : state.light->range;
            reached.push_back({at - glm::vec3(range), at + glm::vec3(range)});
        }
    }
    for (auto [entity, probe, id] : registry.view<const engine::scene::ReflectionProbe, const EditorId>()) {
        if (probe.type != engine::scene::ProbeType::Baked) continue;
        const engine::scene::Bounds box = engine::scene::probe_bounds(probe, world_matrix(registry, entity));
        bool stale = std::find(probes_changed.begin(), probes_changed.end(), id.value) != probes_changed.end();
        for (const engine::scene::Bounds& bounds : reached) {
            stale = stale || (glm::all(glm::lessThanEqual(bounds.min, box.max)) &&
                              glm::all(glm::lessThanEqual(box.min, bounds.max)));
        }
        if (stale && std::find(stale_.begin(), stale_.end(), id.value) == stale_.end()) stale_.push_back(id.value);
    }
}

bool SceneEditor::probe_stale(Entity probe) const {
    return std::find(stale_.begin(), stale_.end(), id_of(probe)) != stale_.end();
}

std::vector<Entity> SceneEditor::stale_probes() const {
    std::vector<Entity> out;
    for (std::uint32_t id : stale_) {
        if (const Entity entity = entity_of(id); !entity.is_null()) out.push_back(entity);
    }
    return out;
}

EditResult SceneEditor::push(Command command) {
    // Both sides: a mesh moved out of a probe's box leaves it as stale as one moved in.
    mark_stale(command.before);
    mark_stale(command.after);
    if (!command.merge_key.empty() && merging_ && !done_.empty() && done_.back().merge_key == command.merge_key) {
        Command& last = done_.back();
        last.after = std::move(command.after);
        for (std::size_t i = 0; i < last.materials.size() && i < command.materials.size(); ++i) {
            last.materials[i].after = command.materials[i].after;
        }
        last.label = std::move(command.label);
    } else {
        done_.push_back(std::move(command));
    }
    merging_ = !done_.back().merge_key.empty();
    undone_.clear();
    dirty_ = true;
    return {true, {}};
}

void SceneEditor::end_merge() { merging_ = false; }

EditResult SceneEditor::set(const std::string& component, const std::string& field, const nlohmann::json& value,
                            bool merge) {
    const Entity entity = selected();
    if (entity.is_null()) return refuse("nothing is selected");
    Command command;
    command.label = component + "." + field + " = " + value.dump();
    if (merge) command.merge_key = std::to_string(selected_) + ":" + component + "." + field;
    if (component == "Material") {
        const auto* ref = world_.registry.try_get<engine::scene::MaterialRef>(entity);
        if (ref == nullptr || !world_.materials.contains(ref->material)) return refuse("the entity has no Material");
        MaterialChange change{ref->material, world_.materials.get(ref->material), {}};
        if (auto problem = write_field(world_, entity, component, field, value)) return refuse(*problem);
        change.after = world_.materials.get(ref->material);
        command.materials.push_back(change);
    } else {
        command.before.push_back(capture(selected_));
        if (auto problem = write_field(world_, entity, component, field, value)) return refuse(*problem);
        command.after.push_back(capture(selected_));
    }
    return push(std::move(command));
}

EditResult SceneEditor::rename(const std::string& name) { return set("Name", "text", name); }

EditResult SceneEditor::reparent(Entity parent) {
    const Entity entity = selected();
    if (entity.is_null()) return refuse("nothing is selected");
    const std::uint32_t parent_id = id_of(parent);
    if (!parent.is_null() && parent_id == 0) return refuse("the new parent is not in the edited scene");
    const std::vector<std::uint32_t> below = subtree(selected_);
    if (std::find(below.begin(), below.end(), parent_id) != below.end()) {
        return refuse("'" + selected_name() + "' cannot be parented to itself or one of its children");
    }
    auto& registry = world_.registry;
    // The local transform that keeps the world one: inverse(parent's world) * world.
    const glm::mat4 local = glm::inverse(parent.is_null() ? glm::mat4(1.0f) : world_matrix(registry, parent)) *
                            world_matrix(registry, entity);
    glm::vec3 scale, translation, skew;
    glm::quat rotation;
    glm::vec4 perspective;
    if (!glm::decompose(local, scale, rotation, translation, skew, perspective)) {
        return refuse("the transform under the new parent cannot be decomposed (a zero scale?)");
    }
    Command command;
    command.label = "reparent " + selected_name();
    command.before.push_back(capture(selected_));
    registry.get<Transform>(entity) = Transform{translation, glm::normalize(rotation), scale, parent};
    command.after.push_back(capture(selected_));
    end_merge();
    return push(std::move(command));
}

EditResult SceneEditor::create(const std::string& kind, const std::string& name, const glm::vec3& where) {
    if (std::find_if(std::begin(kCreatableKinds), std::end(kCreatableKinds),
                     [&](const char* k) { return kind == k; }) == std::end(kCreatableKinds)) {
        std::string known;
        for (const char* k : kCreatableKinds) known += (known.empty() ? "" : ", ") + std::string(k);
        return refuse("no kind '" + kind + "' to create (" + known + ")");
    }
    auto& registry = world_.registry;
    const Entity entity = registry.create();
    const std::uint32_t id = next_id();
    registry.emplace<EditorId>(entity, EditorId{id});
    registry.emplace<engine::scene::Name>(entity, engine::scene::Name{name.empty() ? kind : name});
    Transform transform;
    transform.position = where;
    // Lights and cameras face their -Z: a directional light and a spot look down, as Unity's do.
    if (kind == "directionalLight" || kind == "spotLight") {
        transform.rotation = glm::quat(glm::radians(glm::vec3(-50.0f, -30.0f, 0.0f)));
    }
    if (kind == "decal") transform.scale = glm::vec3(2.0f, 1.0f, 2.0f);
    registry.emplace<Transform>(entity, transform);
    if (kind == "pointLight" || kind == "spotLight" || kind == "directionalLight") {
        engine::scene::Light light;
        light.type = kind == "pointLight"  ? engine::scene::LightType::Point
                     : kind == "spotLight" ? engine::scene::LightType::Spot
                                           : engine::scene::LightType::Directional;
        light.range = kind == "spotLight" ? 8.0f : 5.0f;
        light.spot_angle_degrees = 45.0f;
        registry.emplace<engine::scene::Light>(entity, light);
    } else if (kind == "reflectionProbe") {
        registry.emplace<engine::scene::ReflectionProbe>(entity);
    } else if (kind == "decal") {
        registry.emplace<engine::scene::Decal>(entity);
    } else if (kind == "camera") {
        registry.emplace<engine::scene::Camera>(entity);
    } else if (kind == "cube" || kind == "sphere" || kind == "plane") {
        engine::geometry::MeshData data = kind == "cube"     ? engine::geometry::make_cube()
                                          : kind == "sphere" ? engine::geometry::make_uv_sphere()
                                                             : engine::geometry::make_plane(4.0f);
        const engine::scene::Bounds bounds{data.bounds_min, data.bounds_max};
        const engine::scene::MeshHandle mesh = world_.meshes.add(std::move(data));
        registry.emplace<engine::scene::MeshRef>(entity, engine::scene::MeshRef{mesh, bounds});
        registry.emplace<engine::scene::MaterialRef>(entity, engine::scene::MaterialRef{world_.materials.add({})});
    }
    Command command;
    command.label = "create " + kind;
    command.before.push_back({.id = id, .exists = false});
    command.after.push_back(capture(id));
    selected_ = id;
    end_merge();
    return push(std::move(command));
}

EditResult SceneEditor::duplicate() {
    if (selected().is_null()) return refuse("nothing is selected");
    Command command;
    command.label = "duplicate " + selected_name();
    std::map<std::uint32_t, std::uint32_t> copy_of;
    const std::vector<std::uint32_t> originals = subtree(selected_);
    for (std::uint32_t original : originals) copy_of[original] = next_id();
    for (std::uint32_t original : originals) {
        EntityState copy = capture(original);
        copy.id = copy_of[original];
        if (const auto parent = copy_of.find(copy.parent); parent != copy_of.end()) copy.parent = parent->second;
        if (original == selected_ && copy.name) copy.name->text += " (copy)";
        command.before.push_back({.id = copy.id, .exists = false});
        command.after.push_back(copy);
    }
    restore(command.after, {}, true);
    selected_ = copy_of[selected_];
    end_merge();
    return push(std::move(command));
}

EditResult SceneEditor::remove() {
    if (selected().is_null()) return refuse("nothing is selected");
    Command command;
    command.label = "delete " + selected_name();
    for (std::uint32_t id : subtree(selected_)) {
        if (entity_of(id) == world_.camera) return refuse("the view's camera cannot be deleted");
        command.before.push_back(capture(id));
        command.after.push_back({.id = id, .exists = false});
    }
    restore(command.after, {}, true);
    selected_ = 0;
    end_merge();
    return push(std::move(command));
}

EditResult SceneEditor::add_component(const std::string& component) {
    const Entity entity = selected();
    if (entity.is_null()) return refuse("nothing is selected");
    if (has_component(world_, entity, component)) return refuse("the entity already has a " + component);
    Command command;
    command.label = "add " + component;
    command.before.push_back(capture(selected_));
    auto& registry = world_.registry;
    if (component == "Light") {
        registry.emplace<engine::scene::Light>(entity);
    } else if (component == "ReflectionProbe") {
        registry.emplace<engine::scene::ReflectionProbe>(entity);
    } else if (component == "Camera") {
        registry.emplace<engine::scene::Camera>(entity);
    } else if (component == "Decal") {
        registry.emplace<engine::scene::Decal>(entity);
    } else {
        return refuse("a " + component + " cannot be added (Light, ReflectionProbe, Camera or Decal can)");
    }
    command.after.push_back(capture(selected_));
    end_merge();
    return push(std::move(command));
}

EditResult SceneEditor::remove_component(const std::string& component) {
    const Entity entity = selected();
    if (entity.is_null()) return refuse("nothing is selected");
    if (!has_component(world_, entity, component)) return refuse("the entity has no " + component);
    if (component == "Name" || component == "Transform") return refuse("every entity keeps its " + component);
    if (component == "Camera" && entity == world_.camera) return refuse("the view's camera keeps its Camera");
    Command command;
    command.label = "remove " + component;
    command.before.push_back(capture(selected_));
    EntityState after = command.before.back();
    if (component == "MeshRef" || component == "Material") {
        after.mesh.reset(); // a mesh without its material, or the reverse, draws nothing useful
        after.material.reset();
    }
    if (component == "Light") after.light.reset();
    if (component == "ReflectionProbe") after.probe.reset();
    if (component == "Camera") after.camera.reset();
    if (component == "Decal") after.decal.reset();
    command.after.push_back(after);
    restore(command.after, {}, true);
    end_merge();
    return push(std::move(command));
}

EditResult SceneEditor::undo() {
    if (done_.empty()) return refuse("nothing to undo");
    Command command = std::move(done_.back());
    done_.pop_back();
    restore(command.before, command.materials, false);
    mark_stale(command.before);
    mark_stale(command.after);
    // The selection stays where it still exists, else goes to what the undo brought back.
    if (entity_of(selected_).is_null()) {
        selected_ = !command.before.empty() && command.before.front().exists ? command.before.front().id : 0;
    }
    undone_.push_back(std::move(command));
    merging_ = false;
    dirty_ = true;
    return {true, {}};
}

EditResult SceneEditor::redo() {
    if (undone_.empty()) return refuse("nothing to redo");
    Command command = std::move(undone_.back());
    undone_.pop_back();
    restore(command.after, command.materials, true);
    mark_stale(command.before);
    mark_stale(command.after);
    done_.push_back(std::move(command));
    merging_ = false;
    dirty_ = true;
    return {true, {}};
}

} // namespace game::editor
