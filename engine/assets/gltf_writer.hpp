#pragma once
// write_gltf: SceneAsset -> a glTF 2.0 file that load_gltf (gltf_loader.hpp) reads back into the
// same SceneAsset, with our extras (assets/README.md at the repository root, engine/assets/README.md).
//
// For path "dir/NAME.gltf" it writes:
//   dir/NAME.gltf           the JSON: one glTF mesh per distinct list of node meshes, one primitive
//                           per MeshAsset; identical geometry shares its accessors
//   dir/NAME.bin            every vertex attribute (POSITION with min/max, NORMAL, TANGENT,
//                           TEXCOORD_0) and index list, one tightly packed buffer view each
//   dir/NAME_textureI.png   texture I's full-size image (load_gltf rebuilds the mip chain)
// Each file is written to a temporary name and renamed into place, the .gltf last, so a failed
// write never leaves a half-written file nor a .gltf pointing at a missing buffer.
//
// What glTF cannot hold is not written: the camera's hdr and path override, light shadows, a
// texture's srgb flag (glTF implies it from the slot) and the alpha cutoff of non-cutout materials.
#include <string>

#include "engine/assets/scene_asset.hpp"

namespace engine::assets {

// Throws engine::Error naming the path when the path does not end in ".gltf", when the scene fails
// check_scene_asset (scene_instantiate.hpp) or has a mesh without vertices, or when a file cannot be
// written.
void write_gltf(const SceneAsset& scene, const std::string& path);

} // namespace engine::assets
