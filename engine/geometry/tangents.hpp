#pragma once
// Tangent frames for meshes that have UVs but no tangents (the glTF loader's fallback), and the
// small vector helpers they need.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/geometry/mesh_data.hpp"

namespace engine::geometry {

// Per-triangle tangents from the UV gradients, weighted by area and summed per vertex, then made
// orthogonal to the normal (the shape of MikkTSpace without its vertex splitting). w is the
// bitangent's handedness in glTF's convention (v down the image). Triangles with degenerate UVs
// add nothing; a vertex they leave without a tangent gets any perpendicular of its normal.
void generate_tangents(std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices);

// A unit vector perpendicular to the unit vector n.
glm::vec3 any_perpendicular(const glm::vec3& n);
// v / |v|, or `fallback` when v is zero, tiny or not finite.
glm::vec3 safe_normalize(const glm::vec3& v, const glm::vec3& fallback);

} // namespace engine::geometry
