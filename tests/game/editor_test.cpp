// The scene editor's model without a device: fields refuse what is out of range, every command
// undoes exactly, reparenting keeps the world transform, picking finds the frontmost mesh, a
// saved world instantiates back to the same entities, and bad scripts name where they are bad.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "builtin_scenes.hpp"
#include "editor/edit_script.hpp"
#include "editor/entity_fields.hpp"
#include "editor/gizmo.hpp"
#include "editor/picking.hpp"
#include "editor/scene_editor.hpp"
#include "editor/scene_file.hpp"
#include "engine/assets/scene_instantiate.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/bounds.hpp"
#include "engine/scene/transform_system.hpp"

namespace {

using game::editor::EntityState;
using game::editor::SceneEditor;
using nlohmann::json;

std::unique_ptr<game::SceneWorld> demo_world() {
    auto world = game::make_builtin_scene("demo");
    engine::scene::update_world_transforms(world->registry);
    return world;
}

// Every field of every component the entity has.
json fields_json(const game::SceneWorld& world, engine::ecs::Entity entity) {
    json out = json::object();
    for (std::string_view component : game::editor::component_names()) {
        if (!game::editor::has_component(world, entity, component)) continue;
        for (const auto& field : game::editor::fields_of(component)) {
            out[std::string(component)][std::string(field.name)] =
                game::editor::read_field(world, entity, component, field.name);
        }
    }
    return out;
}

// Every component of every entity, by EditorId, for "exactly as before" comparisons.
std::string scene_state(const game::SceneWorld& world, const SceneEditor& editor) {
    json out = json::object();
    for (const auto& [entity, depth] : editor.hierarchy()) {
        json entity_json = fields_json(world, entity);
        entity_json["parent"] = editor.id_of(world.registry.get<engine::scene::Transform>(entity).parent);
        entity_json["depth"] = depth;
        out[std::to_string(editor.id_of(entity))] = entity_json;
    }
    return out.dump();
}

// Where the world's camera shows a point, in pixels of a view `size` large (the centre of a pixel
// at its integer coordinates, as ray_through_pixel takes them).
auto pixel_function(const game::SceneWorld& world, glm::vec2 size) {
    const auto& camera = world.registry.get<engine::scene::Camera>(world.camera);
    const glm::mat4 view_projection =
        engine::scene::projection_matrix(camera, size.x / size.y) *
        engine::scene::view_matrix(world.registry.get<engine::scene::WorldTransform>(world.camera).matrix);
    return [view_projection, size](glm::vec3 point) {
        const glm::vec4 clip = view_projection * glm::vec4(point, 1.0f);
        return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size - 0.5f;
    };
}

TEST(EditorFields, RefusesInvalidValuesAndChangesNothing) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.create("spotLight", "Spot", glm::vec3(0.0f, 3.0f, 0.0f)));
    const std::string before = scene_state(*world, editor);
    const std::size_t commands = editor.history().size();
    struct Bad {
        const char* component;
        const char* field;
        json value;
        const char* reason;
    };
    for (const Bad& bad : std::vector<Bad>{
             {"Light", "range", -1.0, "Light.range must be > 0"},
             {"Light", "range", json(std::nan("")), "Light.range must be finite, got NaN"},
             {"Light", "spotAngle", 0.0, "Light.spotAngle must be > 0"},
             {"Light", "intensity", "bright", "Light.intensity must be a number"},
             {"Light", "type", "area", "Light.type must be one of directional, point, spot"},
             {"Light", "color", json::array({1, 1}), "Light.color must be an array of 3 numbers"},
             {"Light", "wattage", 60, "Light has no field 'wattage'"},
             {"Transform", "scale", json::array({1, 0, 1}), "Transform.scale must not be 0"},
             {"Transform", "position", json::array({0, std::nan(""), 0}), "Transform.position must be finite"},
             {"ReflectionProbe", "blendDistance", 1.0, "the entity has no ReflectionProbe"},
             {"Gizmo", "size", 1.0, "no component 'Gizmo'"},
         }) {
        const game::editor::EditResult result = editor.set(bad.component, bad.field, bad.value);
        EXPECT_FALSE(result.applied) << bad.component << "." << bad.field;
        EXPECT_NE(result.reason.find(bad.reason), std::string::npos) << result.reason;
    }
    EXPECT_EQ(scene_state(*world, editor), before);
    EXPECT_EQ(editor.history().size(), commands);
    // And a valid one applies.
    ASSERT_TRUE(editor.set("Light", "range", 6.0));
    EXPECT_EQ(game::editor::read_field(*world, editor.selected(), "Light", "range"), 6.0);
}

TEST(EditorFields, EveryFieldReadsBackWhatItWrote) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.select_named("gold sphere"));
    const auto entity = editor.selected();
    for (std::string_view component : game::editor::component_names()) {
        if (!game::editor::has_component(*world, entity, component)) continue;
        for (const auto& field : game::editor::fields_of(component)) {
            // Writing a field's own value back is accepted and changes nothing.
            const json value = game::editor::read_field(*world, entity, component, field.name);
            EXPECT_FALSE(game::editor::write_field(*world, entity, component, field.name, value).has_value())
                << component << "." << field.name << " = " << value;
        }
    }
}

TEST(EditorUndo, RestoresExactlyAndMergesADrag) {
    auto world = demo_world();
    SceneEditor editor(*world);
    const std::string original = scene_state(*world, editor);
    ASSERT_TRUE(editor.select_named("red cube"));
    // A drag: many merged edits of one field, one command.
    for (int step = 1; step <= 10; ++step) {
        ASSERT_TRUE(editor.set("Transform", "position", json::array({-2.5, 0.5 + 0.1 * step, 0.0}), true));
    }
    editor.end_merge();
    EXPECT_EQ(editor.history().size(), 1u);
    ASSERT_TRUE(editor.set("Material", "smoothness", 0.9));
    ASSERT_TRUE(editor.rename("crimson cube"));
    ASSERT_TRUE(editor.create("pointLight", "Fill", glm::vec3(0.0f, 2.0f, 0.0f)));
    ASSERT_TRUE(editor.select_named("green cube"));
    ASSERT_TRUE(editor.remove());
    EXPECT_EQ(editor.history().size(), 5u);
    const std::string edited = scene_state(*world, editor);
    EXPECT_NE(edited, original);
    while (editor.can_undo()) ASSERT_TRUE(editor.undo());
    EXPECT_EQ(scene_state(*world, editor), original);
    while (editor.can_redo()) ASSERT_TRUE(editor.redo());
    EXPECT_EQ(scene_state(*world, editor), edited);
    EXPECT_FALSE(editor.redo().applied);
}

TEST(EditorUndo, DeleteTakesTheChildrenAndUndoBringsThemBackUnderTheirParent) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.select_named("stone 1"));
    const auto stone = editor.selected();
    ASSERT_TRUE(editor.select_named("blue cube"));
    const auto cube = editor.selected();
    ASSERT_TRUE(editor.select(stone));
    ASSERT_TRUE(editor.reparent(cube));
    const std::string before = scene_state(*world, editor);
    ASSERT_TRUE(editor.select(cube));
    ASSERT_TRUE(editor.remove());
    EXPECT_FALSE(world->registry.alive(cube));
    EXPECT_FALSE(world->registry.alive(stone));
    ASSERT_TRUE(editor.undo());
    EXPECT_EQ(scene_state(*world, editor), before); // the stone's parent is the cube again (a new handle)
    // The camera the view renders from is never deleted.
    ASSERT_TRUE(editor.select(world->camera));
    EXPECT_EQ(editor.remove().reason, "the view's camera cannot be deleted");
}

TEST(EditorReparent, KeepsTheWorldTransform) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.select_named("green cube"));
    const auto parent = editor.selected();
    // A turned, scaled parent, so the local transform must change for the world one to stay.
    ASSERT_TRUE(editor.set("Transform", "rotationDegrees", json::array({0, 35, 0})));
    ASSERT_TRUE(editor.set("Transform", "scale", json::array({2, 2, 2})));
    ASSERT_TRUE(editor.select_named("gold sphere"));
    const auto child = editor.selected();
    engine::scene::update_world_transforms(world->registry);
    const glm::mat4 before = world->registry.get<engine::scene::WorldTransform>(child).matrix;
    ASSERT_TRUE(editor.reparent(parent));
    EXPECT_EQ(world->registry.get<engine::scene::Transform>(child).parent, parent);
    engine::scene::update_world_transforms(world->registry);
    const glm::mat4 after = world->registry.get<engine::scene::WorldTransform>(child).matrix;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(after[c][r], before[c][r], 1e-5f) << c << "," << r;
    }
    // Back to a root: the same world transform again.
    ASSERT_TRUE(editor.reparent(engine::ecs::Entity::null()));
    engine::scene::update_world_transforms(world->registry);
    EXPECT_NEAR(world->registry.get<engine::scene::WorldTransform>(child).matrix[3][0], before[3][0], 1e-5f);
    // A parent under its own child is a loop.
    ASSERT_TRUE(editor.select(parent));
    ASSERT_TRUE(editor.select(child));
    ASSERT_TRUE(editor.reparent(parent));
    ASSERT_TRUE(editor.select(parent));
    EXPECT_FALSE(editor.reparent(child).applied);
}

TEST(EditorDuplicate, CopiesWithNewIdsAndUndoRemovesThem) {
    auto world = demo_world();
    SceneEditor editor(*world);
    const std::size_t entities = editor.hierarchy().size();
    ASSERT_TRUE(editor.select_named("gold sphere"));
    const std::uint32_t original = editor.id_of(editor.selected());
    ASSERT_TRUE(editor.duplicate());
    EXPECT_EQ(editor.selected_name(), "gold sphere (copy)");
    EXPECT_NE(editor.id_of(editor.selected()), original);
    EXPECT_EQ(editor.hierarchy().size(), entities + 1);
    ASSERT_TRUE(editor.undo());
    EXPECT_EQ(editor.hierarchy().size(), entities);
}

TEST(EditorPicking, TheFrontmostMeshUnderThePixelAndNothingForTheSky) {
    auto world = demo_world();
    SceneEditor editor(*world);
    const glm::vec2 size(320.0f, 180.0f);
    const auto pixel_of = pixel_function(*world, size);
    // The green cube's centre (0, 0.75, 1): the cube, not the floor behind it.
    const glm::vec3 centre(0.0f, 0.75f, 1.0f);
    const game::editor::Ray ray = game::editor::ray_through_pixel(*world, pixel_of(centre), size);
    EXPECT_LT(glm::distance(ray.origin + ray.direction * glm::distance(ray.origin, centre), centre), 1e-3f);
    const auto hit = game::editor::pick(*world, ray);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(world->registry.get<engine::scene::Name>(hit->entity).text, "green cube");
    // The ray stops where it enters the cube: in front of the centre, on the cube's surface.
    EXPECT_LT(hit->distance, glm::distance(ray.origin, centre));
    // In the cube's own space (it is turned), the point lies on a face of its box.
    const auto& box = world->registry.get<engine::scene::MeshRef>(hit->entity).local_bounds;
    const glm::vec3 local =
        glm::vec3(glm::inverse(world->registry.get<engine::scene::WorldTransform>(hit->entity).matrix) *
                  glm::vec4(hit->point, 1.0f));
    const glm::vec3 inside = glm::abs(local - (box.min + box.max) * 0.5f) - (box.max - box.min) * 0.5f;
    EXPECT_NEAR(std::max({inside.x, inside.y, inside.z}), 0.0f, 1e-4f);
    // The top row of the view is sky.
    EXPECT_FALSE(game::editor::pick(*world, game::editor::ray_through_pixel(*world, {160.0f, 0.0f}, size)));
    // Through the script: pick selects, and a sky pixel selects nothing.
    ASSERT_TRUE(game::editor::run_edit(editor, *world, {{"op", "pick"}, {"pixel", {160, 0}}}, size));
    EXPECT_TRUE(editor.selected().is_null());
    EXPECT_FALSE(game::editor::run_edit(editor, *world, {{"op", "pick"}, {"pixel", {400, 0}}}, size).applied);
}

// A drag of the move handle from the pixel of the cube's centre to the pixel of a point 1.5 along
// x moves the cube by 1.5 along x: the cursor's ray meets the axis there.
TEST(EditorGizmo, ADragMovesByTheWorldDistanceTheCursorsRaySays) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.select_named("green cube"));
    const glm::vec2 size(320.0f, 180.0f);
    const auto pixel_of = pixel_function(*world, size);
    const glm::vec3 start(0.0f, 0.75f, 1.0f);
    const auto position = [&] { return world->registry.get<engine::scene::Transform>(editor.selected()).position; };
    const json drag = {
        {"op", "drag"},
        {"axis", "x"},
        {"from", {pixel_of(start).x, pixel_of(start).y}},
        {"to", {pixel_of(start + glm::vec3(1.5f, 0.0f, 0.0f)).x, pixel_of(start + glm::vec3(1.5f, 0.0f, 0.0f)).y}}};
    ASSERT_TRUE(game::editor::run_edit(editor, *world, drag, size));
    EXPECT_NEAR(position().x, 1.5f, 1e-3f);
    EXPECT_NEAR(position().y, 0.75f, 1e-5f);
    EXPECT_NEAR(position().z, 1.0f, 1e-5f);
    // Up by 0.6 with a snap of 0.25: 0.5.
    engine::scene::update_world_transforms(world->registry);
    const glm::vec3 moved = position();
    const json up = {
        {"op", "drag"},
        {"axis", "y"},
        {"from", {pixel_of(moved).x, pixel_of(moved).y}},
        {"to", {pixel_of(moved + glm::vec3(0.0f, 0.6f, 0.0f)).x, pixel_of(moved + glm::vec3(0.0f, 0.6f, 0.0f)).y}},
        {"snap", 0.25}};
    ASSERT_TRUE(game::editor::run_edit(editor, *world, up, size));
    EXPECT_NEAR(position().y, 0.75f + 0.5f, 1e-5f);
    // Each drag is one command: two undos give the start back.
    ASSERT_TRUE(editor.undo());
    ASSERT_TRUE(editor.undo());
    EXPECT_EQ(position(), start);
    EXPECT_FALSE(
        game::editor::run_edit(editor, *world, {{"op", "drag"}, {"axis", "w"}, {"from", {0, 0}}, {"to", {1, 1}}}, size)
            .applied);
}

// The rotate handle turns by the angle the cursor's rays sweep on the handle's plane, about the
// world axis whatever the parent; the scale handle multiplies the selection's own axis.
TEST(EditorGizmo, RotateAndScaleFollowTheCursor) {
    auto world = demo_world();
    SceneEditor editor(*world);
    const glm::vec2 size(320.0f, 180.0f);
    const auto pixel_of = pixel_function(*world, size);
    const glm::vec3 centre(1.4f, 0.6f, 2.4f); // the gold sphere
    const auto ray = [&](glm::vec3 p) { return game::editor::ray_through_pixel(*world, pixel_of(p), size); };
    // From +x of the centre to +z of it, about +y: a quarter turn, clockwise seen from above.
    const auto angle = game::editor::angle_on_plane(ray(centre + glm::vec3(1, 0, 0)), ray(centre + glm::vec3(0, 0, 1)),
                                                    centre, glm::vec3(0, 1, 0));
    ASSERT_TRUE(angle.has_value());
    EXPECT_NEAR(*angle, -glm::half_pi<float>(), 1e-3f);
    // Under a turned parent, a world turn still turns the world axes.
    ASSERT_TRUE(editor.select_named("green cube")); // turned 30 degrees about y
    const auto parent = editor.selected();
    ASSERT_TRUE(editor.select_named("gold sphere"));
    ASSERT_TRUE(editor.reparent(parent));
    engine::scene::update_world_transforms(world->registry);
    const glm::mat4 before = world->registry.get<engine::scene::WorldTransform>(editor.selected()).matrix;
    ASSERT_TRUE(game::editor::rotate_selection(editor, *world, 1, false, glm::half_pi<float>()));
    engine::scene::update_world_transforms(world->registry);
    const glm::mat4 after = world->registry.get<engine::scene::WorldTransform>(editor.selected()).matrix;
    const glm::vec3 expected = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 1, 0)) * glm::vec3(before[0]);
    EXPECT_LT(glm::distance(glm::vec3(after[0]), expected), 1e-4f);
    EXPECT_LT(glm::distance(glm::vec3(after[3]), glm::vec3(before[3])), 1e-5f); // it turns in place
    const glm::vec3 scale = world->registry.get<engine::scene::Transform>(editor.selected()).scale;
    ASSERT_TRUE(game::editor::scale_selection(editor, 0, 2.0f, *world));
    EXPECT_EQ(world->registry.get<engine::scene::Transform>(editor.selected()).scale, scale * glm::vec3(2, 1, 1));
    EXPECT_FALSE(game::editor::scale_selection(editor, 0, 0.0f, *world).applied);
}

// A baked probe's capture goes out of date when a mesh or light reaching into its box changes (or
// the probe itself); an edit elsewhere does not touch it, and a realtime probe never is.
TEST(EditorProbes, EditsInsideABakedProbesBoxMarkItStale) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.create("reflectionProbe", "Red corner", glm::vec3(-2.5f, 1.0f, 0.0f)));
    const auto baked = editor.selected();
    ASSERT_TRUE(editor.set("ReflectionProbe", "boxSize", json::array({2, 2, 2})));
    ASSERT_TRUE(editor.set("ReflectionProbe", "blendDistance", 0.0));
    ASSERT_TRUE(editor.create("reflectionProbe", "Live", glm::vec3(-2.5f, 1.0f, 0.0f)));
    const auto realtime = editor.selected();
    ASSERT_TRUE(editor.set("ReflectionProbe", "type", "realtime"));
    EXPECT_TRUE(editor.probe_stale(baked)); // its own box changed
    editor.mark_probes_captured();
    engine::scene::update_world_transforms(world->registry);
    // The blue cube (x 2.5) is far from the box (x -3.5 .. -1.5).
    ASSERT_TRUE(editor.select_named("blue cube"));
    ASSERT_TRUE(editor.set("Transform", "position", json::array({2.5, 1.5, -0.5})));
    EXPECT_FALSE(editor.probe_stale(baked));
    // The red cube sits inside it.
    ASSERT_TRUE(editor.select_named("red cube"));
    ASSERT_TRUE(editor.set("MeshRef", "castShadows", false));
    EXPECT_TRUE(editor.probe_stale(baked));
    EXPECT_FALSE(editor.probe_stale(realtime));
    EXPECT_EQ(editor.stale_probes(), std::vector<engine::ecs::Entity>{baked});
    editor.mark_probes_captured();
    // Undo changes the scene again, so it marks the probe too.
    ASSERT_TRUE(editor.undo());
    EXPECT_TRUE(editor.probe_stale(baked));
}

TEST(EditorSave, AWorldSavedInstantiatesToTheSameEntities) {
    auto world = demo_world();
    SceneEditor editor(*world);
    ASSERT_TRUE(editor.select_named("stone 3"));
    ASSERT_TRUE(editor.set("MeshRef", "castShadows", false));
    ASSERT_TRUE(editor.create("reflectionProbe", "Probe", glm::vec3(1.0f, 1.0f, 1.0f)));
    ASSERT_TRUE(editor.set("ReflectionProbe", "boxSize", json::array({4, 3, 4})));
    const auto probe = editor.selected();
    // The stone under the probe, made after it: a parent after its child in entity order.
    ASSERT_TRUE(editor.select_named("stone 3"));
    ASSERT_TRUE(editor.reparent(probe));
    const engine::assets::SceneAsset asset = game::editor::scene_asset_of(*world);
    for (std::size_t n = 0; n < asset.nodes.size(); ++n) {
        const std::uint32_t parent = asset.nodes[n].parent;
        if (parent != engine::assets::kNone) {
            EXPECT_LT(parent, n) << asset.nodes[n].name;
        }
    }
    game::SceneWorld copy;
    engine::assets::instantiate_scene(asset, copy.registry, copy.meshes, copy.materials, copy.textures);
    SceneEditor copy_editor(copy);
    // Same names, components and fields; ids differ only by order, so compare by name.
    const auto by_name = [](const game::SceneWorld& w, const SceneEditor& e) {
        json out = json::object();
        for (const auto& [entity, depth] : e.hierarchy()) {
            json fields = fields_json(w, entity);
            fields["depth"] = depth;
            out[w.registry.get<engine::scene::Name>(entity).text] = fields;
        }
        return out;
    };
    EXPECT_EQ(by_name(copy, copy_editor), by_name(*world, editor));
}

TEST(EditScript, BadScriptsNameTheFileAndTheCommand) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "editor_test_script.json";
    const auto expect_refused = [&](const std::string& text, const std::string& reason) {
        std::ofstream(path) << text;
        try {
            game::editor::load_edit_script(path.string());
            ADD_FAILURE() << "accepted " << text;
        } catch (const engine::Error& error) {
            EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
            EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
        }
    };
    expect_refused("{\"op\": \"undo\"}", "must hold an array of commands");
    expect_refused("[{\"op\": \"undo\"}, {\"op\": \"fly\"}]", "command 1: no op \"fly\"");
    expect_refused("[{\"op\": \"set\", \"component\": \"Light\", \"value\": 1}]", "command 0: \"set\" needs \"field\"");
    expect_refused("[{\"op\": \"pick\", \"pixel\": [1]}]", "\"pixel\" must be [x, y]");
    expect_refused("[{\"frame\": -1, \"op\": \"undo\"}]", "\"frame\" must be a frame number >= 0");
    expect_refused("[{\"op\": ", "is not JSON");
    std::filesystem::remove(path);
    EXPECT_THROW(game::editor::load_edit_script(path.string()), engine::Error);
}

} // namespace
