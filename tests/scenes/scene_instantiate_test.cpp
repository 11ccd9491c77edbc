// instantiate_scene: nodes become entities with the right components, tables are appended to (so
// two scenes can share a world), and a bad asset is refused before anything is created.
#include <gtest/gtest.h>

#include <limits>
#include <utility>
#include <vector>

#include "engine/assets/scene_instantiate.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

namespace engine::assets {
namespace {

struct World {
    ecs::Registry registry;
    geometry::MeshLibrary meshes;
    scene::MaterialTable materials;
    TextureLibrary textures;

    InstantiatedScene add(const SceneAsset& asset) {
        return instantiate_scene(asset, registry, meshes, materials, textures);
    }
};

TextureAsset tiny_texture(std::uint8_t value) {
    TextureAsset texture;
    texture.name = "tiny";
    texture.mips.push_back(RgbaImage{1, 1, {value, value, value, 255}});
    return texture;
}

// A root with one mesh, a child with two (a red cube and an untextured, material-less sphere), a
// light, a probe and two cameras.
SceneAsset sample_scene() {
    SceneAsset asset;
    asset.source = "sample";
    asset.textures.push_back(tiny_texture(10));
    scene::Material red;
    red.albedo = glm::vec4(1, 0, 0, 1);
    red.albedo_texture = scene::TextureHandle{0};
    asset.materials.push_back(red);
    asset.meshes.push_back({geometry::make_cube(1.0f), 0});
    asset.meshes.push_back({geometry::make_uv_sphere(0.5f, 4, 8), kNone});
    asset.meshes.push_back({geometry::make_cube(1.0f), kNone}); // the cube's geometry again

    NodeAsset root;
    root.name = "root";
    root.translation = glm::vec3(1, 2, 3);
    root.scale = glm::vec3(2.0f);
    root.meshes = {0};
    asset.nodes.push_back(root);
    NodeAsset child;
    child.name = "child";
    child.parent = 0;
    child.translation = glm::vec3(0, 1, 0);
    child.meshes = {1, 2};
    asset.nodes.push_back(child);
    NodeAsset lamp;
    lamp.parent = 1;
    lamp.light = scene::Light{};
    lamp.probe = scene::ReflectionProbe{};
    asset.nodes.push_back(lamp);
    NodeAsset first_camera, second_camera;
    first_camera.camera = scene::Camera{};
    first_camera.camera->fov_y_degrees = 45.0f;
    second_camera.camera = scene::Camera{};
    asset.nodes.push_back(first_camera);
    asset.nodes.push_back(second_camera);
    asset.environment.ambient = glm::vec3(0.5f);
    return asset;
}

TEST(InstantiateScene, NodesBecomeEntitiesWithTheirComponents) {
    World world;
    const InstantiatedScene scene = world.add(sample_scene());
    ASSERT_EQ(scene.nodes.size(), 5u);
    EXPECT_EQ(world.registry.alive_count(), 7u) << "five nodes and two mesh parts";
    EXPECT_EQ(scene.environment.ambient, glm::vec3(0.5f));

    const ecs::Entity root = scene.nodes[0], child = scene.nodes[1], lamp = scene.nodes[2];
    EXPECT_TRUE(world.registry.get<scene::Transform>(root).parent.is_null());
    EXPECT_EQ(world.registry.get<scene::Transform>(child).parent, root);
    EXPECT_EQ(world.registry.get<scene::Transform>(lamp).parent, child);
    // One mesh: on the node itself. Two: one child entity each, none on the node.
    ASSERT_TRUE(world.registry.has<scene::MeshRef>(root));
    EXPECT_FALSE(world.registry.has<scene::MeshRef>(child));
    std::vector<ecs::Entity> parts;
    world.registry.view<const scene::Transform, const scene::MeshRef>().each(
        [&](ecs::Entity e, const scene::Transform& t, const scene::MeshRef&) {
            if (t.parent == child) parts.push_back(e);
        });
    EXPECT_EQ(parts.size(), 2u);
    EXPECT_TRUE(world.registry.has<scene::Light>(lamp));
    EXPECT_TRUE(world.registry.has<scene::ReflectionProbe>(lamp));
    EXPECT_EQ(scene.camera, scene.nodes[3]) << "the first camera in node order";
    EXPECT_EQ(world.registry.get<scene::Camera>(scene.camera).fov_y_degrees, 45.0f);

    scene::update_world_transforms(world.registry);
    const glm::vec3 lamp_at = scene::world_position(world.registry.get<scene::WorldTransform>(lamp).matrix);
    EXPECT_EQ(lamp_at, glm::vec3(1, 4, 3)) << "child offset scaled by the root's 2";
}

TEST(InstantiateScene, SharesGeometryAndAddsOneDefaultMaterial) {
    World world;
    const InstantiatedScene scene = world.add(sample_scene());
    EXPECT_EQ(world.meshes.size(), 2u) << "the two cubes share one library mesh";
    EXPECT_EQ(world.materials.size(), 2u) << "red, then one default for both material-less meshes";
    const scene::MeshRef& root_mesh = world.registry.get<scene::MeshRef>(scene.nodes[0]);
    EXPECT_EQ(root_mesh.mesh.id, 0u);
    EXPECT_EQ(root_mesh.local_bounds.min, glm::vec3(-0.5f));
    EXPECT_EQ(root_mesh.local_bounds.max, glm::vec3(0.5f));
    const scene::Material& fallback = world.materials.get(scene::MaterialHandle{1});
    EXPECT_EQ(fallback.albedo, scene::Material{}.albedo);
}

TEST(InstantiateScene, AppendsToTablesThatAlreadyHoldAScene) {
    World world;
    world.add(sample_scene());
    const InstantiatedScene second = world.add(sample_scene());
    EXPECT_EQ(world.meshes.size(), 4u);
    EXPECT_EQ(world.materials.size(), 4u);
    ASSERT_EQ(world.textures.size(), 2u);
    const scene::MaterialRef& ref = world.registry.get<scene::MaterialRef>(second.nodes[0]);
    EXPECT_EQ(ref.material.id, 2u);
    EXPECT_EQ(world.materials.get(ref.material).albedo_texture.id, 1u) << "texture handles are rebased";
    EXPECT_EQ(world.registry.get<scene::MeshRef>(second.nodes[0]).mesh.id, 2u);
}

// A decal node: its Decal on the node's entity, its textures rebased as a material's are; and the
// receive-decals switch on every MeshRef of a node, its parts' included.
TEST(InstantiateScene, DecalsAndTheReceiveDecalsSwitchArrive) {
    SceneAsset asset = sample_scene();
    asset.textures.push_back(tiny_texture(128));
    asset.nodes[0].receive_decals = false;
    NodeAsset stamp;
    stamp.name = "stamp";
    stamp.translation = glm::vec3(0, 0.5f, 0);
    stamp.scale = glm::vec3(2, 1, 2);
    stamp.decal = scene::Decal{};
    stamp.decal->color = glm::vec4(0.5f, 0.25f, 1.0f, 0.75f);
    stamp.decal->albedo_texture = scene::TextureHandle{0};
    stamp.decal->normal_map = scene::TextureHandle{1};
    stamp.decal->opacity = 0.5f;
    stamp.decal->angle_fade = glm::vec2(30.0f, 60.0f);
    asset.nodes.push_back(stamp);

    World world;
    world.add(sample_scene()); // two textures and entities already in the world
    const InstantiatedScene scene = world.add(asset);
    ASSERT_EQ(world.textures.size(), 3u);
    const ecs::Entity entity = scene.nodes.back();
    ASSERT_TRUE(world.registry.has<scene::Decal>(entity));
    EXPECT_EQ(world.registry.count<scene::Decal>(), 1u);
    const scene::Decal& decal = world.registry.get<scene::Decal>(entity);
    EXPECT_EQ(decal.color, stamp.decal->color);
    EXPECT_EQ(decal.opacity, 0.5f);
    EXPECT_EQ(decal.angle_fade, glm::vec2(30.0f, 60.0f));
    EXPECT_EQ(decal.albedo_texture.id, 1u) << "rebased past the first scene's texture";
    EXPECT_EQ(decal.normal_map.id, 2u);
    EXPECT_EQ(world.textures.get(decal.normal_map).mips[0].pixels[0], 128u);
    EXPECT_FALSE(world.registry.has<scene::MeshRef>(entity)) << "a decal draws no mesh of its own";
    EXPECT_EQ(world.registry.get<scene::Transform>(entity).scale, glm::vec3(2, 1, 2)) << "its box";

    EXPECT_FALSE(world.registry.get<scene::MeshRef>(scene.nodes[0]).receive_decals);
    std::size_t receiving = 0;
    world.registry.view<const scene::MeshRef>().each(
        [&](const scene::MeshRef& mesh) { receiving += mesh.receive_decals; });
    EXPECT_EQ(receiving, 5u) << "the first scene's three meshes and the second's child parts: the default";
}

TEST(InstantiateScene, RefusesABadAssetBeforeCreatingAnything) {
    const auto expect_refused = [](SceneAsset asset, const std::string& fragment) {
        World world;
        try {
            world.add(asset);
            ADD_FAILURE() << "expected engine::Error mentioning " << fragment;
        } catch (const Error& error) {
            EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
            EXPECT_NE(std::string(error.what()).find("sample"), std::string::npos) << "names the source";
        }
        EXPECT_EQ(world.registry.alive_count(), 0u);
        EXPECT_EQ(world.meshes.size(), 0u);
        EXPECT_EQ(world.materials.size(), 0u);
    };
    SceneAsset parent_after = sample_scene();
    parent_after.nodes[1].parent = 4;
    expect_refused(parent_after, "node 1");
    SceneAsset bad_mesh = sample_scene();
    bad_mesh.nodes[0].meshes = {7};
    expect_refused(bad_mesh, "mesh 7");
    SceneAsset bad_material = sample_scene();
    bad_material.meshes[1].material = 3;
    expect_refused(bad_material, "material 3");
    SceneAsset bad_texture = sample_scene();
    bad_texture.materials[0].normal_map = scene::TextureHandle{2};
    expect_refused(bad_texture, "texture 2");
    SceneAsset bad_decal_texture = sample_scene();
    bad_decal_texture.nodes[2].decal = scene::Decal{};
    bad_decal_texture.nodes[2].decal->normal_map = scene::TextureHandle{5};
    expect_refused(bad_decal_texture, "node 2: decal texture 5 out of range (1 textures)");
    SceneAsset bad_decal = sample_scene();
    bad_decal.nodes[2].decal = scene::Decal{};
    bad_decal.nodes[2].decal->opacity = 2.0f;
    expect_refused(bad_decal, "its decal cannot be drawn: opacity must be within 0..1");
    SceneAsset bad_index = sample_scene();
    bad_index.meshes[0].data.indices[4] = 1000;
    expect_refused(bad_index, "vertex index 1000");
    SceneAsset not_triangles = sample_scene();
    not_triangles.meshes[0].data.indices.pop_back();
    expect_refused(not_triangles, "triangle list");
    // Hostile transforms and cameras from code (a file cannot hold a NaN: the loader refuses it).
    SceneAsset nan_translation = sample_scene();
    nan_translation.nodes[1].translation.y = std::numeric_limits<float>::quiet_NaN();
    expect_refused(nan_translation, "translation, rotation and scale must be finite");
    SceneAsset infinite_scale = sample_scene();
    infinite_scale.nodes[0].scale.x = std::numeric_limits<float>::infinity();
    expect_refused(infinite_scale, "node 0");
    SceneAsset zero_rotation = sample_scene();
    zero_rotation.nodes[0].rotation = glm::quat(0.0f, 0.0f, 0.0f, 0.0f);
    expect_refused(zero_rotation, "rotation is not a unit quaternion");
    for (const auto& [change, problem] : std::vector<std::pair<void (*)(scene::Camera&), std::string>>{
             {[](scene::Camera& c) { c.fov_y_degrees = 0.0f; }, "field of view 0.000000 degrees"},
             {[](scene::Camera& c) { c.far_plane = c.near_plane; }, "must lie beyond its near plane"},
             {[](scene::Camera& c) { c.near_plane = -1.0f; }, "near plane -1.000000 must be positive"},
             {[](scene::Camera& c) { c.far_plane = std::numeric_limits<float>::infinity(); }, "must be finite"},
             {[](scene::Camera& c) { c.fov_y_degrees = 1e-40f; }, "projection overflows"}}) {
        SceneAsset bad_camera = sample_scene();
        bad_camera.nodes[0].camera = scene::Camera{};
        change(*bad_camera.nodes[0].camera);
        expect_refused(bad_camera, problem);
    }
}

} // namespace
} // namespace engine::assets
