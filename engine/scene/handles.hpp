#pragma once

// Ids of shared resources that components refer to. A component stores a handle, never a pointer:
// components stay plain data that can be copied, compared and extracted for rendering. An invalid
// (default) handle means "none", e.g. a material without an albedo texture.

#include "engine/core/handle.hpp"
#include "engine/geometry/mesh_handle.hpp"

namespace engine::scene {

using MeshHandle = geometry::MeshHandle;           // a mesh in the MeshLibrary (engine/geometry)
using TextureHandle = Handle<struct TextureTag>;   // a texture in the asset texture table
using MaterialHandle = Handle<struct MaterialTag>; // a Material in a MaterialTable (material.hpp)

} // namespace engine::scene
