#include "engine/assets/geometry_index.hpp"

#include <cstring>

namespace engine::assets {

using geometry::MeshData;
using geometry::Vertex;
namespace {

// FNV-1a over the raw bytes: Vertex is 12 floats without padding, so equal bytes mean equal data.
std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t hash) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}

std::uint64_t geometry_hash(const MeshData& mesh) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    hash = hash_bytes(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex), hash);
    return hash_bytes(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), hash);
}

bool same_geometry(const MeshData& a, const MeshData& b) {
    return a.vertices.size() == b.vertices.size() && a.indices.size() == b.indices.size() &&
           (a.vertices.empty() ||
            std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)) == 0) &&
           (a.indices.empty() ||
            std::memcmp(a.indices.data(), b.indices.data(), a.indices.size() * sizeof(std::uint32_t)) == 0);
}

} // namespace

std::uint32_t GeometryIndex::find_or_add(const MeshData& mesh, std::uint32_t id) {
    const std::uint64_t hash = geometry_hash(mesh);
    const auto [first, last] = by_hash_.equal_range(hash);
    for (auto it = first; it != last; ++it) {
        if (same_geometry(*it->second.mesh, mesh)) return it->second.id;
    }
    by_hash_.emplace(hash, Entry{&mesh, id});
    return id;
}

} // namespace engine::assets
