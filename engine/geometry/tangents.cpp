#include "engine/geometry/tangents.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace engine::geometry {

glm::vec3 any_perpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

glm::vec3 safe_normalize(const glm::vec3& v, const glm::vec3& fallback) {
    const float length = glm::length(v);
    return (std::isfinite(length) && length > 1e-20f) ? v / length : fallback;
}

void generate_tangents(std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices) {
    std::vector<glm::vec3> tangents(vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> bitangents(vertices.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
        const Vertex &a = vertices[i0], &b = vertices[i1], &c = vertices[i2];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::fabs(det) < 1e-20f) continue;
        const float area = glm::length(glm::cross(e1, e2));
        const glm::vec3 tangent = safe_normalize((e1 * d2.y - e2 * d1.y) / det, glm::vec3(0.0f)) * area;
        const glm::vec3 bitangent = safe_normalize((e2 * d1.x - e1 * d2.x) / det, glm::vec3(0.0f)) * area;
        for (const std::uint32_t i : {i0, i1, i2}) {
            tangents[i] += tangent;
            bitangents[i] += bitangent;
        }
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        Vertex& v = vertices[i];
        const glm::vec3 n = v.normal;
        glm::vec3 t = tangents[i] - n * glm::dot(n, tangents[i]);
        t = safe_normalize(t, glm::vec3(0.0f));
        if (t == glm::vec3(0.0f)) t = any_perpendicular(n);
        // glTF's v runs down the image while MikkTSpace's runs up, so the bitangent the UVs give
        // points the opposite way to glTF's cross(normal, tangent) * w: the sign flips.
        const float w = glm::dot(glm::cross(n, t), bitangents[i]) < 0.0f ? 1.0f : -1.0f;
        v.tangent = glm::vec4(t, w);
    }
}

} // namespace engine::geometry
