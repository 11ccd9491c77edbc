// generate_tangents against geometry whose answer is known: a quad in the XY plane facing +Z with
// glTF-style UVs (u along +X, v down the image, so along -Y) has tangent +X and handedness +1;
// degenerate UVs leave a tangent perpendicular to the normal; the helpers' fallbacks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/geometry/tangents.hpp"

namespace engine::geometry {
namespace {

std::vector<Vertex> quad(bool degenerate_uvs) {
    const glm::vec3 n(0, 0, 1);
    std::vector<Vertex> v = {
        {{0, 0, 0}, n, {0, 1}, {}},
        {{1, 0, 0}, n, {1, 1}, {}},
        {{1, 1, 0}, n, {1, 0}, {}},
        {{0, 1, 0}, n, {0, 0}, {}},
    };
    if (degenerate_uvs) {
        for (Vertex& vertex : v) vertex.uv = glm::vec2(0.5f);
    }
    return v;
}

const std::vector<std::uint32_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

TEST(Tangents, AQuadWithGltfUvsHasTangentAlongUAndHandednessPlusOne) {
    std::vector<Vertex> vertices = quad(false);
    generate_tangents(vertices, kQuadIndices);
    for (const Vertex& v : vertices) {
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);
        EXPECT_NEAR(v.tangent.y, 0.0f, 1e-5f);
        EXPECT_NEAR(v.tangent.z, 0.0f, 1e-5f);
        EXPECT_EQ(v.tangent.w, 1.0f);
        // glTF's bitangent, cross(normal, tangent) * w, points up the quad: against v.
        const glm::vec3 bitangent = glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
        EXPECT_NEAR(bitangent.y, 1.0f, 1e-5f);
    }
}

TEST(Tangents, MirroredUvsFlipTheHandedness) {
    std::vector<Vertex> vertices = quad(false);
    for (Vertex& v : vertices) v.uv.y = 1.0f - v.uv.y; // v now runs up the quad
    generate_tangents(vertices, kQuadIndices);
    for (const Vertex& v : vertices) EXPECT_EQ(v.tangent.w, -1.0f);
}

TEST(Tangents, DegenerateUvsStillGiveAUnitTangentPerpendicularToTheNormal) {
    std::vector<Vertex> vertices = quad(true);
    generate_tangents(vertices, kQuadIndices);
    for (const Vertex& v : vertices) {
        const glm::vec3 t(v.tangent);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-5f);
    }
}

TEST(Tangents, HelpersFallBackOnZeroAndNonFiniteVectors) {
    const glm::vec3 fallback(0, 1, 0);
    EXPECT_EQ(safe_normalize(glm::vec3(0.0f), fallback), fallback);
    EXPECT_EQ(safe_normalize(glm::vec3(std::numeric_limits<float>::infinity(), 0, 0), fallback), fallback);
    EXPECT_NEAR(safe_normalize(glm::vec3(3, 4, 0), fallback).x, 0.6f, 1e-6f);
    for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
        const glm::vec3 p = any_perpendicular(n);
        EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(p, n), 0.0f, 1e-6f);
    }
}

} // namespace
} // namespace engine::geometry
