#pragma once
// The scenes the demo knows by name, and scene files. Every built-in scene is a SceneAsset built in
// code (build_builtin_scene); all but `peer` are also stored as glTF files under assets/scenes
// (written by build/tools/make-scenes, see assets/README.md). A SceneWorld is a SceneAsset
// instantiated: an ECS registry plus the tables its components refer to (meshes, materials,
// textures) and the lighting environment.
//
//   make_builtin_scene("reflections")   assets/scenes/reflections.gltf when it exists, else the code
//   load_scene_file("some/file.gltf")   any glTF file
//   open_scene(name_or_file)            what the demo's --scene does: a .gltf/.glb path or a name
#include <memory>
#include <string>
#include <vector>

#include "engine/assets/scene_asset.hpp"
#include "engine/assets/texture_library.hpp"
#include "engine/ecs/registry.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/material.hpp"

namespace game {

struct SceneWorld {
    std::string name;
    engine::ecs::Registry registry;
    engine::geometry::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    engine::assets::TextureLibrary textures; // material texture handles index it: upload_textures(textures.all())
    engine::render::Environment environment;
    engine::ecs::Entity camera = engine::ecs::Entity::null();
};

inline constexpr int kDefaultManyLights = 32;
inline constexpr int kMaxManyLights = 65536;

struct BuiltinSceneOptions {
    int lights = kDefaultManyLights; // manylights: how many point lights (0..kMaxManyLights)
};

// Every built-in scene, in a fixed order: demo, shadows, spotlights, reflections, mixed,
// transparent, manylights, decals, peer, then the Reflections scene's probe variants (the tutorial's
// fixes: reflections-inside-sharp, reflections-middle-short; and reflections-one-probe), then
// empty (the sky alone).
std::vector<std::string> builtin_scene_names();
// The built-in scenes stored as files under assets/scenes: all but peer (built in code around the
// armor model of assets/models/armor, whose file the loader would refuse to reach from scenes/).
std::vector<std::string> stored_scene_names();
// Where a stored scene's file is: <data>/assets/scenes/NAME.gltf (engine/core/data_paths.hpp).
std::string builtin_scene_file(const std::string& name);

// The scene as data, built in code. peer loads assets/models/armor/armor.gltf. Throws
// engine::Error for an unknown name (listing the known ones), an out-of-range options.lights, or
// a model that cannot be loaded.
engine::assets::SceneAsset build_builtin_scene(const std::string& name, const BuiltinSceneOptions& options = {});

// The stored file when there is one (manylights only with the default light count), else
// build_builtin_scene. Throws what build_builtin_scene and load_gltf throw.
std::unique_ptr<SceneWorld> make_builtin_scene(const std::string& name, const BuiltinSceneOptions& options = {});

// Any .gltf/.glb file; the world is named after the path. A file without a camera gets one that
// frames everything it draws. Throws engine::Error naming the file.
std::unique_ptr<SceneWorld> load_scene_file(const std::string& path);

// A path ending in .gltf or .glb is loaded as a file, anything else is a built-in scene name.
std::unique_ptr<SceneWorld> open_scene(const std::string& name_or_file, const BuiltinSceneOptions& options = {});

// Instantiates `asset` into a new world called `name` (what the functions above end with). By
// value: an asset handed over (a temporary, std::move) has its pixels and vertices moved into the
// world, so a loaded scene is never held twice.
std::unique_ptr<SceneWorld> make_scene_world(const std::string& name, engine::assets::SceneAsset asset);

} // namespace game
