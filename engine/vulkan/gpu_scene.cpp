#include "engine/vulkan/gpu_scene.hpp"

#include <cstring>
#include <string>

#include "engine/geometry/primitives.hpp"
#include "engine/render/light_volumes.hpp"

namespace engine::vulkan {

GpuScene::GpuScene(Context& context) : context_(context), textures_(context) {
    light_sphere_ = upload(geometry::make_icosphere(render::kLightSphereRadius, render::kLightSphereSubdivisions));
    light_pyramid_ = upload(geometry::make_spot_pyramid());
    unit_cube_ = upload(geometry::make_cube(1.0f));
}

void GpuScene::upload_meshes(const geometry::MeshLibrary& library) {
    for (std::size_t i = meshes_.size(); i < library.size(); ++i) {
        const geometry::MeshData& data = library.get(geometry::MeshHandle{static_cast<std::uint32_t>(i)});
        if (data.cpu_copy_released) {
            throw Error("backend: mesh " + std::to_string(i) + " ('" + data.name +
                        "') was released after an earlier upload (keep_cpu_copy keeps it)");
        }
        if (data.vertices.empty() || data.indices.empty()) {
            throw Error("backend: mesh " + std::to_string(i) + " ('" + data.name + "') has no vertices or indices");
        }
        meshes_.push_back(upload(data));
    }
}

void GpuScene::release_scene() {
    meshes_.clear();
    textures_.release_scene_textures();
}

const GpuMesh& GpuScene::mesh(render::MeshId id) const {
    switch (id) {
        case render::kLightSphere:
            return light_sphere_;
        case render::kLightPyramid:
            return light_pyramid_;
        case render::kUnitCube:
            return unit_cube_;
        default:
            ENGINE_ASSERT(id < meshes_.size(), "validate_plan checks every mesh is uploaded");
            return meshes_[id];
    }
}

// Through a staging buffer: the mesh buffers are device-local.
GpuMesh GpuScene::upload(const geometry::MeshData& data) {
    const VkDeviceSize vertex_bytes = data.vertices.size() * sizeof(geometry::Vertex);
    const VkDeviceSize index_bytes = data.indices.size() * sizeof(std::uint32_t);
    Buffer staging(context_, vertex_bytes + index_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::memcpy(staging.mapped(), data.vertices.data(), vertex_bytes);
    std::memcpy(static_cast<std::uint8_t*>(staging.mapped()) + vertex_bytes, data.indices.data(), index_bytes);
    GpuMesh mesh;
    mesh.vertices =
        Buffer(context_, vertex_bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    mesh.indices =
        Buffer(context_, index_bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    mesh.index_count = static_cast<std::uint32_t>(data.indices.size());
    mesh.vertex_count = static_cast<std::uint32_t>(data.vertices.size());
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        const VkBufferCopy vertex_copy{0, 0, vertex_bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), mesh.vertices.handle(), 1, &vertex_copy);
        const VkBufferCopy index_copy{vertex_bytes, 0, index_bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), mesh.indices.handle(), 1, &index_copy);
    });
    return mesh;
}

} // namespace engine::vulkan
