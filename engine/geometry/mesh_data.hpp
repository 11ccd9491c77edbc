#pragma once
// CPU-side mesh data: what a loader or a primitive generator produces and the backend uploads.
// Meshes live in a MeshLibrary; a scene refers to one by its MeshHandle (the index in the library),
// and the backend mirrors the library index-for-index on the GPU.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/geometry/mesh_handle.hpp"

namespace engine::geometry {

// 48 bytes, interleaved: the layout the vertex shaders read (location 0..3).
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec4 tangent; // xyz tangent, w = handedness of the bitangent
};
static_assert(sizeof(Vertex) == 48, "vertex layout is shared with the shaders");

struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // triangle list, counter-clockwise front faces
    glm::vec3 bounds_min{0.0f};
    glm::vec3 bounds_max{0.0f};
    // Once the backend holds a mesh, the CPU copy is dead weight unless something on the CPU reads
    // it afterwards: MeshLibrary::release_cpu_copy frees it unless this is set (render's
    // release_uploaded_meshes sets it for the meshes dynamic batching may transform).
    bool keep_cpu_copy = false;
    // Set by release_cpu_copy: the vertices and indices are gone, their counts stay (the planner's
    // statistics and batching limits read them).
    bool cpu_copy_released = false;
    std::uint32_t released_vertex_count = 0;
    std::uint32_t released_index_count = 0;

    std::size_t vertex_count() const { return cpu_copy_released ? released_vertex_count : vertices.size(); }
    std::size_t index_count() const { return cpu_copy_released ? released_index_count : indices.size(); }
};

class MeshLibrary {
public:
    MeshHandle add(MeshData mesh);
    // Throws std::out_of_range for a handle this library did not give out.
    const MeshData& get(MeshHandle handle) const;
    // After the backend uploaded the mesh: frees its vertices and indices (their memory, not just
    // their size) unless keep_cpu_copy; the counts and bounds stay. Throws like get().
    void release_cpu_copy(MeshHandle handle);
    // Marks the mesh as read on the CPU after its upload (release_cpu_copy leaves it). Throws like get().
    void keep_cpu_copy(MeshHandle handle);
    std::size_t size() const { return meshes_.size(); }
    const std::vector<MeshData>& all() const { return meshes_; }

private:
    std::vector<MeshData> meshes_;
};

// Recomputes bounds_min/bounds_max from the vertices.
void compute_bounds(MeshData& mesh);

} // namespace engine::geometry
