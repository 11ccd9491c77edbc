#include "builtin_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include <glm/common.hpp>
#include <glm/ext/quaternion_transform.hpp>
#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/mipmaps.hpp"
#include "engine/assets/panel_textures.hpp"
#include "engine/assets/scene_instantiate.hpp"
#include "engine/core/data_paths.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/framing_camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"

namespace game {
namespace {

using namespace engine;
using assets::kNone;

const glm::quat kIdentity(1.0f, 0.0f, 0.0f, 0.0f);

// A rotation whose -Z axis points along `direction` (cameras and lights look down -Z).
glm::quat looking_along(const glm::vec3& direction) {
    const glm::vec3 forward = glm::normalize(direction);
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    return glm::quatLookAtRH(forward, up);
}

glm::quat yaw(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)); }

// A fully saturated colour at `hue` (0..1 around the colour wheel): lights that tell apart.
glm::vec3 hue_color(float hue) {
    const glm::vec3 k = glm::mod(glm::vec3(hue * 6.0f) + glm::vec3(0.0f, 4.0f, 2.0f), 6.0f);
    return glm::clamp(glm::abs(k - 3.0f) - 1.0f, 0.0f, 1.0f);
}

// `mesh` with `transform` applied to its vertices: a part of a multi-part model, placed in the
// model's own space (the node then places the whole model).
geometry::MeshData baked(geometry::MeshData mesh, const glm::mat4& transform, std::string name) {
    const glm::mat3 linear(transform);
    const glm::mat3 normals = glm::inverseTranspose(linear);
    for (geometry::Vertex& v : mesh.vertices) {
        v.position = glm::vec3(transform * glm::vec4(v.position, 1.0f));
        v.normal = glm::normalize(normals * v.normal);
        v.tangent = glm::vec4(glm::normalize(linear * glm::vec3(v.tangent)), v.tangent.w);
    }
    mesh.name = std::move(name);
    geometry::compute_bounds(mesh);
    return mesh;
}

// Builds a SceneAsset node by node, in the order the entities will be created. A shape drawn with
// several materials becomes one MeshAsset per (shape, material) pair; instantiate_scene and the
// writer keep one copy of the shape.
class SceneBuilder {
public:
    explicit SceneBuilder(const std::string& name) { asset_.source = "built-in scene " + name; }

    std::uint32_t shape(geometry::MeshData mesh) {
        shapes_.push_back(std::move(mesh));
        return static_cast<std::uint32_t>(shapes_.size() - 1);
    }

    std::uint32_t material(const scene::Material& material) {
        asset_.materials.push_back(material);
        return static_cast<std::uint32_t>(asset_.materials.size() - 1);
    }
    std::uint32_t material(const glm::vec3& albedo, float metallic, float smoothness) {
        scene::Material m;
        m.albedo = glm::vec4(albedo, 1.0f);
        m.metallic = metallic;
        m.smoothness = smoothness;
        return material(m);
    }

    std::uint32_t node(std::string name, const glm::vec3& position, const glm::quat& rotation = kIdentity,
                       const glm::vec3& scale = glm::vec3(1.0f), std::uint32_t parent = kNone) {
        assets::NodeAsset node;
        node.name = std::move(name);
        node.parent = parent;
        node.translation = position;
        node.rotation = rotation;
        node.scale = scale;
        asset_.nodes.push_back(std::move(node));
        return static_cast<std::uint32_t>(asset_.nodes.size() - 1);
    }

    void draw(std::uint32_t node, std::uint32_t shape, std::uint32_t material) {
        const auto [it, inserted] =
            mesh_of_.try_emplace({shape, material}, static_cast<std::uint32_t>(asset_.meshes.size()));
        if (inserted) asset_.meshes.push_back(assets::MeshAsset{shapes_[shape], material});
        asset_.nodes[node].meshes.push_back(it->second);
    }

    std::uint32_t renderable(std::string name, std::uint32_t shape, std::uint32_t material, const glm::vec3& position,
                             const glm::vec3& scale = glm::vec3(1.0f), const glm::quat& rotation = kIdentity,
                             std::uint32_t parent = kNone) {
        const std::uint32_t n = node(std::move(name), position, rotation, scale, parent);
        draw(n, shape, material);
        return n;
    }

    std::uint32_t directional_light(std::string name, const glm::vec3& direction, const glm::vec3& color,
                                    float intensity) {
        scene::Light light;
        light.type = scene::LightType::Directional;
        light.color = color;
        light.intensity = intensity;
        const std::uint32_t n = node(std::move(name), glm::vec3(0.0f), looking_along(direction));
        asset_.nodes[n].light = light;
        return n;
    }

    // A light node's shadows (Unity's per-light setting).
    void light_shadows(std::uint32_t light_node, scene::ShadowMode mode) {
        asset_.nodes[light_node].light->shadows = mode;
    }

    std::uint32_t point_light(std::string name, const glm::vec3& position, const glm::vec3& color, float intensity,
                              float range, std::uint32_t parent = kNone) {
        scene::Light light;
        light.type = scene::LightType::Point;
        light.color = color;
        light.intensity = intensity;
        light.range = range;
        const std::uint32_t n = node(std::move(name), position, kIdentity, glm::vec3(1.0f), parent);
        asset_.nodes[n].light = light;
        return n;
    }

    std::uint32_t spot_light(std::string name, const glm::vec3& position, const glm::vec3& target,
                             const glm::vec3& color, float intensity, float range, float angle_degrees) {
        scene::Light light;
        light.type = scene::LightType::Spot;
        light.color = color;
        light.intensity = intensity;
        light.range = range;
        light.spot_angle_degrees = angle_degrees;
        const std::uint32_t n = node(std::move(name), position, looking_along(target - position));
        asset_.nodes[n].light = light;
        return n;
    }

    std::uint32_t camera(const glm::vec3& position, const glm::quat& rotation, const scene::Camera& camera) {
        const std::uint32_t n = node("camera", position, rotation);
        asset_.nodes[n].camera = camera;
        return n;
    }
    // The seed scenes' camera: 60 degrees, near 0.3, far 200, HDR, looking at `target`.
    std::uint32_t camera(const glm::vec3& position, const glm::vec3& target) {
        scene::Camera c;
        c.fov_y_degrees = 60.0f;
        c.near_plane = 0.3f;
        c.far_plane = 200.0f;
        c.hdr = true;
        return camera(position, looking_along(target - position), c);
    }

    scene::TextureHandle texture(assets::TextureAsset texture) {
        asset_.textures.push_back(std::move(texture));
        return scene::TextureHandle{static_cast<std::uint32_t>(asset_.textures.size() - 1)};
    }

    // A decal projected down the node's unit box: `size` is the box's extent (x and z the picture,
    // y how far above and below `position` it reaches).
    std::uint32_t decal(std::string name, const glm::vec3& position, const glm::vec3& size, const scene::Decal& decal,
                        const glm::quat& rotation = kIdentity) {
        const std::uint32_t n = node(std::move(name), position, rotation, size);
        asset_.nodes[n].decal = decal;
        return n;
    }

    // Whether decals paint the node's meshes (MeshRef::receive_decals).
    void receive_decals(std::uint32_t node, bool receive) { asset_.nodes[node].receive_decals = receive; }

    std::uint32_t probe(std::string name, const glm::vec3& position, const scene::ReflectionProbe& probe,
                        std::uint32_t parent = kNone) {
        const std::uint32_t n = node(std::move(name), position, kIdentity, glm::vec3(1.0f), parent);
        asset_.nodes[n].probe = probe;
        return n;
    }

    void ambient(const glm::vec3& color) { asset_.environment.ambient = color; }
    // Unity's ambient source "Skybox": the ambient comes from the sky, times `intensity`.
    void sky_ambient(float intensity) {
        asset_.environment.ambient_from_sky = true;
        asset_.environment.sky_ambient_intensity = intensity;
    }

    assets::SceneAsset finish() { return std::move(asset_); }

private:
    assets::SceneAsset asset_;
    std::vector<geometry::MeshData> shapes_;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mesh_of_; // (shape, material) -> mesh
};

// The foundation's lit scene: a floor, a row of cubes and a sphere under one directional light.
assets::SceneAsset build_demo(const BuiltinSceneOptions&) {
    SceneBuilder b("demo");
    b.ambient(glm::vec3(0.15f, 0.17f, 0.2f));
    const std::uint32_t plane = b.shape(geometry::make_plane(12.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const std::uint32_t floor = b.material(glm::vec3(0.55f), 0.0f, 0.2f);
    const std::uint32_t red = b.material(glm::vec3(0.8f, 0.1f, 0.08f), 0.0f, 0.6f);
    const std::uint32_t green = b.material(glm::vec3(0.1f, 0.6f, 0.15f), 0.0f, 0.4f);
    const std::uint32_t blue = b.material(glm::vec3(0.1f, 0.2f, 0.8f), 0.0f, 0.7f);
    const std::uint32_t gold = b.material(glm::vec3(0.9f, 0.72f, 0.3f), 0.0f, 0.8f);

    b.renderable("floor", plane, floor, glm::vec3(0.0f));
    b.renderable("red cube", cube, red, glm::vec3(-2.5f, 0.5f, 0.0f));
    b.renderable("green cube", cube, green, glm::vec3(0.0f, 0.75f, 1.0f), glm::vec3(1.5f), yaw(30.0f));
    b.renderable("blue cube", cube, blue, glm::vec3(2.5f, 0.5f, -0.5f), glm::vec3(1.0f, 1.0f, 2.0f), yaw(-20.0f));
    b.renderable("gold sphere", sphere, gold, glm::vec3(1.4f, 0.6f, 2.4f), glm::vec3(1.2f));
    // A low wall of small stones with one material: with one light they batch (dynamically, or
    // instanced when the mirrored one is left aside).
    const std::uint32_t stone = b.material(glm::vec3(0.45f, 0.42f, 0.38f), 0.0f, 0.3f);
    for (int i = 0; i < 8; ++i) {
        const float x = -4.2f + 1.2f * float(i);
        const glm::vec3 scale =
            i == 5 ? glm::vec3(-0.4f, 0.3f, 0.4f) : glm::vec3(0.4f, 0.3f + 0.05f * float(i % 3), 0.4f);
        b.renderable("stone " + std::to_string(i), cube, stone, glm::vec3(x, 0.15f, 3.6f), scale,
                     yaw(10.0f * float(i)));
    }
    b.directional_light("sun", glm::vec3(-0.4f, -1.0f, 0.6f), glm::vec3(1.0f, 0.96f, 0.88f), 1.0f);
    b.camera(glm::vec3(0.0f, 4.0f, 8.0f), glm::vec3(0.0f, 0.5f, 0.0f));
    return b.finish();
}

// Catlike Coding's Shadows scene (Rendering 7, used by the deferred tutorial): 66 objects, cubes and
// spheres on a plane, all with one standard material, two directional lights and ambient 0, so the
// draw-call table of Catlike Coding's "Rendering 13, Deferred Shading" can be checked against it.
assets::SceneAsset build_shadows(const BuiltinSceneOptions&) {
    SceneBuilder b("shadows");
    b.ambient(glm::vec3(0.0f));
    const std::uint32_t plane = b.shape(geometry::make_plane(24.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const std::uint32_t standard = b.material(glm::vec3(0.8f), 0.0f, 0.5f);

    b.renderable("floor", plane, standard, glm::vec3(0.0f));
    // 65 objects on a 13 x 5 grid: cubes and spheres alternate, some cubes rotated and stacked.
    for (int row = 0; row < 5; ++row) {
        for (int column = 0; column < 13; ++column) {
            const glm::vec3 position(-9.0f + 1.5f * float(column), 0.5f, -4.0f + 2.0f * float(row));
            const std::string where = std::to_string(row) + "," + std::to_string(column);
            if ((row + column) % 2 == 0) {
                const float angle = 15.0f * float((row * 13 + column) % 6);
                const float height = 1.0f + 0.5f * float((column + 2 * row) % 3);
                b.renderable("cube " + where, cube, standard, position + glm::vec3(0.0f, 0.5f * (height - 1.0f), 0.0f),
                             glm::vec3(1.0f, height, 1.0f), yaw(angle));
            } else {
                b.renderable("sphere " + where, sphere, standard, position);
            }
        }
    }
    // Both lights cast soft shadows, as in the tutorial.
    b.light_shadows(
        b.directional_light("key light", glm::vec3(-0.3f, -1.0f, -0.5f), glm::vec3(1.0f, 0.95f, 0.85f), 1.0f),
        scene::ShadowMode::Soft);
    b.light_shadows(
        b.directional_light("fill light", glm::vec3(0.6f, -0.7f, 0.4f), glm::vec3(0.45f, 0.55f, 0.75f), 0.6f),
        scene::ShadowMode::Soft);
    b.camera(glm::vec3(0.0f, 9.0f, 13.0f), glm::vec3(0.0f, 0.0f, 0.0f));
    return b.finish();
}

// Ten coloured spot lights over a floor with objects and no other light: every lit pixel comes
// from a spot cone (pyramid light volumes in deferred, additive passes in forward). The two lamp
// posts are nodes with two meshes each (pole and head), i.e. entities with child parts.
assets::SceneAsset build_spotlights(const BuiltinSceneOptions&) {
    SceneBuilder b("spotlights");
    b.ambient(glm::vec3(0.03f));
    const std::uint32_t plane = b.shape(geometry::make_plane(20.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const std::uint32_t pole = b.shape(
        baked(geometry::make_cube(1.0f),
              glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.5f, 0.0f)), glm::vec3(0.15f, 3.0f, 0.15f)),
              "lamp pole"));
    const std::uint32_t head =
        b.shape(baked(geometry::make_uv_sphere(0.25f, 12, 24),
                      glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 3.15f, 0.0f)), "lamp head"));
    const std::uint32_t floor = b.material(glm::vec3(0.6f), 0.0f, 0.25f);
    const std::uint32_t palette[] = {
        b.material(glm::vec3(0.85f, 0.82f, 0.78f), 0.0f, 0.4f), // plaster
        b.material(glm::vec3(0.75f, 0.35f, 0.22f), 0.0f, 0.5f), // terracotta
        b.material(glm::vec3(0.15f, 0.55f, 0.55f), 0.0f, 0.7f), // teal
    };
    const std::uint32_t metal = b.material(glm::vec3(0.3f, 0.3f, 0.32f), 1.0f, 0.5f);
    scene::Material glow;
    glow.albedo = glm::vec4(1.0f, 0.95f, 0.9f, 1.0f);
    glow.emission = glm::vec3(1.0f, 0.85f, 0.6f);
    const std::uint32_t lamp_glass = b.material(glow);

    b.renderable("floor", plane, floor, glm::vec3(0.0f));
    for (int i = 0; i < 12; ++i) {
        const glm::vec3 at(-6.0f + 4.0f * float(i % 4), 0.0f, -4.0f + 4.0f * float(i / 4));
        const std::string name = std::to_string(i);
        if (i % 2 == 0) {
            b.renderable("cube " + name, cube, palette[i % 3], at + glm::vec3(0, 0.6f, 0), glm::vec3(1.2f),
                         yaw(20.0f * float(i)));
        } else {
            b.renderable("sphere " + name, sphere, palette[i % 3], at + glm::vec3(0, 0.7f, 0), glm::vec3(1.4f));
        }
    }
    for (int i = 0; i < 2; ++i) {
        const std::uint32_t lamp =
            b.node("lamp post " + std::to_string(i), glm::vec3(i == 0 ? -9.0f : 9.0f, 0.0f, -7.0f));
        b.draw(lamp, pole, metal);
        b.draw(lamp, head, lamp_glass);
    }
    for (int i = 0; i < 10; ++i) {
        const glm::vec3 position(-8.0f + 4.0f * float(i % 5), 5.0f, -3.0f + 6.0f * float(i / 5));
        const glm::vec3 target(position.x * 0.6f, 0.0f, position.z * 0.5f);
        b.spot_light("spot " + std::to_string(i), position, target, hue_color(float(i) / 10.0f), 3.0f, 10.0f, 60.0f);
    }
    b.camera(glm::vec3(0.0f, 8.0f, 14.0f), glm::vec3(0.0f, 0.5f, 0.0f));
    return b.finish();
}

// Catlike Coding's Reflections scene (Rendering 8, used by the deferred tutorial): a structure of
// walls and a roof made of cubes, a mirrored sphere and a mirror floor (metallic 1, smoothness 1),
// ambient 0, and three reflection probes: one inside the structure, one outside, and one between
// them overlapping both, whose box (grown by its blend distance) also reaches the mirror floor.
// The tutorial's states of its probes, each a scene of its own:
enum class ReflectionsVariant {
    Tutorial,    // blend distance 1 everywhere: in deferred the middle probe's grown box dominates
    InsideSharp, // the inside probe's blend distance 0: its box stops at the structure's walls
    MiddleShort, // and the middle probe's box shrunk in height, off the mirror floor
    OneProbe,    // one box-projected probe around everything, blend distance 0: forward = deferred
};

assets::SceneAsset build_reflections_variant(ReflectionsVariant variant, const char* name) {
    SceneBuilder b(name);
    // Unity's ambient source "Skybox", as the tutorial's scene has it; dimmed, as this sky is brighter
    // than Unity's default, so the sun still models the shapes.
    b.sky_ambient(0.3f);
    const std::uint32_t ground_plane = b.shape(geometry::make_plane(30.0f));
    const std::uint32_t mirror_plane = b.shape(geometry::make_plane(7.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const std::uint32_t ground = b.material(glm::vec3(0.5f), 0.0f, 0.2f);
    const std::uint32_t wall = b.material(glm::vec3(0.78f, 0.74f, 0.68f), 0.0f, 0.3f);
    const std::uint32_t roof = b.material(glm::vec3(0.45f, 0.4f, 0.38f), 0.0f, 0.25f);
    const std::uint32_t mirror = b.material(glm::vec3(0.95f), 1.0f, 1.0f);
    const std::uint32_t red = b.material(glm::vec3(0.8f, 0.12f, 0.1f), 0.0f, 0.5f);
    const std::uint32_t blue = b.material(glm::vec3(0.12f, 0.25f, 0.8f), 0.0f, 0.5f);
    const std::uint32_t green = b.material(glm::vec3(0.2f, 0.65f, 0.25f), 0.0f, 0.6f);

    b.renderable("ground", ground_plane, ground, glm::vec3(0.0f));
    // The structure's parts are its children: inside, x -4..4, z -4..4 (world z -5..3), 4 high, with
    // a doorway 4 wide and 3 high in the +Z wall.
    const std::uint32_t structure = b.node("structure", glm::vec3(0.0f, 0.0f, -1.0f));
    const auto part = [&](const char* name, std::uint32_t shape, std::uint32_t material, const glm::vec3& at,
                          const glm::vec3& scale, const glm::quat& rotation = kIdentity) {
        b.renderable(name, shape, material, at, scale, rotation, structure);
    };
    part("back wall", cube, wall, glm::vec3(0.0f, 2.0f, -4.25f), glm::vec3(9.0f, 4.0f, 0.5f));
    part("left wall", cube, wall, glm::vec3(-4.25f, 2.0f, 0.0f), glm::vec3(0.5f, 4.0f, 8.0f));
    part("right wall", cube, wall, glm::vec3(4.25f, 2.0f, 0.0f), glm::vec3(0.5f, 4.0f, 8.0f));
    part("front wall left", cube, wall, glm::vec3(-3.25f, 2.0f, 4.25f), glm::vec3(2.5f, 4.0f, 0.5f));
    part("front wall right", cube, wall, glm::vec3(3.25f, 2.0f, 4.25f), glm::vec3(2.5f, 4.0f, 0.5f));
    part("lintel", cube, wall, glm::vec3(0.0f, 3.5f, 4.25f), glm::vec3(4.0f, 1.0f, 0.5f));
    part("roof", cube, roof, glm::vec3(0.0f, 4.25f, 0.0f), glm::vec3(9.0f, 0.5f, 9.0f));
    part("mirror floor", mirror_plane, mirror, glm::vec3(0.0f, 0.01f, 0.0f), glm::vec3(1.0f));
    part("mirrored sphere", sphere, mirror, glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(2.0f));
    part("red cube", cube, red, glm::vec3(-2.5f, 0.5f, -2.5f), glm::vec3(1.0f), yaw(15.0f));
    part("blue cube", cube, blue, glm::vec3(2.5f, 0.75f, -2.5f), glm::vec3(1.5f), yaw(30.0f));
    b.renderable("green sphere 0", sphere, green, glm::vec3(-4.5f, 0.7f, 8.5f), glm::vec3(1.4f));
    b.renderable("green sphere 1", sphere, green, glm::vec3(3.5f, 0.7f, 7.5f), glm::vec3(1.4f));
    b.renderable("green sphere 2", sphere, green, glm::vec3(-2.5f, 0.5f, 12.5f), glm::vec3(1.0f));

    if (variant == ReflectionsVariant::OneProbe) {
        scene::ReflectionProbe all;
        all.box_size = glm::vec3(40.0f, 20.0f, 40.0f);
        // Its bottom below the ground: a face on the ground would fight it for the depth test
        // and leave pixels to the sky alone.
        all.center_offset = glm::vec3(0.0f, 7.0f, 0.0f);
        all.blend_distance = 0.0f;
        all.box_projection = true;
        b.probe("probe around everything", glm::vec3(0.0f, 2.0f, 4.0f), all);
    } else {
        scene::ReflectionProbe inside;
        inside.box_size = glm::vec3(8.0f, 4.0f, 8.0f);
        inside.center_offset = glm::vec3(0.0f, 2.0f, 0.0f);
        inside.box_projection = true;
        if (variant != ReflectionsVariant::Tutorial) inside.blend_distance = 0.0f;
        b.probe("probe inside", glm::vec3(0.0f), inside, structure); // world box z -5..3
        scene::ReflectionProbe outside;
        outside.box_size = glm::vec3(8.0f, 3.0f, 4.0f);
        b.probe("probe outside", glm::vec3(0.0f, 1.5f, 9.0f), outside); // z 7..11
        scene::ReflectionProbe between;
        between.box_size = glm::vec3(5.0f, 3.0f, 6.0f);
        glm::vec3 between_at(0.0f, 1.5f, 5.0f);
        if (variant == ReflectionsVariant::MiddleShort) {
            between.box_size.y = 1.0f; // y 2..3, grown 1..4: above the floor the others cover
            between_at.y = 2.5f;
        }
        b.probe("probe between", between_at, between); // z 2..8: overlaps both
    }

    b.directional_light("sun", glm::vec3(-0.4f, -1.0f, -0.5f), glm::vec3(1.0f, 0.96f, 0.9f), 1.0f);
    b.point_light("ceiling light", glm::vec3(0.0f, 3.2f, 0.0f), glm::vec3(1.0f, 0.85f, 0.65f), 1.5f, 7.0f, structure);
    b.camera(glm::vec3(2.5f, 1.8f, 12.0f), glm::vec3(0.0f, 1.2f, -1.0f)); // through the doorway
    return b.finish();
}

assets::SceneAsset build_reflections(const BuiltinSceneOptions&) {
    return build_reflections_variant(ReflectionsVariant::Tutorial, "reflections");
}
assets::SceneAsset build_reflections_inside_sharp(const BuiltinSceneOptions&) {
    return build_reflections_variant(ReflectionsVariant::InsideSharp, "reflections-inside-sharp");
}
assets::SceneAsset build_reflections_middle_short(const BuiltinSceneOptions&) {
    return build_reflections_variant(ReflectionsVariant::MiddleShort, "reflections-middle-short");
}
assets::SceneAsset build_reflections_one_probe(const BuiltinSceneOptions&) {
    return build_reflections_variant(ReflectionsVariant::OneProbe, "reflections-one-probe");
}

// The tutorial's "mixed" picture: spheres whose materials have a deferred pass beside spheres whose
// materials are forward only ("deferred": false), so the deferred path draws both the G-buffer and
// a forward opaque pass after the lights.
assets::SceneAsset build_mixed(const BuiltinSceneOptions&) {
    SceneBuilder b("mixed");
    b.ambient(glm::vec3(0.1f));
    const std::uint32_t plane = b.shape(geometry::make_plane(12.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const std::uint32_t floor = b.material(glm::vec3(0.55f), 0.0f, 0.3f);
    b.renderable("floor", plane, floor, glm::vec3(0.0f));
    for (int i = 0; i < 8; ++i) {
        const int row = i / 4, column = i % 4;
        scene::Material material;
        material.albedo = glm::vec4(glm::mix(glm::vec3(1.0f), hue_color(float(i) / 8.0f), 0.7f), 1.0f);
        material.smoothness = 0.6f;
        material.supports_deferred = (row + column) % 2 == 0;
        const std::uint32_t m = b.material(material);
        b.renderable((material.supports_deferred ? "deferred sphere " : "forward sphere ") + std::to_string(i), sphere,
                     m, glm::vec3(-3.0f + 2.0f * float(column), 0.75f, -1.0f + 2.0f * float(row)), glm::vec3(1.5f));
    }
    b.directional_light("sun", glm::vec3(-0.3f, -1.0f, -0.4f), glm::vec3(1.0f, 0.97f, 0.92f), 0.8f);
    b.point_light("warm light", glm::vec3(-2.0f, 2.0f, 2.5f), glm::vec3(1.0f, 0.7f, 0.4f), 1.5f, 6.0f);
    b.point_light("cool light", glm::vec3(2.5f, 1.5f, -2.0f), glm::vec3(0.4f, 0.6f, 1.0f), 1.5f, 6.0f);
    b.camera(glm::vec3(0.0f, 4.0f, 8.0f), glm::vec3(0.0f, 0.5f, 0.0f));
    return b.finish();
}

// The four rendering modes side by side (opaque and cutout cubes, fade and transparent spheres),
// and three overlapping panes behind them that only sort correctly back to front.
assets::SceneAsset build_transparent(const BuiltinSceneOptions&) {
    SceneBuilder b("transparent");
    b.ambient(glm::vec3(0.15f));
    const std::uint32_t plane = b.shape(geometry::make_plane(14.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const auto material = [&](const glm::vec4& albedo, scene::RenderingMode mode, float smoothness) {
        scene::Material m;
        m.albedo = albedo;
        m.mode = mode;
        m.smoothness = smoothness;
        return b.material(m);
    };
    const std::uint32_t floor = b.material(glm::vec3(0.35f), 0.0f, 0.3f);
    const std::uint32_t opaque = material({0.8f, 0.75f, 0.7f, 1.0f}, scene::RenderingMode::Opaque, 0.4f);
    const std::uint32_t cutout = material({0.3f, 0.7f, 0.3f, 0.75f}, scene::RenderingMode::Cutout, 0.4f);
    const std::uint32_t fade = material({0.9f, 0.4f, 0.2f, 0.5f}, scene::RenderingMode::Fade, 0.5f);
    const std::uint32_t glass = material({0.6f, 0.8f, 1.0f, 0.3f}, scene::RenderingMode::Transparent, 0.95f);
    const std::uint32_t blue_pane = material({0.2f, 0.4f, 1.0f, 0.5f}, scene::RenderingMode::Transparent, 0.9f);
    const std::uint32_t red_pane = material({1.0f, 0.25f, 0.2f, 0.55f}, scene::RenderingMode::Fade, 0.6f);
    const std::uint32_t green_pane = material({0.25f, 0.9f, 0.35f, 0.5f}, scene::RenderingMode::Transparent, 0.9f);

    b.renderable("floor", plane, floor, glm::vec3(0.0f));
    for (int i = 0; i < 2; ++i) {
        const float z = i == 0 ? -1.0f : 1.0f;
        const std::string n = std::to_string(i);
        b.renderable("opaque cube " + n, cube, opaque, glm::vec3(-4.5f, 0.5f, z), glm::vec3(1.0f), yaw(25.0f));
        b.renderable("cutout cube " + n, cube, cutout, glm::vec3(-1.5f, 0.5f, z), glm::vec3(1.0f), yaw(-25.0f));
        b.renderable("fade sphere " + n, sphere, fade, glm::vec3(1.5f, 0.6f, z), glm::vec3(1.2f));
        b.renderable("transparent sphere " + n, sphere, glass, glm::vec3(4.5f, 0.6f, z), glm::vec3(1.2f));
    }
    const glm::vec3 pane(3.0f, 2.0f, 0.05f);
    b.renderable("blue pane", cube, blue_pane, glm::vec3(-0.6f, 1.0f, -3.0f), pane);
    b.renderable("red pane", cube, red_pane, glm::vec3(0.0f, 1.0f, -3.8f), pane);
    b.renderable("green pane", cube, green_pane, glm::vec3(0.6f, 1.0f, -4.6f), pane);
    b.directional_light("sun", glm::vec3(-0.5f, -1.0f, -0.3f), glm::vec3(1.0f, 0.97f, 0.92f), 0.8f);
    b.point_light("lamp", glm::vec3(0.0f, 2.5f, 1.5f), glm::vec3(1.0f, 0.9f, 0.8f), 1.0f, 6.0f);
    b.camera(glm::vec3(0.0f, 3.0f, 8.0f), glm::vec3(0.0f, 0.8f, -1.0f));
    return b.finish();
}

// Objects on a floor lit by options.lights point lights only (default 32), spread evenly over the
// floor on a sunflower spiral with colours around the colour wheel: the light-volume workload.
assets::SceneAsset build_manylights(const BuiltinSceneOptions& options) {
    SceneBuilder b("manylights");
    b.ambient(glm::vec3(0.02f));
    const std::uint32_t plane = b.shape(geometry::make_plane(24.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t sphere = b.shape(geometry::make_uv_sphere(0.5f, 16, 32));
    const std::uint32_t floor = b.material(glm::vec3(0.5f), 0.0f, 0.3f);
    const std::uint32_t palette[] = {
        b.material(glm::vec3(0.85f), 0.0f, 0.5f),
        b.material(glm::vec3(0.6f, 0.55f, 0.5f), 0.0f, 0.3f),
        b.material(glm::vec3(0.9f, 0.85f, 0.7f), 0.5f, 0.7f),
    };
    b.renderable("floor", plane, floor, glm::vec3(0.0f));
    for (int i = 0; i < 49; ++i) {
        const glm::vec3 at(-7.5f + 2.5f * float(i % 7), 0.0f, -7.5f + 2.5f * float(i / 7));
        if (i % 2 == 0) {
            b.renderable("cube " + std::to_string(i), cube, palette[i % 3], at + glm::vec3(0, 0.5f, 0), glm::vec3(1.0f),
                         yaw(7.0f * float(i)));
        } else {
            b.renderable("sphere " + std::to_string(i), sphere, palette[i % 3], at + glm::vec3(0, 0.6f, 0),
                         glm::vec3(1.2f));
        }
    }
    const float golden_angle = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
    const int count = options.lights;
    for (int i = 0; i < count; ++i) {
        const float radius = 10.5f * std::sqrt((float(i) + 0.5f) / float(count));
        const float angle = golden_angle * float(i);
        const glm::vec3 position(radius * std::cos(angle), 0.8f + 0.35f * float(i % 3), radius * std::sin(angle));
        b.point_light("light " + std::to_string(i), position, hue_color(std::fmod(0.618034f * float(i), 1.0f)), 1.5f,
                      3.5f);
    }
    b.camera(glm::vec3(0.0f, 11.0f, 15.0f), glm::vec3(0.0f));
    return b.finish();
}

// The decals scene's pictures, made here (the stored file keeps them as PNGs beside it). Only
// +, -, *, / and sqrt, which round the same with every compiler, so the committed file matches
// the code wherever the tests run.
constexpr std::uint32_t kDecalPictureSize = 64;

std::uint8_t unorm8(float value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

// A decal's texture with the settings a decal wants: clamped at its edges, mipmapped.
assets::TextureAsset decal_texture(std::string name, assets::RgbaImage image, bool srgb) {
    assets::TextureAsset texture;
    texture.name = std::move(name);
    texture.srgb = srgb;
    texture.wrap_u = assets::TextureWrap::ClampToEdge;
    texture.wrap_v = assets::TextureWrap::ClampToEdge;
    texture.mips = assets::build_mips(std::move(image), srgb);
    return texture;
}

// White where `inside(u, v)` (u, v in 0..1 across the picture), transparent elsewhere: alpha is
// the share of 4 x 4 samples inside each texel, so the edges are smooth.
template <class Inside>
assets::TextureAsset decal_stencil(std::string name, Inside inside) {
    constexpr std::uint32_t n = kDecalPictureSize;
    assets::RgbaImage image{n, n, {}};
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            int hits = 0;
            for (int sy = 0; sy < 4; ++sy) {
                for (int sx = 0; sx < 4; ++sx) {
                    const float u = (float(x) + (float(sx) + 0.5f) / 4.0f) / float(n);
                    const float v = (float(y) + (float(sy) + 0.5f) / 4.0f) / float(n);
                    hits += inside(u, v) ? 1 : 0;
                }
            }
            // White even where transparent, so filtering draws no dark fringe.
            image.pixels.insert(image.pixels.end(), {255, 255, 255, unorm8(float(hits) / 16.0f)});
        }
    }
    return decal_texture(std::move(name), std::move(image), true);
}

// A ring with a dot in its middle.
assets::TextureAsset make_ring_picture() {
    return decal_stencil("decal ring", [](float u, float v) {
        const float r = std::sqrt((u - 0.5f) * (u - 0.5f) + (v - 0.5f) * (v - 0.5f));
        return (r > 0.3f && r < 0.44f) || r < 0.1f;
    });
}

// An arrow pointing along +u: a shaft and a triangular head.
assets::TextureAsset make_arrow_picture() {
    return decal_stencil("decal arrow", [](float u, float v) {
        const float off = std::abs(v - 0.5f);
        const bool shaft = u > 0.08f && u < 0.62f && off < 0.1f;
        const bool head = u >= 0.55f && u < 0.94f && off < 0.3f * (0.94f - u) / 0.39f;
        return shaft || head;
    });
}

// A tangent-space normal map (linear, z up): a disc of round bumps on a flat surround.
assets::TextureAsset make_bumps_normal_map() {
    constexpr std::uint32_t n = kDecalPictureSize;
    // Height at (u, v): 5 x 5 domes, each a hemisphere's cap, inside a circle of radius 0.45.
    const auto height = [](float u, float v) {
        const float du = u - 0.5f, dv = v - 0.5f;
        if (du * du + dv * dv > 0.45f * 0.45f) return 0.0f;
        const float cell_u = u * 5.0f - std::floor(u * 5.0f) - 0.5f;
        const float cell_v = v * 5.0f - std::floor(v * 5.0f) - 0.5f;
        const float d2 = (cell_u * cell_u + cell_v * cell_v) / (0.4f * 0.4f);
        return d2 < 1.0f ? 0.05f * std::sqrt(1.0f - d2) : 0.0f;
    };
    assets::RgbaImage image{n, n, {}};
    const float step = 1.0f / float(n);
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            const float u = (float(x) + 0.5f) * step, v = (float(y) + 0.5f) * step;
            const float dx = (height(u + step, v) - height(u - step, v)) / (2.0f * step);
            const float dy = (height(u, v + step) - height(u, v - step)) / (2.0f * step);
            const float length = std::sqrt(dx * dx + dy * dy + 1.0f);
            const glm::vec3 normal(-dx / length, -dy / length, 1.0f / length);
            image.pixels.insert(image.pixels.end(), {unorm8(normal.x * 0.5f + 0.5f), unorm8(normal.y * 0.5f + 0.5f),
                                                     unorm8(normal.z * 0.5f + 0.5f), 255});
        }
    }
    return decal_texture("decal bumps", std::move(image), false);
}

// Deferred decals (engine/scene/decal.hpp) on a lit floor: a plain coloured one, a ring (an albedo
// picture with alpha), a disc of bumps (a normal map, fading on steep surfaces), and an arrow whose
// box also holds two boxes: one receives decals and wears the arrow's shaft, the other
// (receive_decals false) keeps its own surface.
assets::SceneAsset build_decals(const BuiltinSceneOptions&) {
    SceneBuilder b("decals");
    b.ambient(glm::vec3(0.15f, 0.17f, 0.2f));
    const std::uint32_t plane = b.shape(geometry::make_plane(12.0f));
    const std::uint32_t cube = b.shape(geometry::make_cube(1.0f));
    const std::uint32_t floor = b.material(glm::vec3(0.55f), 0.0f, 0.2f);
    const std::uint32_t box = b.material(glm::vec3(0.8f, 0.78f, 0.74f), 0.0f, 0.4f);
    const scene::TextureHandle ring = b.texture(make_ring_picture());
    const scene::TextureHandle arrow = b.texture(make_arrow_picture());
    const scene::TextureHandle bumps = b.texture(make_bumps_normal_map());

    b.renderable("floor", plane, floor, glm::vec3(0.0f));
    b.renderable("box receiving decals", cube, box, glm::vec3(-1.0f, 0.4f, 2.0f), glm::vec3(0.8f));
    b.receive_decals(b.renderable("box without decals", cube, box, glm::vec3(1.0f, 0.4f, 2.0f), glm::vec3(0.8f)),
                     false);

    scene::Decal paint;
    paint.color = glm::vec4(0.85f, 0.2f, 0.1f, 1.0f);
    b.decal("paint decal", glm::vec3(-3.5f, 0.0f, -1.5f), glm::vec3(2.0f, 0.6f, 1.2f), paint, yaw(25.0f));
    scene::Decal ring_decal;
    ring_decal.color = glm::vec4(1.0f, 0.75f, 0.1f, 1.0f);
    ring_decal.albedo_texture = ring;
    b.decal("ring decal", glm::vec3(0.0f, 0.0f, -1.5f), glm::vec3(2.2f, 0.6f, 2.2f), ring_decal);
    scene::Decal bumps_decal;
    bumps_decal.color = glm::vec4(0.35f, 0.45f, 0.6f, 1.0f);
    bumps_decal.normal_map = bumps;
    bumps_decal.angle_fade = glm::vec2(60.0f, 85.0f);
    b.decal("bumps decal", glm::vec3(3.5f, 0.0f, -1.5f), glm::vec3(2.2f, 0.6f, 2.2f), bumps_decal);
    scene::Decal arrow_decal;
    arrow_decal.color = glm::vec4(0.1f, 0.6f, 0.9f, 1.0f);
    arrow_decal.albedo_texture = arrow;
    arrow_decal.opacity = 0.9f;
    // x -2.5..2.5, y -1.2..1.2, z 1..3: the floor and both boxes.
    b.decal("arrow decal", glm::vec3(0.0f, 0.0f, 2.0f), glm::vec3(5.0f, 2.4f, 2.0f), arrow_decal);

    b.light_shadows(b.directional_light("sun", glm::vec3(-0.4f, -1.0f, -0.5f), glm::vec3(1.0f, 0.96f, 0.88f), 1.0f),
                    scene::ShadowMode::Soft);
    b.camera(glm::vec3(0.0f, 5.5f, 7.5f), glm::vec3(0.0f, 0.0f, 0.3f));
    return b.finish();
}

// Nothing but the sky: a camera and the default environment, no objects or lights. What a frame
// costs before anything is drawn (issue 15's empty-scene benchmark).
assets::SceneAsset build_empty(const BuiltinSceneOptions&) {
    SceneBuilder b("empty");
    b.camera(glm::vec3(0.0f, 2.0f, 8.0f), glm::vec3(0.0f, 1.5f, 0.0f));
    return b.finish();
}

std::string peer_model_file() { return engine::data_path("assets/models/armor/armor.gltf").string(); }

// The peer's deferred sample (assets/models/armor/README.md describes its workload), converted to our axes. The
// sample's world has y pointing down, ours up: positions negate y. Its first-person camera keeps
// the negated eye position and view = Rx(pitch) * Ry(yaw) * translate(position); mirrored into our
// y-up world that is an eye at (-2.15, 0.3, 8.75) looking down -Z, turned by yaw -12.5 and pitch
// -0.75 degrees, i.e. towards the three models.
assets::SceneAsset build_peer(const BuiltinSceneOptions&) {
    const std::string file = peer_model_file();
    assets::SceneAsset armor = assets::load_gltf(file);

    assets::SceneAsset scene;
    scene.source = "built-in scene peer (" + file + ")";
    scene.environment.ambient = glm::vec3(0.0f);   // the sample has only the six point lights
    scene.environment.reflection_intensity = 0.0f; // and no environment reflections
    // The sample samples a 2048x2048 colour and normal map on the models and 1024x1024 ones on the
    // floor; its textures are not shipped, so stand-ins of those sizes are made here, at load.
    scene.textures.push_back(assets::make_panel_colour_map(2048, glm::vec3(0.6f, 0.58f, 0.55f), 16));
    scene.textures.push_back(assets::make_panel_normal_map(2048, 16));
    scene.textures.push_back(assets::make_panel_colour_map(1024, glm::vec3(0.55f, 0.5f, 0.45f), 8));
    scene.textures.push_back(assets::make_panel_normal_map(1024, 8));
    // Compressed as the sample's own are (its KTX files are BC3 on a device with BC): here as an
    // importer would, BC1 colour and BC5 normals (4 and 8 bits a texel against RGBA8's 32).
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
        scene.textures[t].compression = assets::compression_for(scene.textures[t].mips[0], t % 2 == 1);
    }
    for (std::uint32_t first_texture : {0u, 2u}) { // the models', then the floor's
        scene::Material textured;
        textured.smoothness = 0.4f;
        textured.albedo_texture = scene::TextureHandle{first_texture};
        textured.normal_map = scene::TextureHandle{first_texture + 1};
        scene.materials.push_back(textured);
    }
    for (assets::MeshAsset& mesh : armor.meshes) scene.meshes.push_back({std::move(mesh.data), 0});

    // Only the armor's mesh nodes and their ancestors: its empty "Sun" and "Camera" nodes carry
    // nothing. World matrices find the lowest point, where the floor goes.
    std::vector<bool> keep(armor.nodes.size(), false);
    for (std::size_t n = armor.nodes.size(); n-- > 0;) {
        if (!armor.nodes[n].meshes.empty()) keep[n] = true;
        if (keep[n] && armor.nodes[n].parent != kNone) keep[armor.nodes[n].parent] = true;
    }
    std::vector<glm::mat4> world(armor.nodes.size());
    float lowest = std::numeric_limits<float>::infinity();
    for (std::size_t n = 0; n < armor.nodes.size(); ++n) {
        const assets::NodeAsset& node = armor.nodes[n];
        const glm::mat4 local = scene::local_matrix({node.translation, node.rotation, node.scale});
        world[n] = node.parent == kNone ? local : world[node.parent] * local;
        for (std::uint32_t m : node.meshes) {
            for (const geometry::Vertex& v : scene.meshes[m].data.vertices) {
                lowest = std::min(lowest, (world[n] * glm::vec4(v.position, 1.0f)).y);
            }
        }
    }
    if (!std::isfinite(lowest)) throw Error(file, "the model draws nothing");

    const glm::vec3 instances[] = {{0.0f, 0.0f, 0.0f}, {-4.0f, 0.0f, -4.0f}, {4.0f, 0.0f, -4.0f}};
    for (int i = 0; i < 3; ++i) {
        assets::NodeAsset root;
        root.name = "armor " + std::to_string(i);
        root.translation = instances[i];
        const auto root_index = static_cast<std::uint32_t>(scene.nodes.size());
        scene.nodes.push_back(root);
        std::vector<std::uint32_t> copy_of(armor.nodes.size(), kNone);
        for (std::size_t n = 0; n < armor.nodes.size(); ++n) {
            if (!keep[n]) continue;
            const assets::NodeAsset& source = armor.nodes[n];
            assets::NodeAsset node;
            node.name = source.name;
            node.parent = source.parent == kNone ? root_index : copy_of[source.parent];
            node.translation = source.translation;
            node.rotation = source.rotation;
            node.scale = source.scale;
            node.meshes = source.meshes; // the instances share the meshes: one instanced draw
            copy_of[n] = static_cast<std::uint32_t>(scene.nodes.size());
            scene.nodes.push_back(std::move(node));
        }
    }

    geometry::MeshData floor = geometry::make_plane(16.0f); // one quad, two triangles
    floor.name = "floor";
    scene.meshes.push_back({std::move(floor), 1});
    assets::NodeAsset floor_node;
    floor_node.name = "floor";
    floor_node.translation = glm::vec3(0.0f, lowest, 0.0f);
    floor_node.meshes = {static_cast<std::uint32_t>(scene.meshes.size() - 1)};
    scene.nodes.push_back(std::move(floor_node));

    struct PeerLight {
        glm::vec3 position; // the sample's (y down)
        glm::vec3 color;
        float radius;
    };
    const PeerLight lights[] = {
        {{0.0f, 0.0f, 5.0f}, {1.5f, 1.5f, 1.5f}, 3.75f},   {{-2.30f, 0.0f, 1.05f}, {1.0f, 0.0f, 0.0f}, 15.0f},
        {{4.0f, -1.0f, 2.0f}, {0.0f, 0.0f, 2.5f}, 5.0f},   {{0.0f, -0.9f, 0.5f}, {1.0f, 1.0f, 0.0f}, 2.0f},
        {{5.0f, -0.5f, -3.54f}, {0.0f, 1.0f, 0.2f}, 5.0f}, {{7.07f, -1.0f, -7.07f}, {1.0f, 0.7f, 0.3f}, 25.0f},
    };
    for (std::size_t i = 0; i < std::size(lights); ++i) {
        assets::NodeAsset node;
        node.name = "light " + std::to_string(i);
        node.translation = lights[i].position * glm::vec3(1.0f, -1.0f, 1.0f);
        scene::Light light;
        light.type = scene::LightType::Point;
        light.color = lights[i].color;
        light.range = lights[i].radius;
        node.light = light;
        scene.nodes.push_back(std::move(node));
    }

    assets::NodeAsset camera_node;
    camera_node.name = "camera";
    camera_node.translation = glm::vec3(-2.15f, 0.3f, 8.75f);
    camera_node.rotation = yaw(-12.5f) * glm::angleAxis(glm::radians(-0.75f), glm::vec3(1, 0, 0));
    scene::Camera camera;
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = 0.1f;
    camera.far_plane = 256.0f;
    camera_node.camera = camera;
    scene.nodes.push_back(std::move(camera_node));
    return scene;
}

struct BuiltinScene {
    const char* name;
    assets::SceneAsset (*build)(const BuiltinSceneOptions&);
    bool stored; // written to assets/scenes by make-scenes
};
constexpr BuiltinScene kBuiltinScenes[] = {
    {"demo", &build_demo, true},
    {"shadows", &build_shadows, true},
    {"spotlights", &build_spotlights, true},
    {"reflections", &build_reflections, true},
    {"mixed", &build_mixed, true},
    {"transparent", &build_transparent, true},
    {"manylights", &build_manylights, true},
    {"decals", &build_decals, true},
    {"peer", &build_peer, false},
    {"reflections-inside-sharp", &build_reflections_inside_sharp, false},
    {"reflections-middle-short", &build_reflections_middle_short, false},
    {"reflections-one-probe", &build_reflections_one_probe, false},
    {"empty", &build_empty, false},
};

const BuiltinScene& find_scene(const std::string& name) {
    for (const BuiltinScene& s : kBuiltinScenes) {
        if (name == s.name) return s;
    }
    std::string known;
    for (const std::string& n : builtin_scene_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("--scene " + name, "no built-in scene of that name (known: " + known + "; or a .gltf/.glb file)");
}

void check_options(const BuiltinSceneOptions& options) {
    if (options.lights < 0 || options.lights > kMaxManyLights) {
        throw Error("--lights " + std::to_string(options.lights),
                    "the light count must be 0.." + std::to_string(kMaxManyLights));
    }
}

bool is_gltf_path(const std::string& text) {
    const std::string extension = std::filesystem::path(text).extension().string();
    return extension == ".gltf" || extension == ".glb";
}

} // namespace

std::vector<std::string> builtin_scene_names() {
    std::vector<std::string> names;
    for (const BuiltinScene& s : kBuiltinScenes) names.emplace_back(s.name);
    return names;
}

std::vector<std::string> stored_scene_names() {
    std::vector<std::string> names;
    for (const BuiltinScene& s : kBuiltinScenes) {
        if (s.stored) names.emplace_back(s.name);
    }
    return names;
}

std::string builtin_scene_file(const std::string& name) {
    return engine::data_path("assets/scenes/" + name + ".gltf").string();
}

assets::SceneAsset build_builtin_scene(const std::string& name, const BuiltinSceneOptions& options) {
    const BuiltinScene& scene = find_scene(name);
    check_options(options);
    return scene.build(options);
}

std::unique_ptr<SceneWorld> make_scene_world(const std::string& name, assets::SceneAsset asset) {
    auto world = std::make_unique<SceneWorld>();
    world->name = name;
    const assets::InstantiatedScene scene =
        assets::instantiate_scene(std::move(asset), world->registry, world->meshes, world->materials, world->textures);
    world->camera = scene.camera;
    world->environment.ambient = scene.environment.ambient;
    world->environment.sky_zenith = scene.environment.sky_zenith;
    world->environment.sky_horizon = scene.environment.sky_horizon;
    world->environment.ground = scene.environment.ground;
    world->environment.reflection_intensity = scene.environment.reflection_intensity;
    world->environment.ambient_from_sky = scene.environment.ambient_from_sky;
    world->environment.sky_ambient_intensity = scene.environment.sky_ambient_intensity;
    // A file without a camera gets one that frames everything it draws.
    if (world->camera.is_null()) world->camera = scene::add_framing_camera(world->registry, world->name);
    return world;
}

std::unique_ptr<SceneWorld> make_builtin_scene(const std::string& name, const BuiltinSceneOptions& options) {
    const BuiltinScene& scene = find_scene(name);
    check_options(options);
    // manylights is stored with the default count; any other count is built in code.
    const bool file_matches = scene.stored && (name != "manylights" || options.lights == kDefaultManyLights);
    const std::string file = builtin_scene_file(name);
    if (file_matches && std::filesystem::exists(file)) return make_scene_world(name, assets::load_gltf(file));
    return make_scene_world(name, scene.build(options));
}

std::unique_ptr<SceneWorld> load_scene_file(const std::string& path) {
    if (!is_gltf_path(path)) throw Error(path, "not a glTF file (expected .gltf or .glb)");
    return make_scene_world(path, assets::load_gltf(path));
}

std::unique_ptr<SceneWorld> open_scene(const std::string& name_or_file, const BuiltinSceneOptions& options) {
    if (is_gltf_path(name_or_file)) return load_scene_file(name_or_file);
    return make_builtin_scene(name_or_file, options);
}

} // namespace game
