#include "engine/assets/scene_instantiate.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <glm/common.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vector_relational.hpp>

#include "engine/assets/geometry_index.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"

namespace engine::assets {

using geometry::MeshData;
using geometry::MeshHandle;
using geometry::MeshLibrary;
namespace {

std::string where(const SceneAsset& asset, const char* kind, std::size_t index) {
    return (asset.source.empty() ? std::string("scene") : asset.source) + ": " + kind + " " + std::to_string(index);
}

void check_texture(const SceneAsset& asset, std::size_t material, scene::TextureHandle texture) {
    if (texture.valid() && texture.id >= asset.textures.size()) {
        throw Error(where(asset, "material", material), "texture " + std::to_string(texture.id) + " out of range (" +
                                                            std::to_string(asset.textures.size()) + " textures)");
    }
}

scene::TextureHandle rebase(scene::TextureHandle texture, std::size_t base) {
    return texture.valid() ? scene::TextureHandle{static_cast<std::uint32_t>(base + texture.id)} : texture;
}

} // namespace

void check_scene_asset(const SceneAsset& asset) {
    for (std::size_t m = 0; m < asset.materials.size(); ++m) {
        const scene::Material& material = asset.materials[m];
        for (scene::TextureHandle t :
             {material.albedo_texture, material.normal_map, material.occlusion_map, material.emission_map}) {
            check_texture(asset, m, t);
        }
    }
    for (std::size_t m = 0; m < asset.meshes.size(); ++m) {
        const MeshData& data = asset.meshes[m].data;
        if (data.indices.size() % 3 != 0) {
            throw Error(where(asset, "mesh", m),
                        std::to_string(data.indices.size()) + " indices do not make a triangle list");
        }
        for (std::uint32_t index : data.indices) {
            if (index >= data.vertices.size()) {
                throw Error(where(asset, "mesh", m), "vertex index " + std::to_string(index) + " out of range (" +
                                                         std::to_string(data.vertices.size()) + " vertices)");
            }
        }
        const std::uint32_t material = asset.meshes[m].material;
        if (material != kNone && material >= asset.materials.size()) {
            throw Error(where(asset, "mesh", m), "material " + std::to_string(material) + " out of range (" +
                                                     std::to_string(asset.materials.size()) + " materials)");
        }
    }
    for (std::size_t n = 0; n < asset.nodes.size(); ++n) {
        const NodeAsset& node = asset.nodes[n];
        if (node.parent != kNone && node.parent >= n) {
            throw Error(where(asset, "node", n), "parent " + std::to_string(node.parent) +
                                                     " does not come before the node (parents come first)");
        }
        const auto finite = [](const auto& v) { return !glm::any(glm::isnan(v)) && !glm::any(glm::isinf(v)); };
        if (!finite(node.translation) ||
            !finite(glm::vec4(node.rotation.x, node.rotation.y, node.rotation.z, node.rotation.w)) ||
            !finite(node.scale)) {
            throw Error(where(asset, "node", n), "its translation, rotation and scale must be finite");
        }
        if (std::abs(glm::length(node.rotation) - 1.0f) > 1e-3f) {
            throw Error(where(asset, "node", n), "its rotation is not a unit quaternion (length " +
                                                     std::to_string(glm::length(node.rotation)) + ")");
        }
        if (node.camera) {
            if (const std::optional<std::string> problem = scene::camera_problem(*node.camera)) {
                throw Error(where(asset, "node", n), "its camera cannot render: " + *problem);
            }
        }
        if (node.decal) {
            for (const scene::TextureHandle texture : {node.decal->albedo_texture, node.decal->normal_map}) {
                if (texture.valid() && texture.id >= asset.textures.size()) {
                    throw Error(where(asset, "node", n), "decal texture " + std::to_string(texture.id) +
                                                             " out of range (" + std::to_string(asset.textures.size()) +
                                                             " textures)");
                }
            }
            if (const std::optional<std::string> problem = scene::decal_problem(*node.decal)) {
                throw Error(where(asset, "node", n), "its decal cannot be drawn: " + *problem);
            }
        }
        for (std::uint32_t mesh : node.meshes) {
            if (mesh >= asset.meshes.size()) {
                throw Error(where(asset, "node", n), "mesh " + std::to_string(mesh) + " out of range (" +
                                                         std::to_string(asset.meshes.size()) + " meshes)");
            }
        }
    }
}

namespace {

// `movable` is the asset itself when its pixels and vertices may be moved out, else null.
InstantiatedScene instantiate(const SceneAsset& asset, SceneAsset* movable, ecs::Registry& registry,
                              MeshLibrary& meshes, scene::MaterialTable& materials, TextureLibrary& textures) {
    // Everything is checked before anything is created, so a bad asset leaves the world untouched.
    check_scene_asset(asset);

    const std::size_t texture_base = textures.size();
    for (std::size_t t = 0; t < asset.textures.size(); ++t) {
        textures.add(movable ? std::move(movable->textures[t]) : asset.textures[t]);
    }

    std::vector<scene::MaterialHandle> material_of(asset.materials.size());
    for (std::size_t m = 0; m < asset.materials.size(); ++m) {
        scene::Material material = asset.materials[m];
        material.albedo_texture = rebase(material.albedo_texture, texture_base);
        material.normal_map = rebase(material.normal_map, texture_base);
        material.occlusion_map = rebase(material.occlusion_map, texture_base);
        material.emission_map = rebase(material.emission_map, texture_base);
        material_of[m] = materials.add(material);
    }
    scene::MaterialHandle default_material;
    auto material_for = [&](std::uint32_t index) {
        if (index != kNone) return material_of[index];
        if (!default_material.valid()) default_material = materials.add(scene::Material{});
        return default_material;
    };

    // Geometry ids are asset mesh indices; the first mesh of each shape is added to the library.
    // Every mesh is compared before any is moved: the index reads the earlier meshes' vertices.
    GeometryIndex geometry;
    std::vector<std::uint32_t> first_of(asset.meshes.size());
    for (std::size_t m = 0; m < asset.meshes.size(); ++m) {
        first_of[m] = geometry.find_or_add(asset.meshes[m].data, static_cast<std::uint32_t>(m));
    }
    std::vector<MeshHandle> mesh_of(asset.meshes.size());
    for (std::size_t m = 0; m < asset.meshes.size(); ++m) {
        if (first_of[m] != m) {
            mesh_of[m] = mesh_of[first_of[m]];
        } else {
            mesh_of[m] = meshes.add(movable ? std::move(movable->meshes[m].data) : asset.meshes[m].data);
        }
    }
    auto attach_mesh = [&](ecs::Entity entity, std::uint32_t index, const NodeAsset& node) {
        const MeshData& data = meshes.get(mesh_of[index]);
        registry.emplace<scene::MeshRef>(entity, scene::MeshRef{mesh_of[index],
                                                                {data.bounds_min, data.bounds_max},
                                                                node.cast_shadows,
                                                                node.receive_shadows,
                                                                node.receive_decals});
        registry.emplace<scene::MaterialRef>(entity, scene::MaterialRef{material_for(asset.meshes[index].material)});
    };

    InstantiatedScene result;
    result.environment = asset.environment;
    result.nodes.reserve(asset.nodes.size());
    for (const NodeAsset& node : asset.nodes) {
        const ecs::Entity entity = registry.create();
        result.nodes.push_back(entity);
        const ecs::Entity parent = node.parent == kNone ? ecs::Entity::null() : result.nodes[node.parent];
        registry.emplace<scene::Transform>(entity,
                                           scene::Transform{node.translation, node.rotation, node.scale, parent});
        registry.emplace<scene::Name>(entity, scene::Name{node.name});
        if (node.meshes.size() == 1) {
            attach_mesh(entity, node.meshes.front(), node);
        } else {
            for (std::size_t m = 0; m < node.meshes.size(); ++m) {
                const std::uint32_t mesh = node.meshes[m];
                const ecs::Entity part = registry.create();
                scene::Transform transform;
                transform.parent = entity;
                registry.emplace<scene::Transform>(part, transform);
                // A part is a node of its own once written (one mesh a node), so it is named as one.
                registry.emplace<scene::Name>(part, scene::Name{node.name + " (mesh " + std::to_string(m) + ")"});
                attach_mesh(part, mesh, node);
            }
        }
        if (node.light) registry.emplace<scene::Light>(entity, *node.light);
        if (node.probe) registry.emplace<scene::ReflectionProbe>(entity, *node.probe);
        if (node.decal) {
            scene::Decal decal = *node.decal;
            decal.albedo_texture = rebase(decal.albedo_texture, texture_base);
            decal.normal_map = rebase(decal.normal_map, texture_base);
            registry.emplace<scene::Decal>(entity, decal);
        }
        if (node.camera) {
            registry.emplace<scene::Camera>(entity, *node.camera);
            if (result.camera.is_null()) result.camera = entity;
        }
    }
    return result;
}

} // namespace

InstantiatedScene instantiate_scene(const SceneAsset& asset, ecs::Registry& registry, MeshLibrary& meshes,
                                    scene::MaterialTable& materials, TextureLibrary& textures) {
    return instantiate(asset, nullptr, registry, meshes, materials, textures);
}

InstantiatedScene instantiate_scene(SceneAsset&& asset, ecs::Registry& registry, MeshLibrary& meshes,
                                    scene::MaterialTable& materials, TextureLibrary& textures) {
    return instantiate(asset, &asset, registry, meshes, materials, textures);
}

} // namespace engine::assets
