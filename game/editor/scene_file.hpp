#pragma once
// Save: an edited world back to a SceneAsset, and so to a glTF file that --scene loads again
// (engine/assets/gltf_writer.hpp), every entity a node in entity order (parents moved before
// their children where a reparent put them after), with its name, transform, mesh and material,
// light, camera, reflection probe and decal, and the world's environment.
#include <string>

#include "engine/assets/scene_asset.hpp"

namespace game {
struct SceneWorld;
}

namespace game::editor {

// Throws engine::Error when a mesh's or a texture's CPU copy was released (an edited world keeps
// them: DemoOptions::edit).
engine::assets::SceneAsset scene_asset_of(const SceneWorld& world);

// scene_asset_of, then write_gltf; throws what they throw (a path not ending in .gltf, a folder
// that cannot be written), and then no file is left half-written.
void save_world(const SceneWorld& world, const std::string& path);

} // namespace game::editor
