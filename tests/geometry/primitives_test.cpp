// Procedural meshes: counter-clockwise front faces (the pipelines cull back faces), unit normals,
// indices in range and bounds that fit.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "engine/geometry/primitives.hpp"

namespace engine::geometry {
namespace {

// `convex`: also check each face points away from the mesh's centre, independently of the normals.
void expect_well_formed(const MeshData& mesh, bool convex = true) {
    ASSERT_FALSE(mesh.vertices.empty());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        for (int k = 0; k < 3; ++k) ASSERT_LT(mesh.indices[i + k], mesh.vertices.size());
        const Vertex& a = mesh.vertices[mesh.indices[i]];
        const Vertex& b = mesh.vertices[mesh.indices[i + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        EXPECT_GT(glm::length(face), 1e-6f) << mesh.name << " triangle " << i / 3 << " is degenerate";
        // Counter-clockwise seen from outside: the winding normal agrees with the vertex normals.
        EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << mesh.name << " triangle " << i / 3;
        if (convex) {
            const glm::vec3 centre = (mesh.bounds_min + mesh.bounds_max) * 0.5f;
            const glm::vec3 centroid = (a.position + b.position + c.position) / 3.0f;
            EXPECT_GT(glm::dot(face, centroid - centre), 0.0f)
                << mesh.name << " triangle " << i / 3 << " faces inwards";
        }
    }
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f) << mesh.name;
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(v.position, mesh.bounds_min - 1e-6f))) << mesh.name;
        EXPECT_TRUE(glm::all(glm::lessThanEqual(v.position, mesh.bounds_max + 1e-6f))) << mesh.name;
    }
}

TEST(Primitives, CubeIsClosedAndOutwardFacing) {
    const MeshData cube = make_cube(2.0f);
    EXPECT_EQ(cube.vertices.size(), 24u);
    EXPECT_EQ(cube.indices.size(), 36u);
    EXPECT_EQ(cube.bounds_min, glm::vec3(-1.0f));
    EXPECT_EQ(cube.bounds_max, glm::vec3(1.0f));
    expect_well_formed(cube);
}

TEST(Primitives, PlaneFacesUp) {
    const MeshData plane = make_plane(4.0f, 3);
    EXPECT_EQ(plane.vertices.size(), 16u);
    EXPECT_EQ(plane.indices.size(), 3u * 3u * 6u);
    EXPECT_EQ(plane.bounds_max, glm::vec3(2.0f, 0.0f, 2.0f));
    expect_well_formed(plane, false);
}

TEST(Primitives, SphereAndIcosphereAreOutwardFacing) {
    expect_well_formed(make_uv_sphere(0.5f, 8, 16));
    const MeshData ico = make_icosphere(1.0f, 1);
    EXPECT_EQ(ico.indices.size(), 80u * 3u); // 20 faces, each split into 4
    expect_well_formed(ico);
}

TEST(Primitives, SpotPyramidIsClosedAndOutwardFacing) {
    const MeshData pyramid = make_spot_pyramid();
    EXPECT_EQ(pyramid.indices.size(), 6u * 3u);
    EXPECT_EQ(pyramid.bounds_min, glm::vec3(-1, -1, -1));
    EXPECT_EQ(pyramid.bounds_max, glm::vec3(1, 1, 0));
    expect_well_formed(pyramid);
}

} // namespace
} // namespace engine::geometry
