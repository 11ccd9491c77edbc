#include "engine/render/render_data.hpp"

namespace engine::render {

void RenderableSoa::clear() {
    world_bounds.clear();
    mesh.clear();
    material.clear();
    mirrored.clear();
    switches.clear();
}

void RenderableSoa::reserve(std::size_t n) {
    world_bounds.reserve(n);
    mesh.reserve(n);
    material.reserve(n);
    mirrored.reserve(n);
    switches.reserve(n);
}

void LightSoa::clear() {
    type.clear();
    position.clear();
    direction.clear();
    color.clear();
    range.clear();
    spot_angle_degrees.clear();
    shadow.clear();
}

void LightSoa::push_back(scene::LightType t, const glm::vec3& pos, const glm::vec3& dir, const glm::vec3& col, float r,
                         float spot_angle, const LightShadow& shadows) {
    type.push_back(t);
    shadow.push_back(shadows);
    position.push_back(pos);
    direction.push_back(dir);
    color.push_back(col);
    range.push_back(r);
    spot_angle_degrees.push_back(spot_angle);
}

void ProbeSoa::clear() {
    box.clear();
    importance.clear();
    blend_distance.clear();
    box_projection.clear();
    position.clear();
    resolution.clear();
    clip_planes.clear();
    type.clear();
    refresh.clear();
    time_slicing.clear();
}

void DecalSoa::clear() {
    world.clear();
    color.clear();
    albedo_map.clear();
    normal_map.clear();
    angle_fade.clear();
}

} // namespace engine::render
