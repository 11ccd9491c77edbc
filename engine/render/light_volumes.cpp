#include "engine/render/light_volumes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/core/assert.hpp"
#include "engine/geometry/primitives.hpp"

namespace engine::render {
namespace {

// Batch groups in draw order: the volumes and the batches are laid out in this order.
enum Group : std::uint32_t {
    kFullScreen,
    kSphereStencil,
    kSphereNoStencil,
    kPyramidStencil,
    kPyramidNoStencil,
    kGroupCount
};

struct SphereMeasure {
    float inradius;     // closest face plane
    float circumradius; // furthest vertex
};

SphereMeasure measure_light_sphere() {
    const geometry::MeshData mesh = geometry::make_icosphere(kLightSphereRadius, kLightSphereSubdivisions);
    SphereMeasure measure{std::numeric_limits<float>::infinity(), 0.0f};
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[i]].position;
        const glm::vec3 b = mesh.vertices[mesh.indices[i + 1]].position;
        const glm::vec3 c = mesh.vertices[mesh.indices[i + 2]].position;
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        measure.inradius = std::min(measure.inradius, std::abs(glm::dot(normal, a)));
    }
    for (const geometry::Vertex& vertex : mesh.vertices) {
        measure.circumradius = std::max(measure.circumradius, glm::length(vertex.position));
    }
    ENGINE_ASSERT(measure.inradius > 0.0f && measure.inradius <= measure.circumradius,
                  "the light sphere mesh must enclose its centre");
    return measure;
}

const SphereMeasure& light_sphere() {
    static const SphereMeasure measure = measure_light_sphere();
    return measure;
}

glm::vec3 unit_direction(glm::vec3 direction) {
    const float length_squared = glm::dot(direction, direction);
    // A zero direction comes from a zero-scaled transform; -Z is a light's local forward.
    if (!(length_squared > 0.0f)) return {0.0f, 0.0f, -1.0f};
    return direction / std::sqrt(length_squared);
}

float view_depth(const glm::mat4& view, glm::vec3 point) { return -(view * glm::vec4(point, 1.0f)).z; }

Group group_of(const LightVolume& volume) {
    switch (volume.kind) {
        case LightVolumeKind::FullScreen:
            return kFullScreen;
        case LightVolumeKind::Sphere:
            return volume.crosses_near_plane ? kSphereNoStencil : kSphereStencil;
        case LightVolumeKind::Pyramid:
            return volume.crosses_near_plane ? kPyramidNoStencil : kPyramidStencil;
    }
    return kFullScreen;
}

LightVolumeKind kind_of(std::uint32_t group) {
    if (group == kSphereStencil || group == kSphereNoStencil) return LightVolumeKind::Sphere;
    if (group == kPyramidStencil || group == kPyramidNoStencil) return LightVolumeKind::Pyramid;
    return LightVolumeKind::FullScreen;
}

} // namespace

float icosphere_inradius() { return light_sphere().inradius; }

glm::mat4 point_light_volume_model(glm::vec3 position, float range) {
    // Scaled so the closest face plane sits at `range`: the polyhedron then contains the sphere.
    const float scale = range / light_sphere().inradius;
    glm::mat4 model{scale};
    model[3] = glm::vec4(position, 1.0f);
    return model;
}

glm::mat4 spot_light_volume_model(glm::vec3 position, glm::vec3 direction, float range, float spot_angle_degrees) {
    const float half =
        std::clamp(glm::radians(spot_angle_degrees * 0.5f), 0.0f, glm::radians(kMaxSpotHalfAngleDegrees));
    const float width = range * std::tan(half);
    // Rotation taking the pyramid's -Z to the light's direction; the roll about the axis is free,
    // since the base square contains the cone's circle in any roll.
    const glm::vec3 z = -unit_direction(direction);
    const glm::vec3 helper = std::abs(z.y) < 0.999f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 x = glm::normalize(glm::cross(helper, z));
    const glm::vec3 y = glm::cross(z, x);
    glm::mat4 model{1.0f};
    model[0] = glm::vec4(x * width, 0.0f);
    model[1] = glm::vec4(y * width, 0.0f);
    model[2] = glm::vec4(z * range, 0.0f);
    model[3] = glm::vec4(position, 1.0f);
    return model;
}

void build_light_volumes(const LightSoa& lights, std::span<const std::uint32_t> visible, const ViewInfo& view,
                         LightVolumeSet& out, std::span<const std::uint32_t> light_shadow) {
    const std::size_t n = visible.size();
    ENGINE_ASSERT(n <= std::numeric_limits<std::uint32_t>::max(), "light indices must fit in 32 bits");
    out.batches.clear();
    // The first half holds the volumes in light order, the second half receives them grouped (a
    // stable counting sort); the vector doubles as the scratch, so a warm set does not allocate.
    out.volumes.resize(2 * n);
    // Each group's unshadowed volumes, then its shadowed ones (slot 2 g + 1), which are a batch each.
    std::array<std::uint32_t, 2 * kGroupCount> group_size{};
    std::vector<std::uint8_t>& volume_shadowed = out.scratch;
    volume_shadowed.assign(n, 0);
    const auto slot_of = [&](std::size_t i) { return 2 * group_of(out.volumes[i]) + volume_shadowed[i]; };
    const SphereMeasure& sphere = light_sphere();

    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t index = visible[i];
        ENGINE_ASSERT(index < lights.size(), "a visible light index is past the end of the lights");
        LightVolume& volume = out.volumes[i];
        volume.light = index;
        if (lights.type[index] == scene::LightType::Point) {
            volume.kind = LightVolumeKind::Sphere;
            volume.model = point_light_volume_model(lights.position[index], lights.range[index]);
            // Any part of the polyhedron closer than the near plane: its vertices reach the
            // circumscribed radius, beyond the light's range.
            const float reach = lights.range[index] * sphere.circumradius / sphere.inradius;
            volume.crosses_near_plane = view_depth(view.view, lights.position[index]) - reach < view.near_plane;
        } else if (lights.type[index] == scene::LightType::Spot) {
            volume.kind = LightVolumeKind::Pyramid;
            volume.model = spot_light_volume_model(lights.position[index], lights.direction[index], lights.range[index],
                                                   lights.spot_angle_degrees[index]);
            // Depth is linear, so over the convex pyramid its minimum is at one of the 5 corners
            // (a camera inside the pyramid is caught too: its depth 0 lies between the corners').
            float nearest = view_depth(view.view, lights.position[index]);
            for (const float cx : {-1.0f, 1.0f}) {
                for (const float cy : {-1.0f, 1.0f}) {
                    const glm::vec3 corner = glm::vec3(volume.model * glm::vec4(cx, cy, -1.0f, 1.0f));
                    nearest = std::min(nearest, view_depth(view.view, corner));
                }
            }
            volume.crosses_near_plane = nearest < view.near_plane;
        } else {
            volume.kind = LightVolumeKind::FullScreen;
            volume.model = glm::mat4{1.0f};
            volume.crosses_near_plane = false;
        }
        volume_shadowed[i] = index < light_shadow.size() && light_shadow[index] != kNoShadow ? 1 : 0;
        ++group_size[slot_of(i)];
    }

    std::array<std::uint32_t, 2 * kGroupCount> cursor{};
    std::uint32_t first = 0;
    for (std::uint32_t slot = 0; slot < 2 * kGroupCount; ++slot) {
        cursor[slot] = first;
        const auto g = static_cast<Group>(slot / 2);
        const bool stencil = g == kSphereStencil || g == kPyramidStencil;
        if (slot % 2 == 0) {
            if (group_size[slot] > 0) {
                out.batches.push_back(LightVolumeBatch{kind_of(g), stencil, first, group_size[slot], false});
            }
        } else {
            for (std::uint32_t k = 0; k < group_size[slot]; ++k) {
                out.batches.push_back(LightVolumeBatch{kind_of(g), stencil, first + k, 1, true});
            }
        }
        first += group_size[slot];
    }
    for (std::size_t i = 0; i < n; ++i) out.volumes[n + cursor[slot_of(i)]++] = out.volumes[i];
    std::copy(out.volumes.begin() + static_cast<std::ptrdiff_t>(n), out.volumes.end(), out.volumes.begin());
    out.volumes.resize(n);
}

} // namespace engine::render
