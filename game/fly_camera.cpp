#include "fly_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

namespace game {

glm::quat FlyCamera::orientation() const {
    const glm::quat turn = glm::angleAxis(yaw, glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::quat tilt = glm::angleAxis(pitch, glm::vec3(1.0f, 0.0f, 0.0f));
    return turn * tilt;
}

glm::vec3 FlyCamera::forward() const { return orientation() * glm::vec3(0.0f, 0.0f, -1.0f); }
glm::vec3 FlyCamera::right() const { return orientation() * glm::vec3(1.0f, 0.0f, 0.0f); }

FlyCamera fly_camera_from(const engine::scene::Transform& transform) {
    FlyCamera camera;
    camera.position = transform.position;
    const glm::vec3 f = glm::normalize(transform.rotation * glm::vec3(0.0f, 0.0f, -1.0f));
    camera.yaw = std::atan2(-f.x, -f.z);
    camera.pitch = std::clamp(std::asin(std::clamp(f.y, -1.0f, 1.0f)), -FlyCamera::kMaxPitch, FlyCamera::kMaxPitch);
    return camera;
}

void update_fly_camera(FlyCamera& camera, const FlyInput& input, float seconds) {
    if (input.scroll != 0.0f) {
        camera.speed = std::clamp(camera.speed * std::pow(FlyCamera::kScrollFactor, input.scroll), FlyCamera::kMinSpeed,
                                  FlyCamera::kMaxSpeed);
    }
    if (input.look) {
        // Moving the mouse right turns right (negative yaw); down looks down.
        camera.yaw -= input.mouse_dx * FlyCamera::kRadiansPerPixel;
        camera.pitch = std::clamp(camera.pitch - input.mouse_dy * FlyCamera::kRadiansPerPixel, -FlyCamera::kMaxPitch,
                                  FlyCamera::kMaxPitch);
        camera.yaw = std::remainder(camera.yaw, 2.0f * glm::pi<float>());
    }
    const auto axis = [](bool negative, bool positive) { return (positive ? 1.0f : 0.0f) - (negative ? 1.0f : 0.0f); };
    const glm::vec3 move = camera.forward() * axis(input.back, input.forward) +
                           camera.right() * axis(input.left, input.right) +
                           glm::vec3(0.0f, 1.0f, 0.0f) * axis(input.down, input.up);
    const float length = glm::length(move);
    if (length > 0.0f && seconds > 0.0f) {
        const float speed = camera.speed * (input.fast ? FlyCamera::kFastFactor : 1.0f);
        camera.position += move / length * speed * seconds;
    }
}

void apply_fly_camera(const FlyCamera& camera, engine::scene::Transform& transform) {
    transform.position = camera.position;
    transform.rotation = camera.orientation();
}

} // namespace game
