#pragma once

// MeshRef: the entity draws this mesh. The vertex data lives in the asset mesh table; the
// component only names it, plus the mesh's local-space bounds so culling needs no asset lookup.
// The material to draw it with is the entity's MaterialRef (material.hpp).

#include "engine/scene/bounds.hpp"
#include "engine/scene/handles.hpp"

namespace engine::scene {

struct MeshRef {
    MeshHandle mesh;
    Bounds local_bounds;
};

} // namespace engine::scene
