#pragma once
// Scene worlds for the engine's tests, made from engine libraries alone (no game/): a glTF file
// loaded with assets::load_gltf and instantiated with assets::instantiate_scene, with a framing
// camera (scene::add_framing_camera) when the file has none: what the demo's scene loading does
// (game/builtin_scenes.cpp, make_scene_world), so a test renders what the demo renders.
//
// The demo's built-in scenes by name (scene_asset): the ones stored under assets/scenes are read
// from their files; the others are made here: the Reflections scene's probe states from its file
// with the probes changed as the game changes them, `empty` (a camera and the sky), and `peer`
// (the armor model of assets/models/armor with its stand-in textures, a copy of the game's code).
// tests/scenes/scene_files_test.cpp holds each of those against the game's own scene, so a change
// in the game that these do not follow fails there.
#include <memory>
#include <string>
#include <vector>

#include "engine/assets/scene_asset.hpp"
#include "engine/assets/texture_library.hpp"
#include "engine/ecs/registry.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/material.hpp"

namespace engine::testing {

// A SceneAsset instantiated: the registry, the tables its components refer to, the lighting
// environment and the camera (the fields of the demo's game::SceneWorld).
struct TestScene {
    std::string name;
    ecs::Registry registry;
    geometry::MeshLibrary meshes;
    scene::MaterialTable materials;
    assets::TextureLibrary textures; // material texture handles index it: upload_textures(textures.all())
    render::Environment environment;
    ecs::Entity camera = ecs::Entity::null();
};

// Instantiates `asset` into a new world called `name`; a world without a camera gets one that
// frames what it draws. Throws what instantiate_scene and add_framing_camera throw.
std::unique_ptr<TestScene> make_test_scene(const std::string& name, const assets::SceneAsset& asset);

// Any .gltf/.glb file (the world is named after the path). Throws engine::Error naming the file.
std::unique_ptr<TestScene> load_test_scene(const std::string& path);

// The demo's built-in scenes that are stored as files: demo, shadows, spotlights, reflections,
// mixed, transparent, manylights (32 lights), decals.
std::vector<std::string> stored_scene_names();
// assets/scenes/NAME.gltf in the source tree.
std::string stored_scene_file(const std::string& name);

// Every built-in scene name the demo knows, in its order: the stored ones, then peer,
// reflections-inside-sharp, reflections-middle-short, reflections-one-probe, empty.
std::vector<std::string> builtin_scene_names();

// The built-in scene `name` as data (see above). Throws engine::Error for a name it does not know.
assets::SceneAsset scene_asset(const std::string& name);

// A path ending in .gltf or .glb is loaded as a file, anything else is scene_asset(name).
std::unique_ptr<TestScene> open_test_scene(const std::string& name_or_file);

} // namespace engine::testing
