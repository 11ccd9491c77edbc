#pragma once
// GeometryIndex: finds meshes whose geometry is identical, byte for byte (vertices and indices;
// the name does not count). A scene file reuses one set of accessors for the same shape drawn with
// several materials, and a SceneAsset repeats the MeshData in each of those MeshAssets; the writer
// and instantiate_scene use this to keep one copy.
#include <cstdint>
#include <unordered_map>

#include "engine/geometry/mesh_data.hpp"

namespace engine::assets {

class GeometryIndex {
public:
    // The id stored with the first mesh seen whose geometry equals `mesh`; when there is none,
    // remembers `mesh` (by address: it must outlive the index) under `id` and returns `id`.
    std::uint32_t find_or_add(const geometry::MeshData& mesh, std::uint32_t id);

private:
    struct Entry {
        const geometry::MeshData* mesh;
        std::uint32_t id;
    };
    std::unordered_multimap<std::uint64_t, Entry> by_hash_;
};

} // namespace engine::assets
