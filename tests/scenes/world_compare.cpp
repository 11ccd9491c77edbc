#include "world_compare.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

namespace game::testing {
namespace {

using namespace engine;

constexpr float kTransformTolerance = 1e-5f;
constexpr float kValueTolerance = 1e-5f;
constexpr float kAngleTolerance = 1e-3f; // degrees, after a trip through radians

struct Record {
    ecs::Entity entity;
    glm::mat4 world{1.0f};
    const geometry::MeshData* mesh = nullptr;
    scene::Bounds bounds;
    bool cast_shadows = true, receive_shadows = true, receive_decals = true;
    const scene::Material* material = nullptr;
    const assets::TextureAsset* textures[4] = {};
    std::optional<scene::Light> light;
    std::optional<scene::Camera> camera;
    std::optional<scene::ReflectionProbe> probe;
    std::optional<scene::Decal> decal;
    const assets::TextureAsset* decal_textures[2] = {}; // albedo, normal map
    bool main_camera = false;
};

bool near(float a, float b, float tolerance = kValueTolerance) { return std::abs(a - b) <= tolerance; }
template <int N>
bool near(const glm::vec<N, float>& a, const glm::vec<N, float>& b, float tolerance = kValueTolerance) {
    for (int i = 0; i < N; ++i) {
        if (!near(a[i], b[i], tolerance)) return false;
    }
    return true;
}

std::vector<Record> records(SceneWorld& world) {
    scene::update_world_transforms(world.registry);
    std::vector<Record> out;
    world.registry.view<const scene::Transform, const scene::WorldTransform>().each(
        [&](ecs::Entity entity, const scene::Transform&, const scene::WorldTransform& transform) {
            Record r;
            r.entity = entity;
            r.world = transform.matrix;
            if (const auto* mesh = world.registry.try_get<scene::MeshRef>(entity)) {
                r.mesh = &world.meshes.get(mesh->mesh);
                r.bounds = mesh->local_bounds;
                r.cast_shadows = mesh->cast_shadows;
                r.receive_shadows = mesh->receive_shadows;
                r.receive_decals = mesh->receive_decals;
            }
            if (const auto* ref = world.registry.try_get<scene::MaterialRef>(entity)) {
                r.material = &world.materials.get(ref->material);
                const scene::TextureHandle slots[4] = {r.material->albedo_texture, r.material->normal_map,
                                                       r.material->occlusion_map, r.material->emission_map};
                for (int i = 0; i < 4; ++i) r.textures[i] = slots[i].valid() ? &world.textures.get(slots[i]) : nullptr;
            }
            if (const auto* light = world.registry.try_get<scene::Light>(entity)) r.light = *light;
            if (const auto* camera = world.registry.try_get<scene::Camera>(entity)) r.camera = *camera;
            if (const auto* probe = world.registry.try_get<scene::ReflectionProbe>(entity)) r.probe = *probe;
            if (const auto* decal = world.registry.try_get<scene::Decal>(entity)) {
                r.decal = *decal;
                const scene::TextureHandle slots[2] = {decal->albedo_texture, decal->normal_map};
                for (int i = 0; i < 2; ++i) {
                    r.decal_textures[i] = slots[i].valid() ? &world.textures.get(slots[i]) : nullptr;
                }
            }
            r.main_camera = entity == world.camera;
            out.push_back(r);
        });
    // The view walks back to front; creation order reads better in messages and matches first.
    std::reverse(out.begin(), out.end());
    return out;
}

bool same_mesh(const geometry::MeshData& a, const geometry::MeshData& b) {
    if (a.vertices.size() != b.vertices.size() || a.indices != b.indices) return false;
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        const geometry::Vertex &x = a.vertices[i], &y = b.vertices[i];
        if (!near(x.position, y.position) || !near(x.normal, y.normal) || !near(x.uv, y.uv) ||
            !near(x.tangent, y.tangent)) {
            return false;
        }
    }
    return true;
}

bool same_texture(const assets::TextureAsset* a, const assets::TextureAsset* b) {
    if ((a == nullptr) != (b == nullptr)) return false;
    if (a == nullptr) return true;
    if (a->mips.empty() || b->mips.empty()) return a->mips.empty() == b->mips.empty();
    return a->mips.front().width == b->mips.front().width && a->mips.front().height == b->mips.front().height &&
           a->mips.front().pixels == b->mips.front().pixels && a->wrap_u == b->wrap_u && a->wrap_v == b->wrap_v &&
           a->mag_filter == b->mag_filter && a->min_filter == b->min_filter;
}

bool same_material(const scene::Material& a, const scene::Material& b) {
    return near(a.albedo, b.albedo) && near(a.metallic, b.metallic) && near(a.smoothness, b.smoothness) &&
           near(a.normal_scale, b.normal_scale) && near(a.occlusion_strength, b.occlusion_strength) &&
           near(a.emission, b.emission) && a.mode == b.mode && near(a.alpha_cutoff, b.alpha_cutoff) &&
           a.supports_deferred == b.supports_deferred;
}

bool same_light(const scene::Light& a, const scene::Light& b) {
    return a.type == b.type && near(a.color, b.color) && near(a.intensity, b.intensity) &&
           (a.type == scene::LightType::Directional || near(a.range, b.range)) &&
           (a.type != scene::LightType::Spot || near(a.spot_angle_degrees, b.spot_angle_degrees, kAngleTolerance)) &&
           a.shadows == b.shadows && near(a.shadow_strength, b.shadow_strength) && near(a.shadow_bias, b.shadow_bias) &&
           near(a.shadow_normal_bias, b.shadow_normal_bias);
}

bool same_camera(const scene::Camera& a, const scene::Camera& b) {
    return a.orthographic == b.orthographic && near(a.near_plane, b.near_plane) && near(a.far_plane, b.far_plane) &&
           (a.orthographic ? near(a.ortho_size, b.ortho_size)
                           : near(a.fov_y_degrees, b.fov_y_degrees, kAngleTolerance)) &&
           a.hdr == b.hdr && a.path == b.path;
}

bool same_probe(const scene::ReflectionProbe& a, const scene::ReflectionProbe& b) {
    return near(a.box_size, b.box_size) && near(a.center_offset, b.center_offset) && a.importance == b.importance &&
           near(a.blend_distance, b.blend_distance) && a.box_projection == b.box_projection;
}

// The values; the textures are compared by the record (same_texture).
bool same_decal(const scene::Decal& a, const scene::Decal& b) {
    return near(a.color, b.color) && near(a.opacity, b.opacity) && near(a.angle_fade, b.angle_fade, kAngleTolerance);
}

template <class T, class Same>
bool same_optional(const std::optional<T>& a, const std::optional<T>& b, Same same) {
    return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

bool same_record(const Record& a, const Record& b) {
    for (int c = 0; c < 4; ++c) {
        if (!near(glm::vec4(a.world[c]), glm::vec4(b.world[c]), kTransformTolerance)) return false;
    }
    if ((a.mesh == nullptr) != (b.mesh == nullptr) || (a.material == nullptr) != (b.material == nullptr)) return false;
    if (a.mesh &&
        (!same_mesh(*a.mesh, *b.mesh) || !near(a.bounds.min, b.bounds.min) || !near(a.bounds.max, b.bounds.max)))
        return false;
    if (a.material && !same_material(*a.material, *b.material)) return false;
    if (a.cast_shadows != b.cast_shadows || a.receive_shadows != b.receive_shadows ||
        a.receive_decals != b.receive_decals)
        return false;
    for (int i = 0; i < 4; ++i) {
        if (!same_texture(a.textures[i], b.textures[i])) return false;
    }
    for (int i = 0; i < 2; ++i) {
        if (!same_texture(a.decal_textures[i], b.decal_textures[i])) return false;
    }
    return same_optional(a.light, b.light, same_light) && same_optional(a.camera, b.camera, same_camera) &&
           same_optional(a.probe, b.probe, same_probe) && same_optional(a.decal, b.decal, same_decal) &&
           a.main_camera == b.main_camera;
}

std::string describe(const Record& r) {
    std::ostringstream out;
    const glm::vec3 p = scene::world_position(r.world);
    out << "entity " << ecs::to_string(r.entity) << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
    if (r.mesh)
        out << ", mesh '" << r.mesh->name << "' " << r.mesh->vertices.size() << " vertices " << r.mesh->indices.size()
            << " indices";
    if (r.material) {
        const glm::vec4& a = r.material->albedo;
        out << ", material albedo (" << a.r << ", " << a.g << ", " << a.b << ", " << a.a << ") metallic "
            << r.material->metallic << " smoothness " << r.material->smoothness << " mode " << int(r.material->mode)
            << (r.material->supports_deferred ? "" : " forward-only");
    }
    if (r.light)
        out << ", light type " << int(r.light->type) << " intensity " << r.light->intensity << " range "
            << r.light->range;
    if (r.mesh && !r.receive_decals) out << ", receives no decals";
    if (r.decal) {
        const glm::vec4& c = r.decal->color;
        out << ", decal color (" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ") opacity " << r.decal->opacity
            << " angle fade " << r.decal->angle_fade.x << ".." << r.decal->angle_fade.y
            << (r.decal_textures[0] ? " textured" : "") << (r.decal_textures[1] ? " normal-mapped" : "");
    }
    if (r.camera) out << ", camera fov " << r.camera->fov_y_degrees << (r.main_camera ? " (the scene's)" : "");
    if (r.probe)
        out << ", probe box (" << r.probe->box_size.x << ", " << r.probe->box_size.y << ", " << r.probe->box_size.z
            << ")";
    return out.str();
}

} // namespace

WorldCounts count(const SceneWorld& world) {
    WorldCounts c;
    c.entities = world.registry.alive_count();
    c.renderables = world.registry.count<scene::MeshRef>();
    c.lights = world.registry.count<scene::Light>();
    c.cameras = world.registry.count<scene::Camera>();
    c.probes = world.registry.count<scene::ReflectionProbe>();
    c.decals = world.registry.count<scene::Decal>();
    return c;
}

void expect_same_world(SceneWorld& expected, SceneWorld& actual, const std::string& what) {
    SCOPED_TRACE(what);
    const WorldCounts e = count(expected), a = count(actual);
    EXPECT_EQ(a.entities, e.entities) << "entities";
    EXPECT_EQ(a.renderables, e.renderables) << "renderables";
    EXPECT_EQ(a.lights, e.lights) << "lights";
    EXPECT_EQ(a.cameras, e.cameras) << "cameras";
    EXPECT_EQ(a.probes, e.probes) << "reflection probes";
    EXPECT_EQ(a.decals, e.decals) << "decals";
    EXPECT_EQ(actual.meshes.size(), expected.meshes.size()) << "meshes in the library";
    EXPECT_EQ(actual.materials.size(), expected.materials.size()) << "materials in the table";
    EXPECT_EQ(actual.textures.size(), expected.textures.size()) << "textures in the library";
    EXPECT_TRUE(near(actual.environment.ambient, expected.environment.ambient)) << "ambient";
    EXPECT_TRUE(near(actual.environment.sky_zenith, expected.environment.sky_zenith)) << "sky zenith";
    EXPECT_TRUE(near(actual.environment.sky_horizon, expected.environment.sky_horizon)) << "sky horizon";
    EXPECT_TRUE(near(actual.environment.ground, expected.environment.ground)) << "ground colour";
    EXPECT_NEAR(actual.environment.reflection_intensity, expected.environment.reflection_intensity, 1e-6f)
        << "reflection intensity";
    EXPECT_EQ(actual.environment.ambient_from_sky, expected.environment.ambient_from_sky) << "ambient source";
    EXPECT_NEAR(actual.environment.sky_ambient_intensity, expected.environment.sky_ambient_intensity, 1e-6f)
        << "sky ambient intensity";

    const std::vector<Record> want = records(expected), got = records(actual);
    std::vector<bool> taken(got.size(), false);
    for (std::size_t i = 0; i < want.size(); ++i) {
        std::size_t match = got.size();
        if (i < got.size() && !taken[i] && same_record(want[i], got[i])) {
            match = i;
        } else {
            for (std::size_t j = 0; j < got.size() && match == got.size(); ++j) {
                if (!taken[j] && same_record(want[i], got[j])) match = j;
            }
        }
        if (match == got.size()) {
            ADD_FAILURE() << "no entity matches the expected " << describe(want[i])
                          << (i < got.size() ? "\n  (in the same place: " + describe(got[i]) + ")" : "");
            continue;
        }
        taken[match] = true;
    }
}

} // namespace game::testing
