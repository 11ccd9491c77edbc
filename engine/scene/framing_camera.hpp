#pragma once
// A camera for a world that has none (a scene file without a camera): the demo's scene loading and
// the engine's render tests make it the same way, so both see a file from the same place.
#include <string>

#include "engine/ecs/registry.hpp"

namespace engine::scene {

// Updates the world transforms, then adds an entity with a Transform and a Camera (60 degrees)
// in front of and above every renderable's world box (a box that is not finite, such as one
// scaled to infinity, is left out), seeing all of it; a world that draws nothing is framed as a
// 2-unit box at the origin. Returns the camera entity. Throws engine::Error naming `what` when no
// renderable camera frames the boxes (scene::camera_problem).
ecs::Entity add_framing_camera(ecs::Registry& registry, const std::string& what);

} // namespace engine::scene
