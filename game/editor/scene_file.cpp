#include "editor/scene_file.hpp"

#include <algorithm>
#include <map>

#include "builtin_scenes.hpp"
#include "engine/assets/gltf_writer.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"

namespace game::editor {

engine::assets::SceneAsset scene_asset_of(const SceneWorld& world) {
    using engine::ecs::Entity;
    auto& registry = const_cast<engine::ecs::Registry&>(world.registry);
    engine::assets::SceneAsset asset;
    asset.source = world.name;
    for (const engine::assets::TextureAsset& texture : world.textures.all()) {
        if (texture.pixels_released) {
            throw engine::Error("save: texture '" + texture.name + "' has no pixels (released after its upload)");
        }
        asset.textures.push_back(texture);
    }
    asset.materials.assign(world.materials.materials().begin(), world.materials.materials().end());
    const engine::render::Environment& environment = world.environment;
    asset.environment = {environment.ambient,
                         environment.sky_zenith,
                         environment.sky_horizon,
                         environment.ground,
                         environment.reflection_intensity,
                         environment.ambient_from_sky,
                         environment.sky_ambient_intensity};

    // Entity order (the order a load made them in), each parent before its children.
    std::vector<Entity> entities;
    for (auto [entity, transform] : registry.view<const engine::scene::Transform>()) entities.push_back(entity);
    std::sort(entities.begin(), entities.end(), [](Entity a, Entity b) { return a.index < b.index; });
    std::map<std::uint32_t, std::uint32_t> node_of; // entity index -> node index
    std::vector<Entity> ordered;
    while (ordered.size() < entities.size()) {
        const std::size_t before = ordered.size();
        for (Entity entity : entities) {
            if (node_of.contains(entity.index)) continue;
            const Entity parent = registry.get<engine::scene::Transform>(entity).parent;
            const bool root = parent.is_null() || !registry.has<engine::scene::Transform>(parent);
            if (!root && !node_of.contains(parent.index)) continue;
            node_of[entity.index] = static_cast<std::uint32_t>(ordered.size());
            ordered.push_back(entity);
        }
        if (ordered.size() == before) throw engine::Error("save: the parents form a loop");
    }

    for (Entity entity : ordered) {
        const auto& transform = registry.get<engine::scene::Transform>(entity);
        engine::assets::NodeAsset node;
        if (const auto* name = registry.try_get<engine::scene::Name>(entity)) node.name = name->text;
        const bool root = transform.parent.is_null() || !registry.has<engine::scene::Transform>(transform.parent);
        node.parent = root ? engine::assets::kNone : node_of.at(transform.parent.index);
        node.translation = transform.position;
        node.rotation = transform.rotation;
        node.scale = transform.scale;
        if (const auto* mesh = registry.try_get<engine::scene::MeshRef>(entity)) {
            const engine::geometry::MeshData& data = world.meshes.get(mesh->mesh);
            if (data.cpu_copy_released) {
                throw engine::Error("save: mesh '" + data.name + "' has no vertices (released after its upload)");
            }
            const auto* material = registry.try_get<engine::scene::MaterialRef>(entity);
            node.meshes.push_back(static_cast<std::uint32_t>(asset.meshes.size()));
            asset.meshes.push_back({data, material ? material->material.id : engine::assets::kNone});
            node.cast_shadows = mesh->cast_shadows;
            node.receive_shadows = mesh->receive_shadows;
            node.receive_decals = mesh->receive_decals;
        }
        if (const auto* light = registry.try_get<engine::scene::Light>(entity)) node.light = *light;
        if (const auto* camera = registry.try_get<engine::scene::Camera>(entity)) node.camera = *camera;
        if (const auto* probe = registry.try_get<engine::scene::ReflectionProbe>(entity)) node.probe = *probe;
        if (const auto* decal = registry.try_get<engine::scene::Decal>(entity)) node.decal = *decal;
        asset.nodes.push_back(std::move(node));
    }
    return asset;
}

void save_world(const SceneWorld& world, const std::string& path) {
    engine::assets::write_gltf(scene_asset_of(world), path);
}

} // namespace game::editor
