#pragma once

// update_world_transforms: Transform (local, with parent) -> WorldTransform (world matrix).
//
// Runs over every entity with a Transform, in Transform's dense order, and computes
// world = parent's world * local. Parents may be created after their children and appear anywhere
// in the storage: each chain is walked up to a known ancestor first, so every matrix is computed
// once per call and the result is deterministic. Entities without a WorldTransform get one.
//
// Parents that are gone: a parent handle that is stale (destroyed) or names an entity without a
// Transform makes the child a root for this update (world = local); the count is reported in
// `orphans`, so a game can log it or clean up. Destroying a parent is ordinary at runtime, hence no
// error.
// Cycles: a parent chain that loops (a -> b -> a, or a -> a) has no world matrix: the call throws
// engine::Error naming the entities of the loop and writes no WorldTransform at all.

#include "engine/ecs/registry.hpp"

#include <cstddef>

namespace engine::scene {

struct TransformUpdateResult {
    std::size_t updated = 0; // entities whose WorldTransform was written
    std::size_t orphans = 0; // of those, how many had a parent that is gone (treated as roots)
};

TransformUpdateResult update_world_transforms(ecs::Registry& registry);

} // namespace engine::scene
