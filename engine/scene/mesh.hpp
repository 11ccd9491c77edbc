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
    // Unity's renderer switches: whether the mesh casts shadows (is drawn into shadow maps) and
    // whether shadows fall on it.
    bool cast_shadows = true;
    bool receive_shadows = true;
    // Whether decals (decal.hpp) paint the mesh's surface (Unity HDRP's "receive decals").
    bool receive_decals = true;
};

} // namespace engine::scene
