#include "editor/editor_panels.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

#include <imgui.h>

#include "builtin_scenes.hpp"
#include "editor/edit_script.hpp"
#include "editor/entity_fields.hpp"
#include "editor/gizmo.hpp"
#include "engine/scene/bounds.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

namespace game::editor {
namespace {

using nlohmann::json;

constexpr ImGuiWindowFlags kColumnFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;

void place(const PanelRect& rect) {
    ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height), ImGuiCond_Always);
}

// Logs a command the panel carried out, and keeps a refusal's reason for the panel to show.
void log_edit(const json& command, const EditResult& result, EditorPanelState& state, json& edits) {
    json entry = {{"command", command}, {"applied", result.applied}, {"from", "panel"}};
    if (!result.applied) entry["reason"] = result.reason;
    edits.push_back(entry);
    state.last_result = result.applied ? std::string() : result.reason;
}

// Runs a command as the script would, and logs it.
void run(SceneEditor& editor, SceneWorld& world, const json& command, glm::vec2 view_size, EditorPanelState& state,
         json& edits) {
    log_edit(command, run_edit(editor, world, command, view_size), state, edits);
}

std::string entity_label(const SceneWorld& world, const SceneEditor& editor, engine::ecs::Entity entity) {
    const auto* name = world.registry.try_get<engine::scene::Name>(entity);
    const std::string text = name && !name->text.empty() ? name->text : "(unnamed)";
    return text + "##" + std::to_string(editor.id_of(entity));
}

void hierarchy_panel(SceneEditor& editor, SceneWorld& world, const EditorLayout& layout, EditorPanelState& state,
                     json& edits) {
    place(layout.hierarchy);
    if (!ImGui::Begin("Hierarchy", nullptr, kColumnFlags)) {
        ImGui::End();
        return;
    }
    const glm::vec2 view_size(layout.view.width, layout.view.height);
    if (ImGui::Button("Create")) ImGui::OpenPopup("create");
    if (ImGui::BeginPopup("create")) {
        for (const char* kind : kCreatableKinds) {
            if (ImGui::MenuItem(kind)) run(editor, world, {{"op", "create"}, {"kind", kind}}, view_size, state, edits);
        }
        ImGui::EndPopup();
    }
    const bool selected = !editor.selected().is_null();
    ImGui::SameLine();
    ImGui::BeginDisabled(!selected);
    if (ImGui::Button("Duplicate")) run(editor, world, {{"op", "duplicate"}}, view_size, state, edits);
    ImGui::SameLine();
    if (ImGui::Button("Delete")) run(editor, world, {{"op", "delete"}}, view_size, state, edits);
    ImGui::EndDisabled();
    ImGui::BeginDisabled(!editor.can_undo());
    if (ImGui::Button("Undo")) run(editor, world, {{"op", "undo"}}, view_size, state, edits);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!editor.can_redo());
    if (ImGui::Button("Redo")) run(editor, world, {{"op", "redo"}}, view_size, state, edits);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Save"))
        run(editor, world, {{"op", "save"}, {"path", state.save_path.data()}}, view_size, state, edits);
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##save path", state.save_path.data(), state.save_path.size());
    if (!state.last_result.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", state.last_result.c_str());
    ImGui::Separator();
    // Drop an entity on another to make it its child (the world transform stays), on "(root)" to unparent.
    ImGui::Selectable("(root)", false);
    const auto drop_target = [&](engine::ecs::Entity parent) {
        if (!ImGui::BeginDragDropTarget()) return;
        if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload("entity")) {
            std::uint32_t dragged = 0;
            std::memcpy(&dragged, payload->Data, sizeof(dragged));
            // By the entity itself: names need not be unique.
            const auto* name = world.registry.try_get<engine::scene::Name>(parent);
            editor.select(editor.entity_of(dragged));
            log_edit({{"op", "reparent"}, {"parent", parent.is_null() || !name ? json(nullptr) : json(name->text)}},
                     editor.reparent(parent), state, edits);
        }
        ImGui::EndDragDropTarget();
    };
    drop_target(engine::ecs::Entity::null());
    ImGui::BeginChild("entities");
    for (const auto& [entity, depth] : editor.hierarchy()) {
        ImGui::Indent(12.0f * static_cast<float>(depth) + 1.0f);
        if (ImGui::Selectable(entity_label(world, editor, entity).c_str(), entity == editor.selected())) {
            editor.select(entity);
        }
        if (ImGui::BeginDragDropSource()) {
            const std::uint32_t id = editor.id_of(entity);
            ImGui::SetDragDropPayload("entity", &id, sizeof(id));
            ImGui::TextUnformatted(entity_label(world, editor, entity).c_str());
            ImGui::EndDragDropSource();
        }
        drop_target(entity);
        ImGui::Unindent(12.0f * static_cast<float>(depth) + 1.0f);
    }
    ImGui::EndChild();
    ImGui::End();
}

// One field's widget; an edit is a merged `set` while the widget is held, closed when let go.
void field_widget(SceneEditor& editor, SceneWorld& world, const FieldInfo& field, EditorPanelState& state,
                  json& edits) {
    const engine::ecs::Entity entity = editor.selected();
    const std::string component(field.component), name(field.name);
    const json value = read_field(world, entity, component, name);
    std::optional<json> edited;
    const float lo = static_cast<float>(field.min), hi = static_cast<float>(field.max);
    const float speed = std::clamp((hi - lo) / 500.0f, 0.001f, 0.05f);
    switch (field.type) {
        case FieldType::Number: {
            float v = value.get<float>();
            if (ImGui::DragFloat(name.c_str(), &v, speed, lo, hi)) edited = v;
            break;
        }
        case FieldType::Integer: {
            int v = value.get<int>();
            if (ImGui::DragInt(name.c_str(), &v, 1.0f, static_cast<int>(lo), static_cast<int>(hi))) edited = v;
            break;
        }
        case FieldType::Bool: {
            bool v = value.get<bool>();
            if (ImGui::Checkbox(name.c_str(), &v)) edited = v;
            break;
        }
        case FieldType::Vec2:
        case FieldType::Vec3:
        case FieldType::Color:
        case FieldType::Color4: {
            float v[4] = {};
            for (std::size_t i = 0; i < value.size() && i < 4; ++i) v[i] = value[i].get<float>();
            bool changed = false;
            if (field.type == FieldType::Color) changed = ImGui::ColorEdit3(name.c_str(), v, ImGuiColorEditFlags_Float);
            if (field.type == FieldType::Color4)
                changed = ImGui::ColorEdit4(name.c_str(), v, ImGuiColorEditFlags_Float);
            if (field.type == FieldType::Vec2) changed = ImGui::DragFloat2(name.c_str(), v, speed, lo, hi);
            if (field.type == FieldType::Vec3) changed = ImGui::DragFloat3(name.c_str(), v, speed, lo, hi);
            if (changed) edited = json(std::vector<float>(v, v + value.size()));
            break;
        }
        case FieldType::Choice: {
            const std::string current = value.get<std::string>();
            if (ImGui::BeginCombo(name.c_str(), current.c_str())) {
                for (std::string_view choice : field.choices) {
                    if (ImGui::Selectable(std::string(choice).c_str(), choice == current)) edited = std::string(choice);
                }
                ImGui::EndCombo();
            }
            break;
        }
        case FieldType::Texture: {
            int v = value.is_null() ? -1 : value.get<int>();
            if (ImGui::InputInt(name.c_str(), &v)) edited = v < 0 ? json(nullptr) : json(v);
            break;
        }
        case FieldType::Quat: // shown as Transform.rotationDegrees
        case FieldType::Text: // the Name field above the components
            break;
    }
    if (edited) {
        json command = {{"op", "set"}, {"component", component}, {"field", name}, {"value", *edited}, {"merge", true}};
        run(editor, world, command, {1.0f, 1.0f}, state, edits);
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) editor.end_merge();
}

void inspector_panel(SceneEditor& editor, SceneWorld& world, const EditorLayout& layout, EditorPanelState& state,
                     json& edits) {
    place(layout.inspector);
    if (!ImGui::Begin("Inspector", nullptr, kColumnFlags)) {
        ImGui::End();
        return;
    }
    const engine::ecs::Entity entity = editor.selected();
    if (entity.is_null()) {
        ImGui::TextDisabled("Nothing selected: click the view or the Hierarchy.");
        ImGui::End();
        return;
    }
    const std::uint32_t id = editor.id_of(entity);
    if (state.name_of != id) {
        state.name_of = id;
        std::snprintf(state.name.data(), state.name.size(), "%s", editor.selected_name().c_str());
    }
    if (ImGui::InputText("name", state.name.data(), state.name.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
        run(editor, world, {{"op", "rename"}, {"name", state.name.data()}}, {1.0f, 1.0f}, state, edits);
    }
    if (editor.probe_stale(entity)) {
        ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "baked probe out of date: the scene changed");
        ImGui::SameLine();
        if (ImGui::SmallButton("capture")) state.capture_requested = true;
    }
    std::string removed;
    for (std::string_view component : component_names()) {
        if (component == "Name" || !has_component(world, entity, component)) continue;
        ImGui::PushID(std::string(component).c_str());
        if (ImGui::CollapsingHeader(std::string(component).c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
            for (const FieldInfo& field : fields_of(component)) field_widget(editor, world, field, state, edits);
            if (component != "Transform" && ImGui::SmallButton("remove component")) removed = component;
        }
        ImGui::PopID();
    }
    if (!removed.empty()) {
        run(editor, world, {{"op", "removeComponent"}, {"component", removed}}, {1.0f, 1.0f}, state, edits);
    }
    if (ImGui::BeginCombo("add component", "")) {
        for (const char* component : {"Light", "ReflectionProbe", "Camera", "Decal"}) {
            if (!has_component(world, entity, component) && ImGui::Selectable(component)) {
                run(editor, world, {{"op", "addComponent"}, {"component", component}}, {1.0f, 1.0f}, state, edits);
            }
        }
        ImGui::EndCombo();
    }
    ImGui::End();
}

// Lines in the world drawn over the view (ImGui's background list: under the panels, over the scene).
class ViewLines {
public:
    ViewLines(const SceneWorld& world, const PanelRect& view) : view_(view) {
        const auto& registry = world.registry;
        const engine::scene::Camera& camera = registry.get<engine::scene::Camera>(world.camera);
        view_projection_ = engine::scene::projection_matrix(camera, view.width / view.height) *
                           engine::scene::view_matrix(registry.get<engine::scene::WorldTransform>(world.camera).matrix);
    }
    std::optional<ImVec2> project(const glm::vec3& point) const {
        const glm::vec4 clip = view_projection_ * glm::vec4(point, 1.0f);
        if (clip.w < 1.0e-3f) return std::nullopt; // behind the camera
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return ImVec2(view_.x + (ndc.x * 0.5f + 0.5f) * view_.width, view_.y + (ndc.y * 0.5f + 0.5f) * view_.height);
    }
    void line(const glm::vec3& a, const glm::vec3& b, ImU32 color, float thickness = 1.5f) const {
        const auto pa = project(a), pb = project(b);
        if (pa && pb) ImGui::GetBackgroundDrawList()->AddLine(*pa, *pb, color, thickness);
    }
    // The 12 edges of a box given by its 8 corners, corner i at bit pattern (x, y, z).
    void box(const std::array<glm::vec3, 8>& corners, ImU32 color) const {
        for (int i = 0; i < 8; ++i) {
            for (int bit : {1, 2, 4}) {
                if ((i & bit) == 0) line(corners[i], corners[i | bit], color);
            }
        }
    }
    void aligned_box(const glm::vec3& min, const glm::vec3& max, ImU32 color) const {
        std::array<glm::vec3, 8> corners;
        for (int i = 0; i < 8; ++i) corners[i] = {i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z};
        box(corners, color);
    }
    void circle(const glm::vec3& centre, const glm::vec3& u, const glm::vec3& v, float radius, ImU32 color) const {
        constexpr int kSegments = 48;
        for (int i = 0; i < kSegments; ++i) {
            const float a = glm::two_pi<float>() * float(i) / kSegments,
                        b = glm::two_pi<float>() * float(i + 1) / kSegments;
            line(centre + radius * (std::cos(a) * u + std::sin(a) * v),
                 centre + radius * (std::cos(b) * u + std::sin(b) * v), color);
        }
    }

private:
    PanelRect view_;
    glm::mat4 view_projection_{1.0f};
};

constexpr ImU32 kOutline = IM_COL32(255, 160, 40, 255);
constexpr ImU32 kVolume = IM_COL32(255, 230, 120, 220);
constexpr ImU32 kFaint = IM_COL32(255, 230, 120, 110);
constexpr ImU32 kAxisColors[3] = {IM_COL32(230, 60, 60, 255), IM_COL32(90, 210, 70, 255), IM_COL32(70, 120, 240, 255)};

// Unity's scene-view outlines of the selection: the mesh's bounds, a light's range (a spot's cone),
// a probe's box and its blend distance, a decal's box, a camera's frustum.
void outline_selection(const SceneWorld& world, engine::ecs::Entity entity, const ViewLines& lines) {
    const auto& registry = world.registry;
    const auto* world_transform = registry.try_get<engine::scene::WorldTransform>(entity);
    if (world_transform == nullptr) return;
    const glm::mat4& matrix = world_transform->matrix;
    const glm::vec3 position = engine::scene::world_position(matrix);
    if (const auto* mesh = registry.try_get<engine::scene::MeshRef>(entity)) {
        const engine::scene::Bounds bounds = engine::scene::transform_bounds(mesh->local_bounds, matrix);
        lines.aligned_box(bounds.min, bounds.max, kOutline);
    }
    if (const auto* light = registry.try_get<engine::scene::Light>(entity)) {
        const glm::vec3 forward = engine::scene::world_forward(matrix);
        const glm::vec3 right = glm::normalize(glm::vec3(matrix[0])), up = glm::normalize(glm::vec3(matrix[1]));
        if (light->type == engine::scene::LightType::Point) {
            lines.circle(position, {1, 0, 0}, {0, 1, 0}, light->range, kVolume);
            lines.circle(position, {1, 0, 0}, {0, 0, 1}, light->range, kVolume);
            lines.circle(position, {0, 1, 0}, {0, 0, 1}, light->range, kVolume);
        } else if (light->type == engine::scene::LightType::Spot) {
            const float radius = light->range * std::tan(glm::radians(light->spot_angle_degrees * 0.5f));
            const glm::vec3 end = position + forward * light->range;
            lines.circle(end, right, up, radius, kVolume);
            for (const glm::vec3& edge : {right, -right, up, -up}) lines.line(position, end + edge * radius, kVolume);
        } else {
            for (const glm::vec3& offset : {glm::vec3(0.0f), right * 0.3f, -right * 0.3f, up * 0.3f, -up * 0.3f}) {
                lines.line(position + offset, position + offset + forward * 2.0f, kVolume);
            }
        }
    }
    if (const auto* probe = registry.try_get<engine::scene::ReflectionProbe>(entity)) {
        const glm::vec3 centre = position + probe->center_offset;
        lines.aligned_box(centre - probe->box_size * 0.5f, centre + probe->box_size * 0.5f, kVolume);
        const glm::vec3 blend(probe->blend_distance);
        lines.aligned_box(centre - probe->box_size * 0.5f - blend, centre + probe->box_size * 0.5f + blend, kFaint);
    }
    if (registry.has<engine::scene::Decal>(entity)) {
        std::array<glm::vec3, 8> corners;
        for (int i = 0; i < 8; ++i) {
            const glm::vec4 local(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f, 1.0f);
            corners[i] = glm::vec3(matrix * local);
        }
        lines.box(corners, kVolume);
    }
    if (const auto* camera = registry.try_get<engine::scene::Camera>(entity); camera && entity != world.camera) {
        // Its frustum to a few units (the far plane would leave the view), at the view's aspect.
        const glm::mat4 to_world =
            glm::inverse(engine::scene::projection_matrix(*camera, 16.0f / 9.0f) * engine::scene::view_matrix(matrix));
        std::array<glm::vec3, 8> corners;
        for (int i = 0; i < 8; ++i) {
            const glm::vec4 clip(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : 0.0f, 1.0f);
            const glm::vec4 point = to_world * clip;
            corners[i] = glm::vec3(point) / point.w;
        }
        for (int i = 4; i < 8; ++i) corners[i] = corners[i - 4] + glm::normalize(corners[i] - corners[i - 4]) * 3.0f;
        lines.box(corners, kVolume);
    }
}

// The handles' axes in the world: the world's, or the selection's own (local, and always for scale).
std::array<glm::vec3, 3> handle_axes(const glm::mat4& matrix, bool local) {
    std::array<glm::vec3, 3> axes;
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 world_axis(0.0f);
        world_axis[axis] = 1.0f;
        axes[axis] = local ? glm::normalize(glm::vec3(matrix[axis])) : world_axis;
    }
    return axes;
}

// The handles of a mode: move (W) and scale (T) an axis each, ending in a square; rotate (E) a
// circle about each axis. Long in proportion to the selection's distance, so they keep their size
// on screen. Returns their length.
float draw_handles(int mode, const glm::vec3& position, const std::array<glm::vec3, 3>& axes, float length,
                   const ViewLines& lines) {
    for (int axis = 0; axis < 3; ++axis) {
        if (mode == 1) {
            lines.circle(position, axes[(axis + 1) % 3], axes[(axis + 2) % 3], length, kAxisColors[axis]);
            continue;
        }
        const glm::vec3 end = position + axes[axis] * length;
        lines.line(position, end, kAxisColors[axis], 3.0f);
        if (const auto shown = lines.project(end)) {
            const float half = mode == 2 ? 5.0f : 4.0f;
            ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(shown->x - half, shown->y - half),
                                                          ImVec2(shown->x + half, shown->y + half), kAxisColors[axis]);
        }
    }
    return length;
}

// Which handle the cursor is on (within 8 pixels), or -1.
int handle_under(int mode, ImVec2 cursor, const glm::vec3& position, const std::array<glm::vec3, 3>& axes, float length,
                 const ViewLines& lines);

float distance_to_segment(ImVec2 p, ImVec2 a, ImVec2 b) {
    const glm::vec2 ab(b.x - a.x, b.y - a.y), ap(p.x - a.x, p.y - a.y);
    const float t = std::clamp(glm::dot(ap, ab) / std::max(glm::dot(ab, ab), 1e-6f), 0.0f, 1.0f);
    return glm::length(ap - ab * t);
}

int handle_under(int mode, ImVec2 cursor, const glm::vec3& position, const std::array<glm::vec3, 3>& axes, float length,
                 const ViewLines& lines) {
    for (int axis = 0; axis < 3; ++axis) {
        if (mode == 1) {
            // The circle's outline, as the drawn segments.
            const glm::vec3 u = axes[(axis + 1) % 3], v = axes[(axis + 2) % 3];
            for (int i = 0; i < 48; ++i) {
                const float a = glm::two_pi<float>() * float(i) / 48.0f,
                            b = glm::two_pi<float>() * float(i + 1) / 48.0f;
                const auto pa = lines.project(position + length * (std::cos(a) * u + std::sin(a) * v));
                const auto pb = lines.project(position + length * (std::cos(b) * u + std::sin(b) * v));
                if (pa && pb && distance_to_segment(cursor, *pa, *pb) < 8.0f) return axis;
            }
            continue;
        }
        const auto origin = lines.project(position), end = lines.project(position + axes[axis] * length);
        if (origin && end && distance_to_segment(cursor, *origin, *end) < 8.0f) return axis;
    }
    return -1;
}

} // namespace

void release_window_input(EditorPanelState& state) {
    ImGuiIO& io = ImGui::GetIO();
    for (int key : state.injected_keys) io.KeysDown[key] = false;
    state.injected_keys.clear();
    if (state.injected_modifiers) io.KeyCtrl = io.KeyShift = false;
    state.injected_modifiers = false;
}

std::string inject_window_input(EditorPanelState& state, const json& command) {
    ImGuiIO& io = ImGui::GetIO();
    if (command["op"] == "click") {
        // Pressed this frame; the window's own (released) button state comes back the next.
        io.MousePos = ImVec2(command["pixel"][0].get<float>(), command["pixel"][1].get<float>());
        io.MouseDown[ImGuiMouseButton_Left] = true;
        return {};
    }
    // "ctrl+shift+z": modifiers, then one letter (GLFW's key code for a letter is its capital).
    std::string keys = command["keys"].get<std::string>();
    for (char& c : keys) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto take = [&](const std::string& modifier) {
        const bool has = keys.rfind(modifier + "+", 0) == 0;
        if (has) keys.erase(0, modifier.size() + 1);
        return has;
    };
    bool ctrl = false, shift = false;
    for (bool more = true; more;) {
        more = false;
        if (take("ctrl")) more = ctrl = true;
        if (take("shift")) more = shift = true;
    }
    if (keys.size() != 1 || keys[0] < 'a' || keys[0] > 'z') {
        return "\"key\": \"keys\" must be modifiers and a letter, as \"ctrl+shift+z\", got " + command["keys"].dump();
    }
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    state.injected_modifiers = true;
    const int key = std::toupper(keys[0]);
    io.KeysDown[key] = true;
    state.injected_keys.push_back(key);
    return {};
}

EditorLayout editor_layout(float width, float height, bool panels_shown) {
    EditorLayout layout;
    if (!panels_shown) {
        layout.view = {0.0f, 0.0f, width, height};
        return layout;
    }
    // Columns of 300 and 360 pixels, narrower in a small window so the view keeps half of it.
    const float scale = std::min(1.0f, width * 0.5f / 660.0f);
    const float left = std::floor(300.0f * scale), right = std::floor(360.0f * scale);
    const float split_left = std::floor(height * 0.5f), split_right = std::floor(height * 0.45f);
    const float stats_height = std::floor(height * 0.25f);
    layout.hierarchy = {0.0f, 0.0f, left, split_left};
    layout.demo = {0.0f, split_left, left, height - split_left};
    layout.inspector = {width - right, 0.0f, right, split_right};
    layout.stats = {width - right, split_right, right, stats_height};
    layout.frame_debugger = {width - right, split_right + stats_height, right, height - split_right - stats_height};
    layout.view = {left, 0.0f, std::max(1.0f, width - left - right), height};
    return layout;
}

void draw_editor_panels(SceneEditor& editor, SceneWorld& world, const EditorLayout& layout, EditorPanelState& state,
                        json& edits) {
    if (state.save_path[0] == '\0')
        std::snprintf(state.save_path.data(), state.save_path.size(), "%s", "scene-edited.gltf");
    hierarchy_panel(editor, world, layout, state, edits);
    inspector_panel(editor, world, layout, state, edits);

    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 view_size(layout.view.width, layout.view.height);
    const ViewLines lines(world, layout.view);
    const engine::ecs::Entity selected = editor.selected();
    // W move, E rotate, T scale (R stays the demo's reflections switch); X: world or local axes.
    if (!io.WantCaptureKeyboard && !io.KeyCtrl && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        if (ImGui::IsKeyPressed('W', false)) state.handle_mode = 0;
        if (ImGui::IsKeyPressed('E', false)) state.handle_mode = 1;
        if (ImGui::IsKeyPressed('T', false)) state.handle_mode = 2;
        if (ImGui::IsKeyPressed('X', false)) state.local_handles = !state.local_handles;
    }
    const bool has_handles = !selected.is_null() && world.registry.has<engine::scene::WorldTransform>(selected);
    glm::vec3 position(0.0f);
    std::array<glm::vec3, 3> axes{};
    float length = 1.0f;
    if (has_handles) {
        const glm::mat4& matrix = world.registry.get<engine::scene::WorldTransform>(selected).matrix;
        outline_selection(world, selected, lines);
        position = engine::scene::world_position(matrix);
        axes = handle_axes(matrix, state.local_handles || state.handle_mode == 2);
        const glm::vec3 eye =
            engine::scene::world_position(world.registry.get<engine::scene::WorldTransform>(world.camera).matrix);
        length = draw_handles(state.handle_mode, position, axes, 0.15f * glm::distance(position, eye), lines);
    }
    const glm::vec2 mouse(io.MousePos.x - layout.view.x, io.MousePos.y - layout.view.y);
    const bool in_view = mouse.x >= 0 && mouse.y >= 0 && mouse.x < view_size.x && mouse.y < view_size.y;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse && in_view) {
        // A press on a handle starts a drag; anywhere else it picks.
        state.drag_axis =
            has_handles ? handle_under(state.handle_mode, io.MousePos, position, axes, length, lines) : -1;
        if (state.drag_axis >= 0) {
            state.drag_from = mouse;
        } else {
            run(editor, world, {{"op", "pick"}, {"pixel", {mouse.x, mouse.y}}}, view_size, state, edits);
        }
    }
    if (state.drag_axis >= 0 && has_handles && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (mouse != state.drag_from) {
            const glm::vec3 axis = axes[state.drag_axis];
            const Ray from = ray_through_pixel(world, state.drag_from, view_size);
            const Ray to = ray_through_pixel(world, mouse, view_size);
            bool moved = false;
            if (state.handle_mode == 0) {
                // Ctrl snaps to quarter units, as Unity's increment snapping; the start advances
                // only once a step was taken, so slow moves still add up.
                const float snap = io.KeyCtrl ? 0.25f : 0.0f;
                const glm::vec3 before = world.registry.get<engine::scene::Transform>(selected).position;
                moved = drag_along_axis(editor, world, axis, state.drag_from, mouse, view_size, snap).applied &&
                        world.registry.get<engine::scene::Transform>(selected).position != before;
            } else if (state.handle_mode == 1) {
                // Ctrl snaps to 15 degrees.
                if (const std::optional<float> angle = angle_on_plane(from, to, position, axis)) {
                    const float step = glm::radians(15.0f);
                    const float turned = io.KeyCtrl ? std::round(*angle / step) * step : *angle;
                    moved = turned != 0.0f &&
                            rotate_selection(editor, world, state.drag_axis, state.local_handles, turned).applied;
                }
            } else {
                const std::optional<float> t0 = along_axis(from, position, axis);
                const std::optional<float> t1 = along_axis(to, position, axis);
                if (t0 && t1 && std::abs(*t0) > 1.0e-3f * length) {
                    moved = scale_selection(editor, state.drag_axis, *t1 / *t0, world).applied;
                }
            }
            if (moved) {
                engine::scene::update_world_transforms(world.registry);
                state.drag_from = mouse;
            }
        }
    } else if (state.drag_axis >= 0) {
        // Let go: the drag is one command.
        editor.end_merge();
        const char* ops[] = {"drag", "rotate", "scale"};
        edits.push_back(
            {{"command", {{"op", ops[state.handle_mode]}, {"axis", std::string(1, char('x' + state.drag_axis))}}},
             {"applied", true},
             {"from", "panel"}});
        state.drag_axis = -1;
    }
    // Unity's keys: Ctrl+Z undo, Ctrl+Shift+Z redo, Ctrl+S save (GLFW's key codes are the letters').
    if (io.KeyCtrl && !io.WantTextInput) {
        if (ImGui::IsKeyPressed('Z', false)) {
            run(editor, world, {{"op", io.KeyShift ? "redo" : "undo"}}, view_size, state, edits);
        }
        if (ImGui::IsKeyPressed('S', false)) {
            run(editor, world, {{"op", "save"}, {"path", state.save_path.data()}}, view_size, state, edits);
        }
    }
}

} // namespace game::editor
