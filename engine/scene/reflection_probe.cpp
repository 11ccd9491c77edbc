#include "engine/scene/reflection_probe.hpp"

namespace engine::scene {

Bounds probe_bounds(const ReflectionProbe& probe, const glm::mat4& world) noexcept {
    const glm::vec3 center = glm::vec3(world[3]) + probe.center_offset;
    const glm::vec3 half = probe.box_size * 0.5f;
    return Bounds{center - half, center + half};
}

} // namespace engine::scene
