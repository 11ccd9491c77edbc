#include "engine/geometry/mesh_data.hpp"

#include <algorithm>
#include <string>

#include <glm/common.hpp>
#include <stdexcept>

namespace engine::geometry {

MeshHandle MeshLibrary::add(MeshData mesh) {
    meshes_.push_back(std::move(mesh));
    return MeshHandle{static_cast<std::uint32_t>(meshes_.size() - 1)};
}

const MeshData& MeshLibrary::get(MeshHandle handle) const {
    if (handle.id >= meshes_.size()) {
        throw std::out_of_range("mesh handle " + std::to_string(handle.id) + " is not in the library of " +
                                std::to_string(meshes_.size()) + " meshes");
    }
    return meshes_[handle.id];
}

void MeshLibrary::release_cpu_copy(MeshHandle handle) {
    get(handle); // the range check
    MeshData& mesh = meshes_[handle.id];
    if (mesh.keep_cpu_copy || mesh.cpu_copy_released) return;
    mesh.released_vertex_count = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.released_index_count = static_cast<std::uint32_t>(mesh.indices.size());
    mesh.cpu_copy_released = true;
    // Swapped with empty vectors: clear() would keep the capacity.
    std::vector<Vertex>().swap(mesh.vertices);
    std::vector<std::uint32_t>().swap(mesh.indices);
}

void MeshLibrary::keep_cpu_copy(MeshHandle handle) {
    get(handle);
    meshes_[handle.id].keep_cpu_copy = true;
}

void compute_bounds(MeshData& mesh) {
    if (mesh.vertices.empty()) {
        mesh.bounds_min = mesh.bounds_max = glm::vec3(0.0f);
        return;
    }
    glm::vec3 lo = mesh.vertices.front().position;
    glm::vec3 hi = lo;
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
}

} // namespace engine::geometry
