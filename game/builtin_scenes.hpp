#pragma once
// The scenes the demo knows by name, built in code. Each is an ECS registry plus the tables its
// components refer to (meshes, materials) and the lighting environment.
#include <memory>
#include <string>
#include <vector>

#include "engine/assets/mesh_data.hpp"
#include "engine/ecs/registry.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/material.hpp"

namespace game {

struct SceneWorld {
    std::string name;
    engine::ecs::Registry registry;
    engine::assets::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    engine::render::Environment environment;
    engine::ecs::Entity camera = engine::ecs::Entity::null();
};

std::vector<std::string> builtin_scene_names();

// Throws engine::Error naming the scene and listing the known ones when `name` is not one of them.
std::unique_ptr<SceneWorld> make_builtin_scene(const std::string& name);

} // namespace game
