#pragma once
// The one mesh handle: a MeshLibrary's index, typed (engine/core/handle.hpp). Scenes store it in
// MeshRef (engine/scene), the library hands it out and takes it back. The frame plan names meshes by
// the bare index (render::MeshId), as it names materials and objects, for the GPU.
#include "engine/core/handle.hpp"

namespace engine::geometry {

using MeshHandle = Handle<struct MeshTag>;

} // namespace engine::geometry
