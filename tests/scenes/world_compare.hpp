#pragma once
// Compares two SceneWorlds entity by entity: what a scene file gives back against what the code
// builds. Every entity with a Transform becomes a record (world matrix, mesh, material, light,
// camera, probe, decal); each expected record must find an equal actual one (in order when the orders
// agree, anywhere otherwise: a loader may renumber nodes), and the counts must agree.
#include <gtest/gtest.h>

#include <string>

#include "builtin_scenes.hpp"

namespace game::testing {

// Adds a gtest failure for each difference; `what` names the comparison in the messages.
void expect_same_world(SceneWorld& expected, SceneWorld& actual, const std::string& what);

// How many entities have the component (renderables = MeshRef).
struct WorldCounts {
    std::size_t entities = 0, renderables = 0, lights = 0, cameras = 0, probes = 0, decals = 0;
};
WorldCounts count(const SceneWorld& world);

} // namespace game::testing
