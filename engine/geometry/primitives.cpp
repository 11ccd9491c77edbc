#include "engine/geometry/primitives.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>

namespace engine::geometry {
namespace {

// A tangent along +U for flat, axis-aligned faces and for the sphere's longitude lines.
glm::vec4 tangent_from_normal(const glm::vec3& n) {
    const glm::vec3 up = std::abs(n.y) < 0.999f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::vec4(glm::normalize(glm::cross(up, n)), 1.0f);
}

} // namespace

MeshData make_cube(float size) {
    MeshData mesh;
    mesh.name = "cube";
    const float h = size * 0.5f;
    // Each face: normal, then the two in-plane axes (u, v) chosen so that (u x v) == normal (CCW front).
    struct Face {
        glm::vec3 n, u, v;
    };
    const std::array<Face, 6> faces = {{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        const std::array<glm::vec2, 4> corners = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
        for (const glm::vec2& c : corners) {
            Vertex vtx{};
            vtx.position = (f.n + f.u * c.x + f.v * c.y) * h;
            vtx.normal = f.n;
            vtx.uv = glm::vec2(c.x * 0.5f + 0.5f, 0.5f - c.y * 0.5f);
            vtx.tangent = glm::vec4(f.u, 1.0f);
            mesh.vertices.push_back(vtx);
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    }
    compute_bounds(mesh);
    return mesh;
}

MeshData make_plane(float size, int subdivisions) {
    MeshData mesh;
    mesh.name = "plane";
    const int n = subdivisions < 1 ? 1 : subdivisions;
    const float h = size * 0.5f;
    for (int z = 0; z <= n; ++z) {
        for (int x = 0; x <= n; ++x) {
            const float fx = static_cast<float>(x) / static_cast<float>(n);
            const float fz = static_cast<float>(z) / static_cast<float>(n);
            Vertex vtx{};
            vtx.position = glm::vec3(-h + fx * size, 0.0f, -h + fz * size);
            vtx.normal = glm::vec3(0, 1, 0);
            vtx.uv = glm::vec2(fx, fz);
            vtx.tangent = glm::vec4(1, 0, 0, 1);
            mesh.vertices.push_back(vtx);
        }
    }
    const auto row = static_cast<std::uint32_t>(n + 1);
    for (int z = 0; z < n; ++z) {
        for (int x = 0; x < n; ++x) {
            const std::uint32_t i0 = static_cast<std::uint32_t>(z) * row + static_cast<std::uint32_t>(x);
            const std::uint32_t i1 = i0 + 1, i2 = i0 + row, i3 = i2 + 1;
            // +Y facing with counter-clockwise winding seen from above.
            for (std::uint32_t i : {i0, i2, i1, i1, i2, i3}) mesh.indices.push_back(i);
        }
    }
    compute_bounds(mesh);
    return mesh;
}

MeshData make_uv_sphere(float radius, int rings, int segments) {
    MeshData mesh;
    mesh.name = "sphere";
    const float pi = std::numbers::pi_v<float>;
    for (int r = 0; r <= rings; ++r) {
        const float v = static_cast<float>(r) / static_cast<float>(rings);
        const float theta = v * pi;
        for (int s = 0; s <= segments; ++s) {
            const float u = static_cast<float>(s) / static_cast<float>(segments);
            const float phi = u * 2.0f * pi;
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            Vertex vtx{};
            vtx.position = n * radius;
            vtx.normal = n;
            vtx.uv = glm::vec2(u, v);
            vtx.tangent = glm::vec4(-std::sin(phi), 0.0f, -std::cos(phi), 1.0f);
            mesh.vertices.push_back(vtx);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t i0 = static_cast<std::uint32_t>(r) * row + static_cast<std::uint32_t>(s);
            const std::uint32_t i1 = i0 + 1, i2 = i0 + row, i3 = i2 + 1;
            // The first and last rings touch a pole: one of the quad's two triangles is degenerate there.
            if (r != 0) {
                for (std::uint32_t i : {i0, i2, i1}) mesh.indices.push_back(i);
            }
            if (r != rings - 1) {
                for (std::uint32_t i : {i1, i2, i3}) mesh.indices.push_back(i);
            }
        }
    }
    compute_bounds(mesh);
    return mesh;
}

MeshData make_icosphere(float radius, int subdivisions) {
    // Starts from an icosahedron and splits each triangle into four. Light volumes are drawn with
    // the vertices on the sphere, so the volume is inscribed; the caller scales it by
    // 1 / cos(pi / 5) or so to make it contain the sphere (see the light volume builder).
    const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
    std::vector<glm::vec3> points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                     {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (glm::vec3& p : points) p = glm::normalize(p);
    std::vector<std::uint32_t> tris = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                       4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                       6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const std::pair<std::uint32_t, std::uint32_t> key{std::min(a, b), std::max(a, b)};
            auto [it, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(points.size()));
            if (inserted) points.push_back(glm::normalize(points[a] + points[b]));
            return it->second;
        };
        std::vector<std::uint32_t> next;
        next.reserve(tris.size() * 4);
        for (std::size_t i = 0; i < tris.size(); i += 3) {
            const std::uint32_t a = tris[i], b = tris[i + 1], c = tris[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            for (std::uint32_t idx : {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca}) next.push_back(idx);
        }
        tris = std::move(next);
    }
    MeshData mesh;
    mesh.name = "icosphere";
    for (const glm::vec3& p : points) {
        Vertex vtx{};
        vtx.position = p * radius;
        vtx.normal = p;
        vtx.tangent = tangent_from_normal(p);
        mesh.vertices.push_back(vtx);
    }
    mesh.indices = std::move(tris);
    compute_bounds(mesh);
    return mesh;
}

MeshData make_spot_pyramid() {
    MeshData mesh;
    mesh.name = "spot pyramid";
    const glm::vec3 apex(0.0f);
    const std::array<glm::vec3, 4> base = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}}};
    // Flat-shaded faces (normals matter only for the primitive tests: volumes use positions).
    auto add_triangle = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (const glm::vec3& p : {a, b, c}) {
            Vertex vtx{};
            vtx.position = p;
            vtx.normal = n;
            vtx.tangent = tangent_from_normal(n);
            mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
            mesh.vertices.push_back(vtx);
        }
    };
    for (int i = 0; i < 4; ++i) add_triangle(apex, base[i], base[(i + 1) % 4]);
    add_triangle(base[0], base[2], base[1]); // the base faces -Z, away from the apex
    add_triangle(base[0], base[3], base[2]);
    compute_bounds(mesh);
    return mesh;
}

} // namespace engine::geometry
