#include "test_scenes.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/scene_instantiate.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/framing_camera.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "golden_image.hpp"

namespace engine::testing {

assets::SceneAsset make_peer_scene(); // peer_scene.cpp

namespace {

// The node called `name`; the scene must have it.
assets::NodeAsset& node_named(assets::SceneAsset& asset, const std::string& name) {
    const auto found = std::find_if(asset.nodes.begin(), asset.nodes.end(),
                                    [&](const assets::NodeAsset& node) { return node.name == name; });
    if (found == asset.nodes.end()) throw Error(asset.source, "has no node named '" + name + "'");
    return *found;
}

// Removes the node called `name` (which has no children), renumbering the parents after it, and
// returns it.
assets::NodeAsset remove_node(assets::SceneAsset& asset, const std::string& name) {
    const auto index = static_cast<std::uint32_t>(&node_named(asset, name) - asset.nodes.data());
    for (const assets::NodeAsset& node : asset.nodes) {
        if (node.parent == index) throw Error(asset.source, "node '" + name + "' has children");
    }
    assets::NodeAsset removed = std::move(asset.nodes[index]);
    asset.nodes.erase(asset.nodes.begin() + index);
    for (assets::NodeAsset& node : asset.nodes) {
        if (node.parent != assets::kNone && node.parent > index) --node.parent;
    }
    return removed;
}

// Moves the node called `name` (which has no children) to just before the node called `before`,
// renumbering the parents; its own parent must come before that place.
void move_node_before(assets::SceneAsset& asset, const std::string& name, const std::string& before) {
    assets::NodeAsset node = remove_node(asset, name);
    const auto to = static_cast<std::uint32_t>(&node_named(asset, before) - asset.nodes.data());
    if (node.parent != assets::kNone && node.parent >= to) {
        throw Error(asset.source, "node '" + name + "' cannot come before its parent");
    }
    for (assets::NodeAsset& other : asset.nodes) {
        if (other.parent != assets::kNone && other.parent >= to) ++other.parent;
    }
    asset.nodes.insert(asset.nodes.begin() + to, std::move(node));
}

// The Reflections scene's probe states (game/builtin_scenes.cpp, ReflectionsVariant), from the
// stored Reflections scene with its probes changed as the game's code changes them.
assets::SceneAsset reflections_variant(const std::string& name) {
    assets::SceneAsset asset = assets::load_gltf(stored_scene_file("reflections"));
    asset.source = name + " (" + asset.source + ", its probes changed)";
    // The game builds these states in code, whose nodes come in another order than the file's
    // depth-first one: the inside probe with the others after the green spheres, the ceiling
    // light after the sun. In that order the entities, and so the lights and probes, are numbered
    // as in the game's scene.
    move_node_before(asset, "probe inside", "probe outside");
    move_node_before(asset, "ceiling light", "camera");
    if (name == "reflections-one-probe") {
        // One box-projected probe around everything, blend distance 0, in the outside probe's place.
        assets::NodeAsset& probe = node_named(asset, "probe outside");
        probe.name = "probe around everything";
        probe.translation = glm::vec3(0.0f, 2.0f, 4.0f);
        scene::ReflectionProbe all;
        all.box_size = glm::vec3(40.0f, 20.0f, 40.0f);
        all.center_offset = glm::vec3(0.0f, 7.0f, 0.0f);
        all.blend_distance = 0.0f;
        all.box_projection = true;
        probe.probe = all;
        remove_node(asset, "probe inside");
        remove_node(asset, "probe between");
        return asset;
    }
    // Both other states: the inside probe's blend distance 0, its box stops at the walls.
    node_named(asset, "probe inside").probe->blend_distance = 0.0f;
    if (name == "reflections-middle-short") {
        // The middle probe's box shrunk in height, off the mirror floor: y 2..3.
        assets::NodeAsset& between = node_named(asset, "probe between");
        between.probe->box_size.y = 1.0f;
        between.translation.y = 2.5f;
    }
    return asset;
}

// The sky alone: a camera (the seed scenes' 60 degrees, near 0.3, far 200, HDR) and the default
// environment, no objects or lights.
assets::SceneAsset empty_scene() {
    assets::SceneAsset asset;
    asset.source = "empty (a camera and the sky)";
    assets::NodeAsset camera_node;
    camera_node.name = "camera";
    camera_node.translation = glm::vec3(0.0f, 2.0f, 8.0f);
    const glm::vec3 forward = glm::normalize(glm::vec3(0.0f, 1.5f, 0.0f) - camera_node.translation);
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    camera_node.rotation = glm::quatLookAtRH(forward, up);
    scene::Camera camera;
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = 0.3f;
    camera.far_plane = 200.0f;
    camera.hdr = true;
    camera_node.camera = camera;
    asset.nodes.push_back(std::move(camera_node));
    return asset;
}

bool is_gltf_path(const std::string& text) {
    const std::string extension = std::filesystem::path(text).extension().string();
    return extension == ".gltf" || extension == ".glb";
}

} // namespace

std::unique_ptr<TestScene> make_test_scene(const std::string& name, const assets::SceneAsset& asset) {
    auto world = std::make_unique<TestScene>();
    world->name = name;
    const assets::InstantiatedScene scene =
        assets::instantiate_scene(asset, world->registry, world->meshes, world->materials, world->textures);
    world->camera = scene.camera;
    world->environment.ambient = scene.environment.ambient;
    world->environment.sky_zenith = scene.environment.sky_zenith;
    world->environment.sky_horizon = scene.environment.sky_horizon;
    world->environment.ground = scene.environment.ground;
    world->environment.reflection_intensity = scene.environment.reflection_intensity;
    world->environment.ambient_from_sky = scene.environment.ambient_from_sky;
    world->environment.sky_ambient_intensity = scene.environment.sky_ambient_intensity;
    if (world->camera.is_null()) world->camera = scene::add_framing_camera(world->registry, world->name);
    return world;
}

std::unique_ptr<TestScene> load_test_scene(const std::string& path) {
    return make_test_scene(path, assets::load_gltf(path));
}

std::vector<std::string> stored_scene_names() {
    return {"demo", "shadows", "spotlights", "reflections", "mixed", "transparent", "manylights", "decals"};
}

std::string stored_scene_file(const std::string& name) { return source_path("assets/scenes/" + name + ".gltf"); }

std::vector<std::string> builtin_scene_names() {
    std::vector<std::string> names = stored_scene_names();
    for (const char* name :
         {"peer", "reflections-inside-sharp", "reflections-middle-short", "reflections-one-probe", "empty"}) {
        names.emplace_back(name);
    }
    return names;
}

assets::SceneAsset scene_asset(const std::string& name) {
    const std::vector<std::string> stored = stored_scene_names();
    if (std::find(stored.begin(), stored.end(), name) != stored.end()) {
        return assets::load_gltf(stored_scene_file(name));
    }
    if (name == "peer") return make_peer_scene();
    if (name == "empty") return empty_scene();
    if (name.starts_with("reflections-")) {
        const std::vector<std::string> names = builtin_scene_names();
        if (std::find(names.begin(), names.end(), name) != names.end()) return reflections_variant(name);
    }
    throw Error("scene " + name, "not a built-in scene the tests know");
}

std::unique_ptr<TestScene> open_test_scene(const std::string& name_or_file) {
    if (is_gltf_path(name_or_file)) return load_test_scene(name_or_file);
    return make_test_scene(name_or_file, scene_asset(name_or_file));
}

} // namespace engine::testing
