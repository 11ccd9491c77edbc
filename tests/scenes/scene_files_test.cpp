// The built-in scenes and their files: every stored scene survives write_gltf -> load_gltf ->
// instantiate_scene unchanged, the files committed under assets/scenes match the code (so a scene
// edited in code without running make-scenes fails here), every name makes a world the frontend
// can plan, and each scene holds what its description promises.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <glm/matrix.hpp>

#include "builtin_scenes.hpp"
#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/gltf_writer.hpp"
#include "engine/core/error.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "test_scenes.hpp"
#include "world_compare.hpp"

namespace game {
namespace {

using namespace engine;
using testing::count;
using testing::expect_same_world;

std::filesystem::path fresh_folder(const std::string& name) {
    const std::filesystem::path folder = std::filesystem::path(ENGINE_TEST_OUTPUT_DIR) / "scenes" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

std::size_t lights_of_type(const SceneWorld& world, scene::LightType type) {
    std::size_t n = 0;
    world.registry.view<const scene::Light>().each([&](const scene::Light& light) { n += light.type == type; });
    return n;
}

std::set<scene::RenderingMode> modes_used(const SceneWorld& world) {
    std::set<scene::RenderingMode> modes;
    world.registry.view<const scene::MaterialRef>().each(
        [&](const scene::MaterialRef& ref) { modes.insert(world.materials.get(ref.material).mode); });
    return modes;
}

// The mixed scene against a copy with one value changed: what the comparison must catch.
void compare_mixed_with_a_change(const char* change) {
    const assets::SceneAsset asset = build_builtin_scene("mixed");
    assets::SceneAsset changed = asset;
    const std::string what = change;
    for (assets::NodeAsset& node : changed.nodes) {
        if (what == "light" && node.light) node.light->intensity += 0.01f;
        if (what == "camera" && node.camera) node.camera->far_plane += 1.0f;
        if (what == "transform" && !node.meshes.empty()) node.translation.y += 0.001f;
        if (what == "receive decals" && !node.meshes.empty()) node.receive_decals = false;
    }
    if (what == "decal") changed.nodes[1].decal = scene::Decal{};
    if (what == "material") changed.materials[3].supports_deferred = !changed.materials[3].supports_deferred;
    if (what == "mesh") changed.meshes[1].data.vertices[7].uv.x += 0.01f;
    if (what == "ambient") changed.environment.ambient.g += 0.01f;
    std::unique_ptr<SceneWorld> expected = make_scene_world("mixed", asset);
    std::unique_ptr<SceneWorld> actual = make_scene_world("mixed", changed);
    expect_same_world(*expected, *actual, change);
}

// The messages of the failures the comparison reports, intercepted so they do not fail this test.
std::vector<std::string> failures_for(const char* change) {
    ::testing::TestPartResultArray results;
    {
        ::testing::ScopedFakeTestPartResultReporter reporter(
            ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
        compare_mixed_with_a_change(change);
    }
    std::vector<std::string> messages;
    for (int i = 0; i < results.size(); ++i) messages.emplace_back(results.GetTestPartResult(i).message());
    return messages;
}

bool any_contains(const std::vector<std::string>& messages, const std::string& fragment) {
    return std::any_of(messages.begin(), messages.end(),
                       [&](const std::string& m) { return m.find(fragment) != std::string::npos; });
}

TEST(WorldComparison, CatchesAChangeInAnyComponent) {
    EXPECT_TRUE(failures_for("nothing").empty());
    for (const char* change : {"light", "camera", "transform", "material", "mesh", "receive decals", "decal"}) {
        EXPECT_TRUE(any_contains(failures_for(change), "no entity matches")) << change;
    }
    EXPECT_TRUE(any_contains(failures_for("ambient"), "ambient"));
}

class StoredScene : public ::testing::TestWithParam<std::string> {};

TEST_P(StoredScene, SurvivesWriteLoadAndInstantiate) {
    const std::string name = GetParam();
    const assets::SceneAsset asset = build_builtin_scene(name);
    const std::string path = (fresh_folder("round-trip-" + name) / (name + ".gltf")).string();
    assets::write_gltf(asset, path);
    std::unique_ptr<SceneWorld> from_code = make_scene_world(name, asset);
    std::unique_ptr<SceneWorld> from_file = make_scene_world(name, assets::load_gltf(path));
    expect_same_world(*from_code, *from_file, name + " written to " + path + " and loaded back");
}

TEST_P(StoredScene, CommittedFileMatchesTheCode) {
    const std::string name = GetParam();
    const std::string file = builtin_scene_file(name);
    ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing: run build/tools/make-scenes";
    std::unique_ptr<SceneWorld> from_code = make_scene_world(name, build_builtin_scene(name));
    std::unique_ptr<SceneWorld> from_file = make_scene_world(name, assets::load_gltf(file));
    expect_same_world(*from_code, *from_file,
                      file + " differs from game/builtin_scenes.cpp: run build/tools/make-scenes and commit the files");
}

TEST_P(StoredScene, MakeBuiltinSceneReadsTheFile) {
    // The world the demo gets by name is the file's, and equals the code's.
    const std::string name = GetParam();
    std::unique_ptr<SceneWorld> world = make_builtin_scene(name);
    std::unique_ptr<SceneWorld> from_code = make_scene_world(name, build_builtin_scene(name));
    EXPECT_EQ(world->name, name);
    expect_same_world(*from_code, *world, "make_builtin_scene(\"" + name + "\")");
}

INSTANTIATE_TEST_SUITE_P(AllStored, StoredScene, ::testing::ValuesIn(stored_scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             std::erase(name, '-');
                             return name;
                         });

class BuiltinScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinScene, MakesAWorldBothPathsCanPlan) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene(GetParam());
    EXPECT_EQ(world->name, GetParam());
    ASSERT_FALSE(world->camera.is_null());
    ASSERT_TRUE(world->registry.has<scene::Camera>(world->camera));
    const bool empty = GetParam() == "empty"; // the sky alone
    EXPECT_EQ(world->registry.count<scene::MeshRef>() == 0, empty);
    scene::update_world_transforms(world->registry);
    for (const render::RenderingPath path : {render::RenderingPath::Forward, render::RenderingPath::Deferred}) {
        render::PlanRequest request;
        request.camera = world->camera;
        request.view.path = path;
        request.environment = world->environment;
        const render::FramePlan plan = render::plan_frame(world->registry, world->materials, world->meshes, request);
        EXPECT_EQ(plan.stats.visible_objects == 0, empty) << render::path_name(path);
        if (empty) {
            // Only the sky (and in HDR the resolve): nothing else can change a pixel.
            ASSERT_NE(plan.find_pass(render::PassId::Skybox), nullptr);
            EXPECT_EQ(plan.find_pass(render::PassId::Reflections), nullptr);
            EXPECT_EQ(plan.find_pass(render::PassId::Lights), nullptr);
            EXPECT_EQ(plan.find_pass(render::PassId::Final), nullptr);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScene, ::testing::ValuesIn(builtin_scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             std::erase(name, '-');
                             return name;
                         });

TEST(BuiltinScenes, NamesAreTheSeedsAndStoredOnesAllButPeer) {
    const std::vector<std::string> seeds = {"demo",        "shadows",    "spotlights", "reflections", "mixed",
                                            "transparent", "manylights", "decals",     "peer"};
    std::vector<std::string> expected = seeds;
    for (const char* variant :
         {"reflections-inside-sharp", "reflections-middle-short", "reflections-one-probe", "empty"}) {
        expected.push_back(variant);
    }
    EXPECT_EQ(builtin_scene_names(), expected);
    std::vector<std::string> stored = seeds;
    stored.pop_back();
    EXPECT_EQ(stored_scene_names(), stored);
}

TEST(BuiltinScenes, UnknownNameErrorListsTheKnownOnes) {
    try {
        make_builtin_scene("no-such-scene");
        FAIL() << "expected engine::Error";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("no-such-scene"), std::string::npos) << message;
        for (const std::string& name : builtin_scene_names()) {
            EXPECT_NE(message.find(name), std::string::npos) << name << " missing from: " << message;
        }
    }
    EXPECT_THROW(build_builtin_scene("Demo"), Error); // names are exact
}

TEST(BuiltinScenes, ManyLightsHonoursTheLightCount) {
    for (const int n : {0, 1, 5, 32, 100}) {
        BuiltinSceneOptions options;
        options.lights = n;
        std::unique_ptr<SceneWorld> world = make_builtin_scene("manylights", options);
        EXPECT_EQ(lights_of_type(*world, scene::LightType::Point), std::size_t(n)) << n;
        EXPECT_EQ(world->registry.count<scene::Light>(), std::size_t(n)) << n;
        EXPECT_EQ(world->registry.count<scene::MeshRef>(), 50u) << "the objects do not change with the lights";
    }
    EXPECT_EQ(BuiltinSceneOptions{}.lights, 32);
    for (const int bad : {-1, kMaxManyLights + 1}) {
        BuiltinSceneOptions options;
        options.lights = bad;
        EXPECT_THROW(make_builtin_scene("manylights", options), Error) << bad;
    }
}

TEST(BuiltinScenes, SeedScenesKeepTheirCounts) {
    std::unique_ptr<SceneWorld> demo = make_builtin_scene("demo");
    EXPECT_EQ(demo->registry.count<scene::MeshRef>(), 13u);
    EXPECT_EQ(demo->meshes.size(), 3u); // plane, cube, sphere: the cubes share one mesh
    EXPECT_EQ(demo->materials.size(), 6u);
    EXPECT_EQ(lights_of_type(*demo, scene::LightType::Directional), 1u);

    std::unique_ptr<SceneWorld> shadows = make_builtin_scene("shadows");
    EXPECT_EQ(shadows->registry.count<scene::MeshRef>(), 66u);
    EXPECT_EQ(shadows->meshes.size(), 3u);
    EXPECT_EQ(shadows->materials.size(), 1u);
    EXPECT_EQ(lights_of_type(*shadows, scene::LightType::Directional), 2u);
    EXPECT_EQ(shadows->registry.count<scene::Light>(), 2u);
    EXPECT_EQ(shadows->environment.ambient, glm::vec3(0.0f));
}

TEST(BuiltinScenes, SpotlightsHasTenSpotsAndMultiPartLamps) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("spotlights");
    EXPECT_EQ(lights_of_type(*world, scene::LightType::Spot), 10u);
    EXPECT_EQ(world->registry.count<scene::Light>(), 10u);
    // floor + 12 objects + 2 lamp posts of two parts each (child entities of the post's node)
    EXPECT_EQ(world->registry.count<scene::MeshRef>(), 17u);
    std::size_t parts = 0;
    world->registry.view<const scene::Transform, const scene::MeshRef>().each(
        [&](const scene::Transform& t, const scene::MeshRef&) { parts += !t.parent.is_null(); });
    EXPECT_EQ(parts, 4u);
}

TEST(BuiltinScenes, ReflectionsHasThreeProbesAMirrorAndTheSkysAmbient) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("reflections");
    EXPECT_TRUE(world->environment.ambient_from_sky) << "Unity's ambient source \"Skybox\"";
    EXPECT_FLOAT_EQ(world->environment.sky_ambient_intensity, 0.3f);
    ASSERT_EQ(world->registry.count<scene::ReflectionProbe>(), 3u);
    scene::update_world_transforms(world->registry);
    std::vector<scene::Bounds> boxes;
    world->registry.view<const scene::ReflectionProbe, const scene::WorldTransform>().each(
        [&](const scene::ReflectionProbe& p, const scene::WorldTransform& w) {
            boxes.push_back(scene::probe_bounds(p, w.matrix));
        });
    const auto overlap = [](const scene::Bounds& a, const scene::Bounds& b) {
        return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y && a.min.z < b.max.z &&
               b.min.z < a.max.z;
    };
    int overlapping_pairs = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        int overlaps = 0;
        for (std::size_t j = 0; j < boxes.size(); ++j) overlaps += i != j && overlap(boxes[i], boxes[j]);
        overlapping_pairs += overlaps;
        EXPECT_GE(overlaps, 1) << "probe " << i << " overlaps nothing";
    }
    EXPECT_EQ(overlapping_pairs, 4) << "inside and outside do not overlap; the one between overlaps both";
    std::size_t mirrors = 0;
    world->registry.view<const scene::MaterialRef>().each([&](const scene::MaterialRef& ref) {
        const scene::Material& m = world->materials.get(ref.material);
        mirrors += m.metallic == 1.0f && m.smoothness == 1.0f;
    });
    EXPECT_EQ(mirrors, 2u) << "the mirrored sphere and the mirror floor";
}

TEST(BuiltinScenes, MixedHasDeferredAndForwardOnlySpheres) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("mixed");
    std::size_t deferred = 0, forward_only = 0;
    world->registry.view<const scene::MaterialRef>().each([&](const scene::MaterialRef& ref) {
        (world->materials.get(ref.material).supports_deferred ? deferred : forward_only) += 1;
    });
    EXPECT_EQ(deferred, 5u); // the floor and four spheres
    EXPECT_EQ(forward_only, 4u);
}

TEST(BuiltinScenes, TransparentUsesAllFourModes) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("transparent");
    const std::set<scene::RenderingMode> all = {scene::RenderingMode::Opaque, scene::RenderingMode::Cutout,
                                                scene::RenderingMode::Fade, scene::RenderingMode::Transparent};
    EXPECT_EQ(modes_used(*world), all);
}

// Decals of every kind on a lit floor, and inside one decal's box a box that receives decals
// beside one that does not.
TEST(BuiltinScenes, DecalsHasEveryKindOfDecalAndABoxThatReceivesNone) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("decals");
    scene::update_world_transforms(world->registry);
    std::size_t plain = 0, pictures = 0, normal_mapped = 0;
    std::vector<glm::mat4> boxes;
    world->registry.view<const scene::Decal, const scene::WorldTransform>().each(
        [&](const scene::Decal& decal, const scene::WorldTransform& w) {
            EXPECT_FALSE(scene::decal_problem(decal));
            boxes.push_back(w.matrix);
            if (!decal.albedo_texture.valid() && !decal.normal_map.valid()) ++plain;
            if (decal.albedo_texture.valid()) {
                const assets::TextureAsset& picture = world->textures.get(decal.albedo_texture);
                EXPECT_TRUE(picture.srgb) << picture.name;
                bool transparent = false, opaque = false;
                for (std::size_t i = 3; i < picture.mips[0].pixels.size(); i += 4) {
                    transparent |= picture.mips[0].pixels[i] == 0;
                    opaque |= picture.mips[0].pixels[i] == 255;
                }
                EXPECT_TRUE(transparent && opaque) << picture.name << ": a picture with alpha";
                ++pictures;
            }
            if (decal.normal_map.valid()) {
                EXPECT_FALSE(world->textures.get(decal.normal_map).srgb);
                ++normal_mapped;
            }
        });
    EXPECT_GE(plain, 1u);
    EXPECT_GE(pictures, 2u);
    EXPECT_GE(normal_mapped, 1u);
    // Which decal boxes hold a mesh's world bounds whole.
    const auto boxes_holding = [&](const scene::MeshRef& mesh, const glm::mat4& world_matrix) {
        std::size_t holding = 0;
        for (const glm::mat4& box : boxes) {
            const glm::mat4 to_box = glm::inverse(box) * world_matrix;
            bool inside = true;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 p((corner & 1) ? mesh.local_bounds.max.x : mesh.local_bounds.min.x,
                                  (corner & 2) ? mesh.local_bounds.max.y : mesh.local_bounds.min.y,
                                  (corner & 4) ? mesh.local_bounds.max.z : mesh.local_bounds.min.z);
                const glm::vec3 q = glm::vec3(to_box * glm::vec4(p, 1.0f));
                inside &= std::abs(q.x) <= 0.5f && std::abs(q.y) <= 0.5f && std::abs(q.z) <= 0.5f;
            }
            holding += inside;
        }
        return holding;
    };
    std::size_t receiving_inside = 0, refusing_inside = 0, refusing = 0;
    world->registry.view<const scene::MeshRef, const scene::WorldTransform>().each(
        [&](const scene::MeshRef& mesh, const scene::WorldTransform& w) {
            const bool inside = boxes_holding(mesh, w.matrix) > 0;
            refusing += !mesh.receive_decals;
            (mesh.receive_decals ? receiving_inside : refusing_inside) += inside;
        });
    EXPECT_EQ(refusing, 1u);
    EXPECT_EQ(refusing_inside, 1u) << "the box that receives no decals stands inside a decal's box";
    EXPECT_GE(receiving_inside, 1u) << "and so does one that receives them";
    EXPECT_EQ(world->registry.count<scene::MeshRef>(), 3u);
    std::size_t shadowed_suns = 0;
    world->registry.view<const scene::Light>().each([&](const scene::Light& light) {
        shadowed_suns += light.type == scene::LightType::Directional && light.shadows != scene::ShadowMode::None;
    });
    EXPECT_EQ(shadowed_suns, 1u);
}

TEST(BuiltinScenes, PeerIsTheSampleWorkload) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("peer");
    EXPECT_EQ(world->registry.count<scene::MeshRef>(), 7u); // 3 x the armor's 2 meshes + the floor
    EXPECT_EQ(world->meshes.size(), 3u) << "the three instances share the armor's meshes";
    EXPECT_EQ(lights_of_type(*world, scene::LightType::Point), 6u);
    EXPECT_EQ(world->registry.count<scene::Light>(), 6u);
    std::size_t triangles = 0;
    for (std::size_t m = 0; m + 1 < world->meshes.size(); ++m) triangles += world->meshes.all()[m].indices.size() / 3;
    EXPECT_EQ(triangles, 19217u);
    const scene::Camera& camera = world->registry.get<scene::Camera>(world->camera);
    EXPECT_FLOAT_EQ(camera.fov_y_degrees, 60.0f);
    EXPECT_FLOAT_EQ(camera.near_plane, 0.1f);
    EXPECT_FLOAT_EQ(camera.far_plane, 256.0f);
    // Our camera looks down -Z from in front of the models, towards them.
    scene::update_world_transforms(world->registry);
    const glm::mat4& eye = world->registry.get<scene::WorldTransform>(world->camera).matrix;
    const glm::vec3 forward = scene::world_forward(eye);
    const glm::vec3 to_models = glm::normalize(glm::vec3(0.0f, 0.0f, -8.0f / 3.0f) - scene::world_position(eye));
    EXPECT_GT(glm::dot(forward, to_models), 0.99f);
    // The sample's y points down: its light 2 at y = -1 is above our floor.
    bool found = false;
    world->registry.view<const scene::Light, const scene::WorldTransform>().each(
        [&](const scene::Light& light, const scene::WorldTransform& w) {
            if (light.range == 5.0f && light.color == glm::vec3(0.0f, 0.0f, 2.5f)) {
                found = true;
                EXPECT_FLOAT_EQ(scene::world_position(w.matrix).y, 1.0f);
            }
        });
    EXPECT_TRUE(found);
}

// The peer samples a 2048x2048 colour and normal map on its models and 1024x1024 ones on its
// floor: the scene's stand-ins match those sizes, with whole mip chains, and every material of
// the scene samples both.
TEST(BuiltinScenes, PeerSamplesTheSampleTextureSizes) {
    std::unique_ptr<SceneWorld> world = make_builtin_scene("peer");
    const auto textures = world->textures.all();
    ASSERT_EQ(textures.size(), 4u);
    const std::uint32_t sizes[] = {2048, 2048, 1024, 1024};
    for (std::size_t t = 0; t < textures.size(); ++t) {
        SCOPED_TRACE(textures[t].name);
        ASSERT_FALSE(textures[t].mips.empty());
        EXPECT_EQ(textures[t].mips[0].width, sizes[t]);
        EXPECT_EQ(textures[t].mips[0].height, sizes[t]);
        EXPECT_EQ(textures[t].mips.size(), 12u - (sizes[t] == 1024 ? 1u : 0u)) << "a whole chain down to 1x1";
        EXPECT_EQ(textures[t].srgb, t % 2 == 0) << "colour maps sRGB, normal maps linear";
    }
    // A normal map's texels are unit normals facing out of the surface (z > 0), not flat.
    const assets::RgbaImage& normals = textures[1].mips[0];
    std::size_t tilted = 0;
    for (std::size_t i = 0; i < normals.pixels.size(); i += 4 * 97) {
        const glm::vec3 n = glm::vec3(normals.pixels[i], normals.pixels[i + 1], normals.pixels[i + 2]) / 127.5f - 1.0f;
        EXPECT_NEAR(glm::length(n), 1.0f, 0.02f);
        EXPECT_GT(n.z, 0.0f);
        if (n.z < 0.99f) ++tilted;
    }
    EXPECT_GT(tilted, 0u) << "the bevels and rivets tilt some normals";
    ASSERT_EQ(world->materials.size(), 2u);
    for (const scene::Material& material : world->materials.materials()) {
        EXPECT_TRUE(material.albedo_texture.valid());
        EXPECT_TRUE(material.normal_map.valid());
    }
}

// The engine's render tests link no game library: they read the stored files and make the other
// built-in scenes themselves (tests/support/test_scenes.hpp). Each of those is the game's scene,
// entity by entity, its textures' every mip level included, so the engine's goldens of them are
// the demo's pictures.
class TestMadeScene : public ::testing::TestWithParam<std::string> {};

TEST_P(TestMadeScene, IsTheGamesScene) {
    const std::string name = GetParam();
    const assets::SceneAsset from_game = build_builtin_scene(name);
    const assets::SceneAsset from_tests = engine::testing::scene_asset(name);
    std::unique_ptr<SceneWorld> expected = make_scene_world(name, from_game);
    std::unique_ptr<SceneWorld> actual = make_scene_world(name, from_tests);
    expect_same_world(*expected, *actual, "tests/support/test_scenes.cpp's " + name + " against the game's");
    ASSERT_EQ(from_tests.textures.size(), from_game.textures.size());
    for (std::size_t t = 0; t < from_game.textures.size(); ++t) {
        SCOPED_TRACE(from_game.textures[t].name);
        EXPECT_EQ(from_tests.textures[t].srgb, from_game.textures[t].srgb);
        ASSERT_EQ(from_tests.textures[t].mips.size(), from_game.textures[t].mips.size());
        for (std::size_t m = 0; m < from_game.textures[t].mips.size(); ++m) {
            EXPECT_TRUE(from_tests.textures[t].mips[m].pixels == from_game.textures[t].mips[m].pixels) << "mip " << m;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(NotStored, TestMadeScene,
                         ::testing::Values("peer", "reflections-inside-sharp", "reflections-middle-short",
                                           "reflections-one-probe", "empty"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             std::erase(name, '-');
                             return name;
                         });

TEST(TestMadeScenes, KnowEveryBuiltInSceneAndTheStoredOnes) {
    EXPECT_EQ(engine::testing::builtin_scene_names(), builtin_scene_names());
    EXPECT_EQ(engine::testing::stored_scene_names(), stored_scene_names());
    for (const std::string& name : stored_scene_names()) {
        EXPECT_TRUE(std::filesystem::equivalent(engine::testing::stored_scene_file(name), builtin_scene_file(name)))
            << name;
    }
}

TEST(SceneFiles, OpenSceneTakesANameOrAFile) {
    const std::string file = builtin_scene_file("mixed");
    std::unique_ptr<SceneWorld> by_file = open_scene(file);
    EXPECT_EQ(by_file->name, file);
    std::unique_ptr<SceneWorld> by_name = open_scene("mixed");
    expect_same_world(*by_name, *by_file, "open_scene by name and by file");
    EXPECT_THROW(load_scene_file(file + ".txt"), Error);
    EXPECT_THROW(open_scene("missing-file.gltf"), Error);
}

TEST(SceneFiles, AFileWithoutACameraGetsOneThatSeesEverything) {
    assets::SceneAsset asset = build_builtin_scene("mixed");
    std::erase_if(asset.nodes, [](const assets::NodeAsset& node) { return node.camera.has_value(); });
    const std::string path = (fresh_folder("no-camera") / "no-camera.gltf").string();
    assets::write_gltf(asset, path);
    std::unique_ptr<SceneWorld> world = load_scene_file(path);
    ASSERT_FALSE(world->camera.is_null());
    EXPECT_EQ(world->registry.count<scene::Camera>(), 1u);
    scene::update_world_transforms(world->registry);
    render::PlanRequest request;
    request.camera = world->camera;
    request.view.path = render::RenderingPath::Forward;
    const render::FramePlan plan = render::plan_frame(world->registry, world->materials, world->meshes, request);
    EXPECT_EQ(plan.stats.visible_objects, world->registry.count<scene::MeshRef>());
}

} // namespace
} // namespace game
