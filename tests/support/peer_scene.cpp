// The demo's peer scene (game/builtin_scenes.cpp, build_peer), copied for the engine's tests,
// which link no game library: the armor model of assets/models/armor three times over a floor
// under six point lights, with the engine's procedural 2048/1024 colour and normal maps
// (engine/assets/panel_textures.hpp). tests/scenes/scene_files_test.cpp holds this copy
// against the game's scene (entities, meshes, materials and texture bytes), so the two cannot drift
// apart unnoticed.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/panel_textures.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/transform.hpp"
#include "golden_image.hpp"

namespace engine::testing {
namespace {

using assets::kNone;
using assets::RgbaImage;
using assets::TextureAsset;

glm::quat yaw(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)); }

std::string peer_model_file() { return model_path("assets/models/armor/armor.gltf"); }

// The peer's deferred sample (assets/models/armor/README.md describes its workload), converted to our axes. The
// sample's world has y pointing down, ours up: positions negate y. Its first-person camera keeps
// the negated eye position and view = Rx(pitch) * Ry(yaw) * translate(position); mirrored into our
// y-up world that is an eye at (-2.15, 0.3, 8.75) looking down -Z, turned by yaw -12.5 and pitch
// -0.75 degrees, i.e. towards the three models.
assets::SceneAsset build_peer() {
    const std::string file = peer_model_file();
    assets::SceneAsset armor = assets::load_gltf(file);

    assets::SceneAsset scene;
    scene.source = "built-in scene peer (" + file + ")";
    scene.environment.ambient = glm::vec3(0.0f);   // the sample has only the six point lights
    scene.environment.reflection_intensity = 0.0f; // and no environment reflections
    // The sample samples a 2048x2048 colour and normal map on the models and 1024x1024 ones on the
    // floor; its textures are not shipped, so stand-ins of those sizes are made here, at load.
    scene.textures.push_back(assets::make_panel_colour_map(2048, glm::vec3(0.6f, 0.58f, 0.55f), 16));
    scene.textures.push_back(assets::make_panel_normal_map(2048, 16));
    scene.textures.push_back(assets::make_panel_colour_map(1024, glm::vec3(0.55f, 0.5f, 0.45f), 8));
    scene.textures.push_back(assets::make_panel_normal_map(1024, 8));
    // Compressed as the sample's own are (its KTX files are BC3 on a device with BC): here as an
    // importer would, BC1 colour and BC5 normals (4 and 8 bits a texel against RGBA8's 32).
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
        scene.textures[t].compression = assets::compression_for(scene.textures[t].mips[0], t % 2 == 1);
    }
    for (std::uint32_t first_texture : {0u, 2u}) { // the models', then the floor's
        scene::Material textured;
        textured.smoothness = 0.4f;
        textured.albedo_texture = scene::TextureHandle{first_texture};
        textured.normal_map = scene::TextureHandle{first_texture + 1};
        scene.materials.push_back(textured);
    }
    for (assets::MeshAsset& mesh : armor.meshes) scene.meshes.push_back({std::move(mesh.data), 0});

    // Only the armor's mesh nodes and their ancestors: its empty "Sun" and "Camera" nodes carry
    // nothing. World matrices find the lowest point, where the floor goes.
    std::vector<bool> keep(armor.nodes.size(), false);
    for (std::size_t n = armor.nodes.size(); n-- > 0;) {
        if (!armor.nodes[n].meshes.empty()) keep[n] = true;
        if (keep[n] && armor.nodes[n].parent != kNone) keep[armor.nodes[n].parent] = true;
    }
    std::vector<glm::mat4> world(armor.nodes.size());
    float lowest = std::numeric_limits<float>::infinity();
    for (std::size_t n = 0; n < armor.nodes.size(); ++n) {
        const assets::NodeAsset& node = armor.nodes[n];
        const glm::mat4 local = scene::local_matrix({node.translation, node.rotation, node.scale});
        world[n] = node.parent == kNone ? local : world[node.parent] * local;
        for (std::uint32_t m : node.meshes) {
            for (const geometry::Vertex& v : scene.meshes[m].data.vertices) {
                lowest = std::min(lowest, (world[n] * glm::vec4(v.position, 1.0f)).y);
            }
        }
    }
    if (!std::isfinite(lowest)) throw Error(file, "the model draws nothing");

    const glm::vec3 instances[] = {{0.0f, 0.0f, 0.0f}, {-4.0f, 0.0f, -4.0f}, {4.0f, 0.0f, -4.0f}};
    for (int i = 0; i < 3; ++i) {
        assets::NodeAsset root;
        root.name = "armor " + std::to_string(i);
        root.translation = instances[i];
        const auto root_index = static_cast<std::uint32_t>(scene.nodes.size());
        scene.nodes.push_back(root);
        std::vector<std::uint32_t> copy_of(armor.nodes.size(), kNone);
        for (std::size_t n = 0; n < armor.nodes.size(); ++n) {
            if (!keep[n]) continue;
            const assets::NodeAsset& source = armor.nodes[n];
            assets::NodeAsset node;
            node.name = source.name;
            node.parent = source.parent == kNone ? root_index : copy_of[source.parent];
            node.translation = source.translation;
            node.rotation = source.rotation;
            node.scale = source.scale;
            node.meshes = source.meshes; // the instances share the meshes: one instanced draw
            copy_of[n] = static_cast<std::uint32_t>(scene.nodes.size());
            scene.nodes.push_back(std::move(node));
        }
    }

    geometry::MeshData floor = geometry::make_plane(16.0f); // one quad, two triangles
    floor.name = "floor";
    scene.meshes.push_back({std::move(floor), 1});
    assets::NodeAsset floor_node;
    floor_node.name = "floor";
    floor_node.translation = glm::vec3(0.0f, lowest, 0.0f);
    floor_node.meshes = {static_cast<std::uint32_t>(scene.meshes.size() - 1)};
    scene.nodes.push_back(std::move(floor_node));

    struct PeerLight {
        glm::vec3 position; // the sample's (y down)
        glm::vec3 color;
        float radius;
    };
    const PeerLight lights[] = {
        {{0.0f, 0.0f, 5.0f}, {1.5f, 1.5f, 1.5f}, 3.75f},   {{-2.30f, 0.0f, 1.05f}, {1.0f, 0.0f, 0.0f}, 15.0f},
        {{4.0f, -1.0f, 2.0f}, {0.0f, 0.0f, 2.5f}, 5.0f},   {{0.0f, -0.9f, 0.5f}, {1.0f, 1.0f, 0.0f}, 2.0f},
        {{5.0f, -0.5f, -3.54f}, {0.0f, 1.0f, 0.2f}, 5.0f}, {{7.07f, -1.0f, -7.07f}, {1.0f, 0.7f, 0.3f}, 25.0f},
    };
    for (std::size_t i = 0; i < std::size(lights); ++i) {
        assets::NodeAsset node;
        node.name = "light " + std::to_string(i);
        node.translation = lights[i].position * glm::vec3(1.0f, -1.0f, 1.0f);
        scene::Light light;
        light.type = scene::LightType::Point;
        light.color = lights[i].color;
        light.range = lights[i].radius;
        node.light = light;
        scene.nodes.push_back(std::move(node));
    }

    assets::NodeAsset camera_node;
    camera_node.name = "camera";
    camera_node.translation = glm::vec3(-2.15f, 0.3f, 8.75f);
    camera_node.rotation = yaw(-12.5f) * glm::angleAxis(glm::radians(-0.75f), glm::vec3(1, 0, 0));
    scene::Camera camera;
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = 0.1f;
    camera.far_plane = 256.0f;
    camera_node.camera = camera;
    scene.nodes.push_back(std::move(camera_node));
    return scene;
}

} // namespace

assets::SceneAsset make_peer_scene() { return build_peer(); }

} // namespace engine::testing
