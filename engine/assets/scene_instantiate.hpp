#pragma once
// instantiate_scene: SceneAsset (plain data from a file or from code) -> entities in a registry.
//
//   node i               -> entity nodes[i]: Transform (TRS, parent = the parent node's entity),
//                           Name (the node's), plus Light / Camera / ReflectionProbe / Decal when
//                           the node has them
//   a node with one mesh -> MeshRef + MaterialRef on the node's entity itself
//   a node with several  -> one child entity per mesh (identity Transform, parent = the node's
//                           entity, Name "<node> (mesh i)")
//
// The asset's tables are appended to the caller's: meshes to the MeshLibrary (MeshAssets with
// identical geometry share one entry), materials to the MaterialTable (a mesh without a material
// gets one default Material, added once per call), textures to the TextureLibrary (material and
// decal texture handles are rebased onto it). Several scenes can therefore be instantiated into one
// world. The asset is checked first: on a bad index nothing has been created.
#include <vector>

#include "engine/assets/scene_asset.hpp"
#include "engine/assets/texture_library.hpp"
#include "engine/ecs/registry.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/scene/material.hpp"

namespace engine::assets {

struct InstantiatedScene {
    std::vector<ecs::Entity> nodes;           // the entity of each NodeAsset, by node index
    ecs::Entity camera = ecs::Entity::null(); // the first node (in node order) with a camera
    EnvironmentAsset environment;             // the renderer's Environment holds the same fields
};

// Checks what instantiate_scene and write_gltf rely on: every index in range (materials, meshes,
// textures, triangle indices into their mesh's vertices), triangle lists, parents before children,
// cameras that can render and decals whose values scene::decal_problem accepts.
// Throws engine::Error naming asset.source and the node, mesh or material.
void check_scene_asset(const SceneAsset& asset);

// Throws what check_scene_asset throws.
InstantiatedScene instantiate_scene(const SceneAsset& asset, ecs::Registry& registry, geometry::MeshLibrary& meshes,
                                    scene::MaterialTable& materials, TextureLibrary& textures);
// The same, moving the asset's pixels and vertices into the libraries instead of copying them:
// a loaded scene is then held once, not twice until the asset goes. The asset's textures and
// meshes are left empty; on a bad asset nothing is moved.
InstantiatedScene instantiate_scene(SceneAsset&& asset, ecs::Registry& registry, geometry::MeshLibrary& meshes,
                                    scene::MaterialTable& materials, TextureLibrary& textures);

} // namespace engine::assets
