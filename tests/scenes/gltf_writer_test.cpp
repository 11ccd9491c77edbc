// write_gltf: the JSON is the glTF 2.0 the spec asks for (checked field by field here, and by the
// loader in the round trips), everything the engine keeps survives load_gltf, and a write that
// cannot happen leaves no file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "builtin_scenes.hpp"
#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/gltf_writer.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "world_compare.hpp"

namespace engine::assets {
namespace {

std::filesystem::path fresh_folder(const std::string& name) {
    const std::filesystem::path folder = std::filesystem::path(ENGINE_TEST_OUTPUT_DIR) / "gltf-writer" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

nlohmann::json read_json(const std::filesystem::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

TextureAsset checker(std::uint32_t size) {
    TextureAsset texture;
    texture.name = "checker";
    RgbaImage image{size, size, {}};
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            const std::uint8_t v = (x + y) % 2 ? 255 : 30;
            image.pixels.insert(image.pixels.end(), {v, std::uint8_t(255 - v), 128, 255});
        }
    }
    texture.mips.push_back(std::move(image));
    texture.wrap_u = TextureWrap::ClampToEdge;
    texture.wrap_v = TextureWrap::MirroredRepeat;
    texture.mag_filter = TextureFilter::Nearest;
    return texture;
}

// Everything the writer maps: textures in every slot, all four modes, bright emission, a forward-only
// material, a node with two meshes under a rotated parent, every light type, both camera kinds,
// a decal with every field and one with its colour alone, meshes that cast, receive no shadows
// or receive no decals.
SceneAsset everything_scene() {
    SceneAsset asset;
    asset.source = "everything";
    asset.textures.push_back(checker(4));
    asset.textures.push_back(checker(2));
    scene::Material textured;
    textured.albedo = glm::vec4(0.9f, 0.8f, 0.7f, 1.0f);
    textured.albedo_texture = scene::TextureHandle{0};
    textured.normal_map = scene::TextureHandle{1};
    textured.normal_scale = 0.5f;
    textured.occlusion_map = scene::TextureHandle{1};
    textured.occlusion_strength = 0.25f;
    textured.emission_map = scene::TextureHandle{0};
    textured.emission = glm::vec3(0.5f, 0.25f, 0.0f);
    asset.materials.push_back(textured);
    scene::Material cutout;
    cutout.mode = scene::RenderingMode::Cutout;
    cutout.alpha_cutoff = 0.3f;
    cutout.albedo.a = 0.6f;
    asset.materials.push_back(cutout);
    scene::Material fade;
    fade.mode = scene::RenderingMode::Fade;
    fade.albedo.a = 0.4f;
    asset.materials.push_back(fade);
    scene::Material glass;
    glass.mode = scene::RenderingMode::Transparent;
    glass.albedo.a = 0.2f;
    glass.smoothness = 0.95f;
    asset.materials.push_back(glass);
    scene::Material bright;
    bright.emission = glm::vec3(4.0f, 2.0f, 1.0f);
    bright.supports_deferred = false;
    bright.metallic = 1.0f;
    asset.materials.push_back(bright);

    asset.meshes.push_back({geometry::make_cube(1.0f), 0});
    asset.meshes.push_back({geometry::make_uv_sphere(0.5f, 6, 12), 1});
    asset.meshes.push_back({geometry::make_cube(1.0f), 2});
    asset.meshes.push_back({geometry::make_plane(3.0f, 2), 3});
    asset.meshes.push_back({geometry::make_icosphere(0.5f, 1), 4});

    NodeAsset group;
    group.name = "group";
    group.translation = glm::vec3(1.0f, 0.5f, -2.0f);
    group.rotation = glm::angleAxis(glm::radians(30.0f), glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)));
    group.scale = glm::vec3(1.0f, 2.0f, 1.0f);
    asset.nodes.push_back(group);
    NodeAsset pair;
    pair.name = "two meshes";
    pair.parent = 0;
    pair.translation = glm::vec3(0.0f, 1.0f, 0.0f);
    pair.meshes = {0, 1};
    asset.nodes.push_back(pair);
    for (std::uint32_t m = 2; m < 5; ++m) {
        NodeAsset node;
        node.name = "mesh " + std::to_string(m);
        node.translation = glm::vec3(float(m) * 2.0f, 0.0f, 0.0f);
        node.meshes = {m};
        node.parent = m == 4 ? 1 : kNone;
        node.cast_shadows = m != 2;    // a mesh that casts no shadow
        node.receive_shadows = m != 3; // and one that receives none
        node.receive_decals = m != 4;  // and one that no decal paints
        asset.nodes.push_back(node);
    }
    scene::Light sun;
    sun.type = scene::LightType::Directional;
    sun.color = glm::vec3(1.0f, 0.9f, 0.8f);
    sun.intensity = 1.5f;
    sun.shadows = scene::ShadowMode::Soft;
    sun.shadow_strength = 0.7f;
    sun.shadow_bias = 0.1f;
    sun.shadow_normal_bias = 0.25f;
    scene::Light bulb;
    bulb.range = 4.5f;
    bulb.intensity = 2.0f;
    scene::Light spot;
    spot.type = scene::LightType::Spot;
    spot.range = 12.0f;
    spot.spot_angle_degrees = 70.0f;
    spot.shadows = scene::ShadowMode::Hard;
    for (const scene::Light& light : {sun, bulb, spot}) {
        NodeAsset node;
        node.translation = glm::vec3(0.0f, 3.0f, 1.0f);
        node.rotation = glm::angleAxis(glm::radians(-60.0f), glm::vec3(1.0f, 0.0f, 0.0f));
        node.light = light;
        asset.nodes.push_back(node);
    }
    NodeAsset probe;
    probe.translation = glm::vec3(0.0f, 1.0f, 0.0f);
    probe.probe = scene::ReflectionProbe{};
    probe.probe->box_size = glm::vec3(6.0f, 3.0f, 5.0f);
    probe.probe->center_offset = glm::vec3(0.5f, 0.25f, 0.0f);
    probe.probe->importance = 3;
    probe.probe->blend_distance = 0.5f;
    probe.probe->box_projection = true;
    asset.nodes.push_back(probe);
    NodeAsset perspective;
    perspective.translation = glm::vec3(0.0f, 2.0f, 8.0f);
    perspective.camera = scene::Camera{};
    perspective.camera->fov_y_degrees = 50.0f;
    perspective.camera->near_plane = 0.2f;
    perspective.camera->far_plane = 150.0f;
    asset.nodes.push_back(perspective);
    NodeAsset ortho;
    ortho.camera = scene::Camera{};
    ortho.camera->orthographic = true;
    ortho.camera->ortho_size = 7.5f;
    asset.nodes.push_back(ortho);
    NodeAsset stamp;
    stamp.name = "stamp";
    stamp.translation = glm::vec3(-1.0f, 0.0f, 2.0f);
    stamp.rotation = glm::angleAxis(glm::radians(40.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    stamp.scale = glm::vec3(2.0f, 0.5f, 1.5f);
    stamp.decal = scene::Decal{};
    stamp.decal->color = glm::vec4(0.9f, 0.5f, 0.1f, 0.8f);
    stamp.decal->albedo_texture = scene::TextureHandle{0};
    stamp.decal->normal_map = scene::TextureHandle{1};
    stamp.decal->opacity = 0.6f;
    stamp.decal->angle_fade = glm::vec2(45.0f, 80.0f);
    asset.nodes.push_back(stamp);
    NodeAsset paint;
    paint.name = "paint";
    paint.decal = scene::Decal{};
    paint.decal->color = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
    asset.nodes.push_back(paint);
    asset.environment.ambient = glm::vec3(0.1f, 0.2f, 0.3f);
    asset.environment.sky_zenith = glm::vec3(0.1f, 0.3f, 0.9f);
    asset.environment.sky_horizon = glm::vec3(0.8f, 0.7f, 0.6f);
    asset.environment.ground = glm::vec3(0.2f, 0.15f, 0.1f);
    asset.environment.reflection_intensity = 0.5f;
    return asset;
}

TEST(GltfWriter, EverythingTheEngineKeepsSurvivesTheLoader) {
    const SceneAsset asset = everything_scene();
    const std::string path = (fresh_folder("everything") / "everything.gltf").string();
    write_gltf(asset, path);
    std::unique_ptr<game::SceneWorld> expected = game::make_scene_world("everything", asset);
    std::unique_ptr<game::SceneWorld> actual = game::make_scene_world("everything", load_gltf(path));
    game::testing::expect_same_world(*expected, *actual, path);
}

// Unity's ambient source "Skybox" and its intensity survive too (the colour stays as it was).
TEST(GltfWriter, ASkyboxAmbientSurvivesTheLoader) {
    SceneAsset asset = everything_scene();
    asset.environment.ambient_from_sky = true;
    asset.environment.sky_ambient_intensity = 1.5f;
    const std::string path = (fresh_folder("skybox") / "skybox.gltf").string();
    write_gltf(asset, path);
    const SceneAsset loaded = load_gltf(path);
    EXPECT_TRUE(loaded.environment.ambient_from_sky);
    EXPECT_FLOAT_EQ(loaded.environment.sky_ambient_intensity, 1.5f);
    std::unique_ptr<game::SceneWorld> expected = game::make_scene_world("skybox", asset);
    std::unique_ptr<game::SceneWorld> actual = game::make_scene_world("skybox", loaded);
    game::testing::expect_same_world(*expected, *actual, path);
}

TEST(GltfWriter, WritesTheGltfTheSpecAsksFor) {
    const std::filesystem::path folder = fresh_folder("spec");
    write_gltf(everything_scene(), (folder / "scene.gltf").string());
    const nlohmann::json gltf = read_json(folder / "scene.gltf");

    EXPECT_EQ(gltf["asset"]["version"], "2.0");
    EXPECT_EQ(gltf["scene"], 0);
    ASSERT_EQ(gltf["buffers"].size(), 1u);
    EXPECT_EQ(gltf["buffers"][0]["uri"], "scene.bin");
    EXPECT_EQ(gltf["buffers"][0]["byteLength"].get<std::uint64_t>(), std::filesystem::file_size(folder / "scene.bin"));
    for (const auto& view : gltf["bufferViews"]) EXPECT_EQ(view["byteOffset"].get<std::uint64_t>() % 4, 0u);

    // Identical geometry (the two cubes) is written once: 4 distinct shapes x 5 accessors.
    EXPECT_EQ(gltf["accessors"].size(), 20u);
    ASSERT_EQ(gltf["meshes"].size(), 4u);
    EXPECT_EQ(gltf["meshes"][0]["primitives"].size(), 2u) << "one primitive per MeshAsset of the node";
    for (const auto& mesh : gltf["meshes"]) {
        for (const auto& primitive : mesh["primitives"]) {
            const auto& position = gltf["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()];
            EXPECT_TRUE(position.contains("min") && position.contains("max"));
            EXPECT_EQ(position["type"], "VEC3");
            EXPECT_EQ(position["componentType"], 5126);
            EXPECT_EQ(gltf["accessors"][primitive["indices"].get<std::size_t>()]["componentType"], 5125);
        }
    }
    const auto& positions = gltf["accessors"][gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
    EXPECT_EQ(positions["min"], nlohmann::json::array({-0.5, -0.5, -0.5})) << "floats written shortest";

    const auto& materials = gltf["materials"];
    ASSERT_EQ(materials.size(), 5u);
    EXPECT_EQ(materials[0]["pbrMetallicRoughness"]["baseColorTexture"]["index"], 0);
    EXPECT_EQ(materials[0]["normalTexture"]["scale"], 0.5);
    EXPECT_EQ(materials[0]["occlusionTexture"]["strength"], 0.25);
    EXPECT_EQ(materials[1]["alphaMode"], "MASK");
    EXPECT_EQ(materials[1]["alphaCutoff"], 0.3);
    EXPECT_EQ(materials[2]["alphaMode"], "BLEND");
    EXPECT_EQ(materials[2]["extras"]["renderingMode"], "fade");
    EXPECT_EQ(materials[3]["extras"]["renderingMode"], "transparent");
    EXPECT_EQ(materials[3]["pbrMetallicRoughness"]["roughnessFactor"].get<float>(), 1.0f - 0.95f);
    EXPECT_EQ(materials[4]["extras"]["deferred"], false);
    EXPECT_EQ(materials[4]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"], 4.0);
    EXPECT_EQ(materials[4]["emissiveFactor"], nlohmann::json::array({1.0, 0.5, 0.25}));
    EXPECT_EQ(gltf["images"][0]["uri"], "scene_texture0.png");
    EXPECT_TRUE(std::filesystem::exists(folder / "scene_texture1.png"));
    EXPECT_EQ(gltf["samplers"][0]["wrapS"], 33071);
    EXPECT_EQ(gltf["samplers"][0]["wrapT"], 33648);
    EXPECT_EQ(gltf["samplers"][0]["magFilter"], 9728);

    const auto& used = gltf["extensionsUsed"];
    EXPECT_NE(std::find(used.begin(), used.end(), "KHR_lights_punctual"), used.end());
    const auto& lights = gltf["extensions"]["KHR_lights_punctual"]["lights"];
    ASSERT_EQ(lights.size(), 3u);
    EXPECT_EQ(lights[0]["type"], "directional");
    EXPECT_FALSE(lights[0].contains("range"));
    EXPECT_EQ(lights[1]["range"], 4.5);
    EXPECT_NEAR(lights[2]["spot"]["outerConeAngle"].get<double>(), 35.0 * 3.14159265358979 / 180.0, 1e-6);

    const auto& nodes = gltf["nodes"];
    ASSERT_EQ(nodes.size(), 13u);
    EXPECT_EQ(nodes[0]["children"], nlohmann::json::array({1}));
    EXPECT_EQ(nodes[1]["children"], nlohmann::json::array({4}));
    EXPECT_EQ(nodes[0]["scale"], nlohmann::json::array({1.0, 2.0, 1.0}));
    EXPECT_EQ(nodes[0]["rotation"].size(), 4u);
    EXPECT_FALSE(nodes[1].contains("rotation")) << "defaults are left out";
    EXPECT_EQ(nodes[5]["extensions"]["KHR_lights_punctual"]["light"], 0);
    EXPECT_EQ(nodes[8]["extras"]["reflectionProbe"]["boxSize"], nlohmann::json::array({6.0, 3.0, 5.0}));
    EXPECT_EQ(nodes[8]["extras"]["reflectionProbe"]["importance"], 3);
    EXPECT_EQ(nodes[8]["extras"]["reflectionProbe"]["boxProjection"], true);
    EXPECT_EQ(nodes[2]["extras"], nlohmann::json({{"castShadows", false}}));
    EXPECT_EQ(nodes[3]["extras"], nlohmann::json({{"receiveShadows", false}}));
    EXPECT_EQ(nodes[4]["extras"], nlohmann::json({{"receiveDecals", false}}));
    EXPECT_EQ(nodes[11]["extras"]["decal"], nlohmann::json({{"color", {0.9, 0.5, 0.1, 0.8}},
                                                            {"texture", 0},
                                                            {"normalTexture", 1},
                                                            {"opacity", 0.6},
                                                            {"angleFade", {45.0, 80.0}}}));
    EXPECT_EQ(nodes[12]["extras"], nlohmann::json({{"decal", {{"color", {0.1, 0.2, 0.3, 1.0}}}}}))
        << "the defaults are left out";
    EXPECT_EQ(gltf["cameras"][0]["type"], "perspective");
    EXPECT_EQ(gltf["cameras"][1]["orthographic"]["ymag"], 7.5);

    const auto& scene = gltf["scenes"][0];
    EXPECT_EQ(scene["nodes"], nlohmann::json::array({0, 2, 3, 5, 6, 7, 8, 9, 10, 11, 12}));
    EXPECT_EQ(scene["extras"]["ambient"], nlohmann::json::array({0.1, 0.2, 0.3}));
    EXPECT_EQ(scene["extras"]["ambientIntensity"], 1.0);
    EXPECT_EQ(scene["extras"]["reflectionIntensity"], 0.5);
    EXPECT_EQ(scene["extras"]["sky"]["horizon"], nlohmann::json::array({0.8, 0.7, 0.6}));
}

TEST(GltfWriter, RefusesWhatItCannotWriteAndLeavesNoFile) {
    const std::filesystem::path folder = fresh_folder("refused");
    const auto expect_error = [](const SceneAsset& asset, const std::string& path, const std::string& fragment) {
        try {
            write_gltf(asset, path);
            ADD_FAILURE() << "expected engine::Error for " << path;
        } catch (const Error& error) {
            EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
        }
    };
    const SceneAsset good = game::build_builtin_scene("demo");
    expect_error(good, (folder / "demo.glb").string(), "demo.glb");
    expect_error(good, (folder / "no-such-folder" / "demo.gltf").string(), "demo");
    SceneAsset bad = good;
    bad.nodes[2].meshes = {99};
    expect_error(bad, (folder / "bad.gltf").string(), "node 2");
    SceneAsset empty_mesh = good;
    empty_mesh.meshes[0].data.vertices.clear();
    empty_mesh.meshes[0].data.indices.clear();
    expect_error(empty_mesh, (folder / "empty.gltf").string(), "no vertices");
    EXPECT_TRUE(std::filesystem::is_empty(folder)) << "no file, temporary or not, is left behind";
}

TEST(GltfWriter, RewritingReplacesTheFilesWhole) {
    const std::filesystem::path folder = fresh_folder("rewrite");
    const std::string path = (folder / "scene.gltf").string();
    write_gltf(game::build_builtin_scene("shadows"), path);
    write_gltf(game::build_builtin_scene("mixed"), path);
    std::unique_ptr<game::SceneWorld> expected = game::make_scene_world("mixed", game::build_builtin_scene("mixed"));
    std::unique_ptr<game::SceneWorld> actual = game::make_scene_world("mixed", load_gltf(path));
    game::testing::expect_same_world(*expected, *actual, "mixed written over shadows");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++files;
    EXPECT_EQ(files, 2u) << "scene.gltf and scene.bin, no temporary left";
}

} // namespace
} // namespace engine::assets
