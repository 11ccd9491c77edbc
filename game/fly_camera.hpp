#pragma once
// The demo's fly camera as pure math: input state + elapsed time -> a camera pose. No window or
// GPU here, so every key and the mouse look are unit-tested. Conventions as engine/scene: +Y up,
// the camera looks down its local -Z; yaw turns about world +Y, pitch about the camera's +X.
#include <glm/ext/quaternion_float.hpp>
#include <glm/vec3.hpp>

#include "engine/scene/transform.hpp"

namespace game {

struct FlyInput {
    bool forward = false, back = false;     // W, S
    bool left = false, right = false;       // A, D
    bool down = false, up = false;          // Q, E (world down/up, as in Unity's scene view)
    bool fast = false;                      // shift: kFastFactor times the speed
    bool look = false;                      // right mouse button held: mouse motion turns the camera
    float mouse_dx = 0.0f, mouse_dy = 0.0f; // pixels; right and down are positive
    float scroll = 0.0f;                    // wheel steps; each scales the speed by kScrollFactor
};

struct FlyCamera {
    glm::vec3 position{0.0f};
    float yaw = 0.0f;   // radians; 0 looks down -Z, positive turns left (towards -X)
    float pitch = 0.0f; // radians; positive looks up, kept within +-kMaxPitch
    float speed = 4.0f; // world units per second

    static constexpr float kFastFactor = 4.0f;
    static constexpr float kScrollFactor = 1.25f;
    static constexpr float kMinSpeed = 0.05f;
    static constexpr float kMaxSpeed = 500.0f;
    static constexpr float kRadiansPerPixel = 0.004f;
    static constexpr float kMaxPitch = 1.55f; // just short of straight up/down, where yaw degenerates

    glm::quat orientation() const;
    glm::vec3 forward() const; // the -Z axis of orientation()
    glm::vec3 right() const;   // the +X axis
};

// The fly camera that matches a transform's pose (roll dropped) at the transform's speed default.
FlyCamera fly_camera_from(const engine::scene::Transform& transform);
// Moves and turns by `seconds` of `input`. Opposite keys cancel; diagonal moves are not faster.
void update_fly_camera(FlyCamera& camera, const FlyInput& input, float seconds);
// Writes the pose into a transform (position and rotation; scale and parent untouched).
void apply_fly_camera(const FlyCamera& camera, engine::scene::Transform& transform);

} // namespace game
