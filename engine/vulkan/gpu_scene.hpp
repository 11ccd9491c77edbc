#pragma once
// The GPU scene: what the frames draw from and that outlives them. The scene's meshes (uploaded
// from the mesh library, by MeshHandle), the backend's own meshes (the light volumes and the unit
// cube that reflection probe boxes and decals are drawn as) and the texture table (the scene's
// textures, and a set of them per material). Frames name these by the plan's indices (MeshId, a
// material's texture slots), which render::validate_plan checks against it once per frame.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "engine/assets/scene_asset.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/vulkan/resources.hpp"
#include "engine/vulkan/textures.hpp"

namespace engine::vulkan {

struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    std::uint32_t index_count = 0;
    std::uint32_t vertex_count = 0;
};

class GpuScene {
public:
    // Uploads the backend's own meshes: exactly those the frontend's light volume scales were
    // measured on (render/light_volumes.hpp), and the unit cube.
    explicit GpuScene(Context& context);

    // Uploads the library's meshes past those already uploaded (mesh i keeps MeshId i). A mesh
    // without vertices or indices is an Error naming it.
    void upload_meshes(const geometry::MeshLibrary& library);
    // Textures, likewise appended (TextureTable::upload).
    void upload_textures(std::span<const assets::TextureAsset> textures,
                         const std::function<void(std::size_t)>& on_uploaded) {
        textures_.upload(textures, on_uploaded);
    }
    // Drops the scene's meshes and textures (the caller waits for the device first); the
    // backend's own meshes and the default textures stay.
    void release_scene();

    std::uint32_t mesh_count() const { return static_cast<std::uint32_t>(meshes_.size()); }
    // A plan's mesh: a library mesh or one of the backend's (kLightSphere, kLightPyramid, kUnitCube).
    const GpuMesh& mesh(render::MeshId id) const;
    // Set 1 of the scene pipelines: the material's four textures.
    VkDescriptorSet material_textures(const render::MaterialGpu& material) {
        return textures_.set_for(material.albedo_texture, material.normal_texture, material.occlusion_texture,
                                 material.emission_texture);
    }
    VkDescriptorSetLayout material_layout() const { return textures_.layout(); }
    const TextureTable& textures() const { return textures_; }

private:
    GpuMesh upload(const geometry::MeshData& data);

    Context& context_;
    std::vector<GpuMesh> meshes_; // by MeshHandle
    GpuMesh light_sphere_;        // render::kLightSphere
    GpuMesh light_pyramid_;       // render::kLightPyramid
    GpuMesh unit_cube_;           // render::kUnitCube
    TextureTable textures_;
};

} // namespace engine::vulkan
