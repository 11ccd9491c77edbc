#include "builtin_scenes.hpp"

#include <cmath>

#include <glm/ext/quaternion_transform.hpp>
#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/assets/primitives.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"

namespace game {
namespace {

using namespace engine;

// A rotation whose -Z axis points along `direction` (cameras and lights look down -Z).
glm::quat looking_along(const glm::vec3& direction) {
    const glm::vec3 forward = glm::normalize(direction);
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    return glm::quatLookAtRH(forward, up);
}

scene::MeshHandle add_mesh(SceneWorld& world, assets::MeshData mesh) {
    return scene::MeshHandle{world.meshes.add(std::move(mesh))};
}

ecs::Entity add_renderable(SceneWorld& world, scene::MeshHandle mesh, scene::MaterialHandle material,
                           const glm::vec3& position, const glm::vec3& scale = glm::vec3(1.0f),
                           const glm::quat& rotation = glm::quat(1, 0, 0, 0)) {
    const assets::MeshData& data = world.meshes.get(mesh.id);
    const ecs::Entity entity = world.registry.create();
    world.registry.emplace<scene::Transform>(entity, scene::Transform{position, rotation, scale});
    world.registry.emplace<scene::MeshRef>(entity, scene::MeshRef{mesh, {data.bounds_min, data.bounds_max}});
    world.registry.emplace<scene::MaterialRef>(entity, scene::MaterialRef{material});
    return entity;
}

ecs::Entity add_camera(SceneWorld& world, const glm::vec3& position, const glm::vec3& target, bool hdr) {
    const ecs::Entity entity = world.registry.create();
    world.registry.emplace<scene::Transform>(entity, scene::Transform{position, looking_along(target - position)});
    scene::Camera camera;
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = 0.3f;
    camera.far_plane = 200.0f;
    camera.hdr = hdr;
    world.registry.emplace<scene::Camera>(entity, camera);
    world.camera = entity;
    return entity;
}

ecs::Entity add_directional_light(SceneWorld& world, const glm::vec3& direction, const glm::vec3& color,
                                  float intensity) {
    const ecs::Entity entity = world.registry.create();
    world.registry.emplace<scene::Transform>(entity, scene::Transform{glm::vec3(0.0f), looking_along(direction)});
    scene::Light light;
    light.type = scene::LightType::Directional;
    light.color = color;
    light.intensity = intensity;
    world.registry.emplace<scene::Light>(entity, light);
    return entity;
}

scene::MaterialHandle add_material(SceneWorld& world, const glm::vec3& albedo, float metallic, float smoothness) {
    scene::Material material;
    material.albedo = glm::vec4(albedo, 1.0f);
    material.metallic = metallic;
    material.smoothness = smoothness;
    return world.materials.add(material);
}

// The foundation's lit scene: a floor, a row of cubes and a sphere under one directional light.
void build_demo(SceneWorld& world) {
    world.environment.ambient = glm::vec3(0.15f, 0.17f, 0.2f);
    const scene::MeshHandle plane = add_mesh(world, assets::make_plane(12.0f));
    const scene::MeshHandle cube = add_mesh(world, assets::make_cube(1.0f));
    const scene::MeshHandle sphere = add_mesh(world, assets::make_uv_sphere(0.5f, 16, 32));
    const scene::MaterialHandle floor = add_material(world, glm::vec3(0.55f), 0.0f, 0.2f);
    const scene::MaterialHandle red = add_material(world, glm::vec3(0.8f, 0.1f, 0.08f), 0.0f, 0.6f);
    const scene::MaterialHandle green = add_material(world, glm::vec3(0.1f, 0.6f, 0.15f), 0.0f, 0.4f);
    const scene::MaterialHandle blue = add_material(world, glm::vec3(0.1f, 0.2f, 0.8f), 0.0f, 0.7f);
    const scene::MaterialHandle gold = add_material(world, glm::vec3(0.9f, 0.72f, 0.3f), 0.0f, 0.8f);

    add_renderable(world, plane, floor, glm::vec3(0.0f));
    add_renderable(world, cube, red, glm::vec3(-2.5f, 0.5f, 0.0f));
    add_renderable(world, cube, green, glm::vec3(0.0f, 0.75f, 1.0f), glm::vec3(1.5f),
                   glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0)));
    add_renderable(world, cube, blue, glm::vec3(2.5f, 0.5f, -0.5f), glm::vec3(1.0f, 1.0f, 2.0f),
                   glm::angleAxis(glm::radians(-20.0f), glm::vec3(0, 1, 0)));
    add_renderable(world, sphere, gold, glm::vec3(1.4f, 0.6f, 2.4f), glm::vec3(1.2f));
    // A low wall of small stones with one material: with one light they batch (dynamically, or
    // instanced when the mirrored one is left aside).
    const scene::MaterialHandle stone = add_material(world, glm::vec3(0.45f, 0.42f, 0.38f), 0.0f, 0.3f);
    for (int i = 0; i < 8; ++i) {
        const float x = -4.2f + 1.2f * float(i);
        const glm::vec3 scale = i == 5 ? glm::vec3(-0.4f, 0.3f, 0.4f) : glm::vec3(0.4f, 0.3f + 0.05f * float(i % 3), 0.4f);
        add_renderable(world, cube, stone, glm::vec3(x, 0.15f, 3.6f), scale,
                       glm::angleAxis(glm::radians(10.0f * float(i)), glm::vec3(0, 1, 0)));
    }
    add_directional_light(world, glm::vec3(-0.4f, -1.0f, 0.6f), glm::vec3(1.0f, 0.96f, 0.88f), 1.0f);
    add_camera(world, glm::vec3(0.0f, 4.0f, 8.0f), glm::vec3(0.0f, 0.5f, 0.0f), true);
}

// Catlike Coding's Shadows scene (Rendering 7, used by the deferred tutorial): 66 objects, cubes and
// spheres on a plane, all with one standard material, two directional lights and ambient 0, so the
// draw-call table of ../shared/reference/deferred-path-facts.md can be checked against it.
void build_shadows(SceneWorld& world) {
    world.environment.ambient = glm::vec3(0.0f);
    const scene::MeshHandle plane = add_mesh(world, assets::make_plane(24.0f));
    const scene::MeshHandle cube = add_mesh(world, assets::make_cube(1.0f));
    const scene::MeshHandle sphere = add_mesh(world, assets::make_uv_sphere(0.5f, 16, 32));
    const scene::MaterialHandle standard = add_material(world, glm::vec3(0.8f), 0.0f, 0.5f);

    add_renderable(world, plane, standard, glm::vec3(0.0f));
    // 65 objects on a 13 x 5 grid: cubes and spheres alternate, some cubes rotated and stacked.
    int placed = 0;
    for (int row = 0; row < 5; ++row) {
        for (int column = 0; column < 13; ++column, ++placed) {
            const glm::vec3 position(-9.0f + 1.5f * float(column), 0.5f, -4.0f + 2.0f * float(row));
            if ((row + column) % 2 == 0) {
                const float angle = glm::radians(15.0f * float((row * 13 + column) % 6));
                const float height = 1.0f + 0.5f * float((column + 2 * row) % 3);
                add_renderable(world, cube, standard, position + glm::vec3(0.0f, 0.5f * (height - 1.0f), 0.0f),
                               glm::vec3(1.0f, height, 1.0f), glm::angleAxis(angle, glm::vec3(0, 1, 0)));
            } else {
                add_renderable(world, sphere, standard, position);
            }
        }
    }
    add_directional_light(world, glm::vec3(-0.3f, -1.0f, -0.5f), glm::vec3(1.0f, 0.95f, 0.85f), 1.0f);
    add_directional_light(world, glm::vec3(0.6f, -0.7f, 0.4f), glm::vec3(0.45f, 0.55f, 0.75f), 0.6f);
    add_camera(world, glm::vec3(0.0f, 9.0f, 13.0f), glm::vec3(0.0f, 0.0f, 0.0f), true);
}

struct BuiltinScene {
    const char* name;
    void (*build)(SceneWorld&);
};
constexpr BuiltinScene kBuiltinScenes[] = {
    {"demo", &build_demo},
    {"shadows", &build_shadows},
};

} // namespace

std::vector<std::string> builtin_scene_names() {
    std::vector<std::string> names;
    for (const BuiltinScene& s : kBuiltinScenes) names.emplace_back(s.name);
    return names;
}

std::unique_ptr<SceneWorld> make_builtin_scene(const std::string& name) {
    for (const BuiltinScene& s : kBuiltinScenes) {
        if (name != s.name) continue;
        auto world = std::make_unique<SceneWorld>();
        world->name = name;
        s.build(*world);
        return world;
    }
    std::string known;
    for (const std::string& n : builtin_scene_names()) known += (known.empty() ? "" : ", ") + n;
    throw engine::Error("--scene " + name, "no built-in scene of that name (known: " + known + ")");
}

} // namespace game
