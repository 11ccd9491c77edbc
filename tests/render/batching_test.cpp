#include "engine/render/batching.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "engine/geometry/primitives.hpp"

namespace engine::render {
namespace {

using geometry::MeshData;
using geometry::MeshHandle;
using geometry::Vertex;

constexpr float kTolerance = 1e-5f;

// A hand-built view: renderables, meshes, the items in the order a sort would give them, and the
// output arrays one plan would own.
struct Scene {
    RenderableSoa renderables;
    geometry::MeshLibrary meshes;
    std::vector<std::uint8_t> attributes{3, 3, 3, 3}; // per material
    std::vector<std::uint8_t> lights_affecting;       // empty: deferred
    std::vector<DrawItem> items;

    std::vector<DrawCommand> draws;
    std::vector<ObjectGpu> objects; // the renderables' own objects first, as extraction writes them
    std::vector<std::uint32_t> instances;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;

    std::uint32_t add(MeshHandle mesh, std::uint32_t material, const glm::mat4& world, std::uint32_t light = kNoLight) {
        const auto index = static_cast<std::uint32_t>(renderables.size());
        objects.push_back(make_object_gpu(world, material));
        renderables.world_bounds.push_back({});
        renderables.mesh.push_back(mesh.id);
        renderables.material.push_back(material);
        renderables.mirrored.push_back(glm::determinant(glm::mat3(world)) < 0.0f ? 1 : 0);
        items.push_back({0, index, light});
        return index;
    }

    void forward(std::uint8_t lights_per_object) { lights_affecting.assign(renderables.size(), lights_per_object); }

    // The object an instance of a draw reads.
    const ObjectGpu& object_of(const DrawCommand& draw, std::uint32_t instance = 0) const {
        return objects[instances[draw.first_instance + instance]];
    }

    // Back to the state before build(): only the renderables' objects.
    void clear_output() {
        draws.clear();
        instances.clear();
        objects.resize(renderables.size());
        vertices.clear();
        indices.clear();
    }

    void build(bool dynamic_batching, bool instancing) {
        BatchOutput out{draws, objects, instances, vertices, indices};
        build_draws(items, {renderables, meshes, attributes, lights_affecting}, {dynamic_batching, instancing}, out);
    }
};

glm::mat4 placed(int i, float scale = 1.0f) {
    const glm::vec3 position(static_cast<float>(i % 11) * 2.0f, 0.5f * static_cast<float>(i % 3),
                             static_cast<float>(i / 11) * 2.0f);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
    m = glm::rotate(m, 0.3f * static_cast<float>(i), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
    return glm::scale(m, glm::vec3(scale, scale * 1.5f, scale * 0.75f));
}

// A UV sphere with (rings + 1) * (segments + 1) vertices: any vertex count the tests need.
MeshData sphere(int rings, int segments) { return geometry::make_uv_sphere(0.5f, rings, segments); }

void expect_vec_near(const glm::vec3& a, const glm::vec3& b, float tolerance = kTolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// Every triangle corner of the frame in world space (position, unit normal), in draw order: what
// the GPU would rasterise, whether the geometry was batched on the CPU or transformed per object.
struct Corner {
    glm::vec3 position;
    glm::vec3 normal;
};

std::vector<Corner> world_triangles(const Scene& s) {
    std::vector<Corner> corners;
    for (const DrawCommand& draw : s.draws) {
        for (std::uint32_t instance = 0; instance < draw.instance_count; ++instance) {
            const ObjectGpu& object = s.object_of(draw, instance);
            const glm::mat3 normals = normal_matrix(object);
            const glm::mat4 model = model_matrix(object);
            const auto emit = [&](const Vertex& v) {
                corners.push_back({glm::vec3(model * glm::vec4(v.position, 1.0f)), glm::normalize(normals * v.normal)});
            };
            if (draw.mesh == kDynamicBatch) {
                for (std::uint32_t i = 0; i < draw.index_count; ++i) {
                    emit(s.vertices[draw.vertex_offset + s.indices[draw.first_index + i]]);
                }
            } else {
                const MeshData& mesh = s.meshes.all()[draw.mesh];
                for (const std::uint32_t i : mesh.indices) emit(mesh.vertices[i]);
            }
        }
    }
    return corners;
}

std::uint32_t covered_objects(const Scene& s) {
    std::uint32_t n = 0;
    for (const DrawCommand& draw : s.draws) n += draw.batched_objects;
    return n;
}

Scene cubes(int count, std::uint32_t material = 0) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    for (int i = 0; i < count; ++i) s.add(cube, material, placed(i));
    return s;
}

TEST(Batching, DeferredCubesBatchDynamicallyWithTheUnbatchedGeometry) {
    Scene batched = cubes(66);
    batched.build(/*dynamic_batching=*/true, /*instancing=*/false);
    Scene unbatched = cubes(66);
    unbatched.build(false, false);

    ASSERT_EQ(unbatched.draws.size(), 66u);
    ASSERT_EQ(batched.draws.size(), 1u); // 66 * 24 vertices fit one batch
    const DrawCommand& draw = batched.draws[0];
    EXPECT_EQ(draw.mesh, kDynamicBatch);
    EXPECT_EQ(draw.break_reason, BreakReason::FirstInPass);
    EXPECT_EQ(draw.batched_objects, 66u);
    EXPECT_EQ(draw.instance_count, 1u);
    EXPECT_EQ(draw.index_count, 66u * 36u);
    EXPECT_EQ(batched.vertices.size(), 66u * 24u);
    // One new object for the batch (identity, the material); the renderables' own stay as they were.
    ASSERT_EQ(batched.objects.size(), 66u + 1u);
    ASSERT_EQ(batched.instances.size(), 1u);
    EXPECT_EQ(batched.instances[0], 66u);
    EXPECT_EQ(model_matrix(batched.object_of(draw)), glm::mat4(1.0f));
    EXPECT_EQ(batched.object_of(draw).material, 0u);
    EXPECT_EQ(model_matrix(batched.objects[40]), placed(40));
    EXPECT_EQ(covered_objects(batched), 66u);

    // One vertex by hand: cube 40's vertex 5, by the object's model and normal matrix.
    const MeshData& cube = batched.meshes.all()[0];
    const glm::mat4 model = placed(40);
    const Vertex& v = batched.vertices[40 * 24 + 5];
    expect_vec_near(v.position, glm::vec3(model * glm::vec4(cube.vertices[5].position, 1.0f)));
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
    expect_vec_near(v.normal, glm::normalize(normal_matrix * cube.vertices[5].normal));
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, kTolerance);
    EXPECT_EQ(v.uv, cube.vertices[5].uv);

    const auto a = world_triangles(batched);
    const auto b = world_triangles(unbatched);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        expect_vec_near(a[i].position, b[i].position);
        expect_vec_near(a[i].normal, b[i].normal);
    }
}

TEST(Batching, ForwardObjectsLitByTwoLightsAreNotDynamicallyBatched) {
    Scene s = cubes(66);
    s.forward(2);
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 66u);
    EXPECT_EQ(s.draws[0].break_reason, BreakReason::FirstInPass);
    for (std::size_t i = 1; i < s.draws.size(); ++i) {
        EXPECT_EQ(s.draws[i].break_reason, BreakReason::MultipleLights) << i;
        EXPECT_EQ(s.draws[i].mesh, 0u);
    }
    EXPECT_TRUE(s.vertices.empty());

    // One light each: the forward path batches like deferred.
    Scene one = cubes(66);
    one.forward(1);
    one.build(true, false);
    EXPECT_EQ(one.draws.size(), 1u);
    EXPECT_EQ(one.draws[0].batched_objects, 66u);
}

TEST(Batching, InstancingDrawsTheCubesOnceEvenWithSeveralLights) {
    for (const bool forward : {false, true}) {
        Scene s = cubes(66);
        if (forward) s.forward(2);
        s.build(true, true);
        ASSERT_EQ(s.draws.size(), 1u);
        const DrawCommand& draw = s.draws[0];
        EXPECT_EQ(draw.mesh, 0u);
        EXPECT_EQ(draw.instance_count, 66u);
        EXPECT_EQ(draw.batched_objects, 66u);
        EXPECT_EQ(draw.first_instance, 0u);
        EXPECT_EQ(s.objects.size(), 66u) << "instances refer to the renderables' objects, no copies";
        ASSERT_EQ(s.instances.size(), 66u);
        for (std::uint32_t i = 0; i < 66; ++i) {
            EXPECT_EQ(s.instances[i], i);
            EXPECT_EQ(model_matrix(s.object_of(draw, i)), placed(static_cast<int>(i)));
        }
        EXPECT_TRUE(s.vertices.empty()) << "instancing takes precedence over dynamic batching";
    }
}

TEST(Batching, SpheresAreInstancedButNeverDynamicallyBatched) {
    for (const bool instancing : {false, true}) {
        Scene s;
        const MeshHandle ball = s.meshes.add(sphere(16, 32));
        ASSERT_EQ(s.meshes.get(ball).vertices.size(), 561u);
        for (int i = 0; i < 10; ++i) s.add(ball, 0, placed(i));
        s.build(true, instancing);
        if (instancing) {
            ASSERT_EQ(s.draws.size(), 1u);
            EXPECT_EQ(s.draws[0].instance_count, 10u);
        } else {
            ASSERT_EQ(s.draws.size(), 10u);
            for (std::size_t i = 1; i < 10; ++i) EXPECT_EQ(s.draws[i].break_reason, BreakReason::TooManyVertices);
        }
        EXPECT_TRUE(s.vertices.empty());
    }
}

// Draws for `count` copies of a sphere with the given vertex count, shader reading `attributes`.
std::size_t draws_for(int rings, int segments, std::uint8_t attributes, std::size_t expected_vertices) {
    Scene s;
    const MeshHandle mesh = s.meshes.add(sphere(rings, segments));
    EXPECT_EQ(s.meshes.get(mesh).vertices.size(), expected_vertices);
    s.attributes = {attributes};
    for (int i = 0; i < 4; ++i) s.add(mesh, 0, placed(i));
    s.build(true, false);
    if (s.draws.size() > 1) {
        EXPECT_EQ(s.draws[1].break_reason, BreakReason::TooManyVertices);
    }
    return s.draws.size();
}

TEST(Batching, VertexAndAttributeLimitsFollowUnity) {
    EXPECT_EQ(draws_for(15, 14, 4, 240), 4u) << "240 vertices x 4 attributes = 960 > 900";
    EXPECT_EQ(draws_for(15, 14, 3, 240), 1u) << "240 x 3 = 720";
    EXPECT_EQ(draws_for(12, 22, 3, 299), 1u) << "299 x 3 = 897";
    EXPECT_EQ(draws_for(14, 19, 3, 300), 4u) << "300 x 3 = 900 is not below 900";
    EXPECT_EQ(draws_for(14, 19, 2, 300), 1u) << "300 vertices is the inclusive vertex limit";
    EXPECT_EQ(draws_for(6, 42, 2, 301), 4u) << "over 300 vertices, whatever the attributes";

    // A material the table does not describe counts as reading every attribute (4).
    Scene s;
    const MeshHandle mesh = s.meshes.add(sphere(15, 14));
    s.attributes.clear();
    for (int i = 0; i < 3; ++i) s.add(mesh, 0, placed(i));
    s.build(true, false);
    EXPECT_EQ(s.draws.size(), 3u);
}

TEST(Batching, MirroredScaleBreaksAndMirroredBatchesKeepOutwardWinding) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    for (int i = 0; i < 3; ++i) s.add(cube, 0, placed(i));
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
    for (int i = 3; i < 6; ++i) s.add(cube, 0, placed(i) * mirror);
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::MirroredScale);
    EXPECT_EQ(s.draws[0].batched_objects, 3u);
    EXPECT_EQ(s.draws[1].batched_objects, 3u);

    // Both batches draw with the standard winding: every triangle's counter-clockwise face normal
    // agrees with its (outward) vertex normals, and the mirrored tangents flipped handedness.
    for (const DrawCommand& draw : s.draws) {
        ASSERT_EQ(draw.mesh, kDynamicBatch);
        EXPECT_EQ(glm::determinant(model_matrix(s.object_of(draw))), 1.0f);
        for (std::uint32_t t = 0; t < draw.index_count; t += 3) {
            const Vertex& a = s.vertices[draw.vertex_offset + s.indices[draw.first_index + t]];
            const Vertex& b = s.vertices[draw.vertex_offset + s.indices[draw.first_index + t + 1]];
            const Vertex& c = s.vertices[draw.vertex_offset + s.indices[draw.first_index + t + 2]];
            const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
            ASSERT_GT(glm::dot(face, a.normal), 0.0f) << "triangle " << t / 3;
        }
    }
    const Vertex& plain = s.vertices[s.draws[0].vertex_offset];
    const Vertex& flipped = s.vertices[s.draws[1].vertex_offset];
    EXPECT_EQ(flipped.tangent.w, -plain.tangent.w);
}

TEST(Batching, DifferentMaterialsBreak) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    for (int i = 0; i < 4; ++i) s.add(cube, i < 2 ? 0 : 1, placed(i));
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::DifferentMaterial);
    EXPECT_EQ(s.draws[0].material, 0u);
    EXPECT_EQ(s.draws[1].material, 1u);
    EXPECT_EQ(s.object_of(s.draws[1]).material, 1u);

    // Instanced too.
    s.clear_output();
    s.build(true, true);
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::DifferentMaterial);
    EXPECT_EQ(s.draws[1].instance_count, 2u);
}

TEST(Batching, DifferentLightsBreak) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    for (int i = 0; i < 4; ++i) s.add(cube, 0, placed(i), i < 2 ? 0u : 1u);
    s.forward(1);
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::DifferentLight);
    EXPECT_EQ(s.draws[0].light, 0u);
    EXPECT_EQ(s.draws[1].light, 1u);
    EXPECT_EQ(s.draws[1].mesh, kDynamicBatch);
}

TEST(Batching, TheOpenDrawItselfMustQualifyToStartABatch) {
    Scene s;
    const MeshHandle ball = s.meshes.add(sphere(16, 32));
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    s.add(ball, 0, placed(0)); // too big to start a batch
    s.add(cube, 0, placed(1));
    s.add(cube, 0, placed(2)); // lit by two lights
    s.add(cube, 0, placed(3));
    s.add(cube, 0, placed(4));
    s.forward(1);
    s.lights_affecting[2] = 2;
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 4u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::TooManyVertices);
    EXPECT_EQ(s.draws[2].break_reason, BreakReason::MultipleLights);
    EXPECT_EQ(s.draws[3].break_reason, BreakReason::MultipleLights) << "its neighbour before it has two lights";
    EXPECT_EQ(s.draws[3].batched_objects, 2u);
    EXPECT_EQ(s.draws[3].mesh, kDynamicBatch);
}

TEST(Batching, NoItemsAppendNothing) {
    Scene s = cubes(3);
    s.items.clear();
    s.build(true, true);
    EXPECT_TRUE(s.draws.empty());
    EXPECT_TRUE(s.instances.empty());
    EXPECT_EQ(s.objects.size(), 3u);
}

TEST(Batching, BatchIsFullAt32768Vertices) {
    Scene s = cubes(3000); // 24 vertices each: 1365 cubes (32760 vertices) per batch
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 3u);
    EXPECT_EQ(s.draws[0].batched_objects, 1365u);
    EXPECT_EQ(s.draws[1].batched_objects, 1365u);
    EXPECT_EQ(s.draws[2].batched_objects, 270u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::BatchFull);
    EXPECT_EQ(s.draws[2].break_reason, BreakReason::BatchFull);
    EXPECT_EQ(s.draws[1].vertex_offset, 1365u * 24u);

    // The limit is inclusive: 128 meshes of 256 vertices fill one batch exactly, the 129th starts one.
    Scene exact;
    const MeshHandle mesh = exact.meshes.add(sphere(15, 15));
    ASSERT_EQ(exact.meshes.get(mesh).vertices.size(), 256u);
    for (int i = 0; i < 129; ++i) exact.add(mesh, 0, placed(i));
    exact.build(true, false);
    ASSERT_EQ(exact.draws.size(), 2u);
    EXPECT_EQ(exact.draws[0].batched_objects, 128u);
    EXPECT_EQ(exact.draws[1].break_reason, BreakReason::BatchFull);
    EXPECT_EQ(exact.draws[1].mesh, mesh.id) << "the lone 129th stays an ordinary draw";
    EXPECT_EQ(exact.vertices.size(), kMaxBatchVertices);
}

TEST(Batching, BothSwitchesOffGiveOneDrawPerItem) {
    Scene s = cubes(10);
    s.build(false, false);
    ASSERT_EQ(s.draws.size(), 10u);
    ASSERT_EQ(s.instances.size(), 10u);
    EXPECT_EQ(s.objects.size(), 10u);
    EXPECT_EQ(s.draws[0].break_reason, BreakReason::FirstInPass);
    for (std::uint32_t i = 1; i < 10; ++i) {
        EXPECT_EQ(s.draws[i].break_reason, BreakReason::BatchingDisabled);
        EXPECT_EQ(s.draws[i].first_instance, i);
        EXPECT_EQ(s.instances[i], i);
        EXPECT_EQ(s.draws[i].mesh, 0u);
    }
    EXPECT_TRUE(s.vertices.empty());
}

TEST(Batching, ALoneItemStaysAnOrdinaryDraw) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    s.add(cube, 0, placed(0));
    s.add(cube, 0, placed(1));
    s.add(cube, 1, placed(2)); // nothing joins it
    s.build(true, false);
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[0].mesh, kDynamicBatch);
    EXPECT_EQ(s.draws[1].mesh, cube.id);
    EXPECT_EQ(s.draws[1].batched_objects, 1u);
    EXPECT_EQ(model_matrix(s.object_of(s.draws[1])), placed(2));
    EXPECT_EQ(s.vertices.size(), 48u) << "only the two batched cubes were transformed";
}

TEST(Batching, DifferentMeshesBatchDynamicallyButNeedTheSameMeshToInstance) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    const MeshHandle plane = s.meshes.add(geometry::make_plane(1.0f, 2));
    s.add(cube, 0, placed(0));
    s.add(plane, 0, placed(1));
    s.add(cube, 0, placed(2));
    s.build(true, true); // no two neighbours share a mesh: dynamic batching merges all three
    ASSERT_EQ(s.draws.size(), 1u);
    EXPECT_EQ(s.draws[0].batched_objects, 3u);
    EXPECT_EQ(s.draws[0].index_count, 36u + 24u + 36u);

    s.clear_output();
    s.build(false, true); // instancing only
    ASSERT_EQ(s.draws.size(), 3u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::DifferentMesh);
    EXPECT_EQ(s.draws[2].break_reason, BreakReason::DifferentMesh);
}

TEST(Batching, InstancingTakesPrecedenceOverDynamicBatching) {
    Scene s;
    const MeshHandle cube = s.meshes.add(geometry::make_cube());
    const MeshHandle plane = s.meshes.add(geometry::make_plane(1.0f, 1));
    const MeshHandle other = s.meshes.add(geometry::make_plane(1.0f, 2));
    s.add(plane, 0, placed(0));
    for (int i = 1; i <= 3; ++i) s.add(cube, 0, placed(i));
    s.add(plane, 0, placed(4));
    s.add(other, 0, placed(5));
    s.build(true, true);
    ASSERT_EQ(s.draws.size(), 3u);
    EXPECT_EQ(s.draws[0].mesh, plane.id); // alone before the run: an ordinary draw
    EXPECT_EQ(s.draws[1].mesh, cube.id);
    EXPECT_EQ(s.draws[1].instance_count, 3u);
    EXPECT_EQ(s.draws[1].break_reason, BreakReason::DifferentMesh);
    EXPECT_EQ(s.draws[2].mesh, kDynamicBatch); // the two lone planes after it batch
    EXPECT_EQ(s.draws[2].break_reason, BreakReason::DifferentMesh);
    EXPECT_EQ(s.draws[2].batched_objects, 2u);
    EXPECT_EQ(covered_objects(s), 6u);
}

// Over a shuffled mix of everything: instances follow the draws contiguously, each names the
// renderable's own object or its batch's new one, every item is covered once, and every index stays
// inside its batch.
TEST(Batching, InstancesAreContiguousAndIndicesInRange) {
    std::mt19937 rng(21);
    for (const bool dynamic : {false, true}) {
        for (const bool instancing : {false, true}) {
            Scene s;
            const MeshHandle meshes[] = {s.meshes.add(geometry::make_cube()),
                                         s.meshes.add(geometry::make_plane(1.0f, 3)), s.meshes.add(sphere(16, 32))};
            const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f));
            for (int i = 0; i < 2000; ++i) {
                const glm::mat4 world = rng() % 7 == 0 ? placed(i) * mirror : placed(i);
                // Runs of repeated state, as a sort gives them.
                const std::uint32_t group = static_cast<std::uint32_t>(i / 5);
                s.add(meshes[group % 3], group % 4, world, (rng() % 9 == 0) ? 1u : kNoLight);
            }
            s.forward(1);
            s.lights_affecting[17] = 3;
            // Earlier passes' output stays put: this run appends after it.
            s.instances.resize(5);
            s.objects.resize(2000 + 3);
            s.vertices.resize(7);
            s.indices.resize(9);
            s.draws.resize(2);
            s.build(dynamic, instancing);

            EXPECT_EQ(s.draws[2].break_reason, BreakReason::FirstInPass);
            std::uint32_t next_instance = 5;
            std::uint32_t next_batch_object = 2003;
            std::uint32_t covered = 0;
            for (std::size_t d = 2; d < s.draws.size(); ++d) {
                const DrawCommand& draw = s.draws[d];
                ASSERT_EQ(draw.first_instance, next_instance) << d;
                next_instance += draw.instance_count;
                covered += draw.batched_objects;
                ASSERT_EQ(s.object_of(draw).material, draw.material);
                if (draw.mesh == kDynamicBatch) {
                    ASSERT_EQ(draw.instance_count, 1u);
                    ASSERT_EQ(s.instances[draw.first_instance], next_batch_object++) << "a new object per batch";
                    ASSERT_EQ(model_matrix(s.object_of(draw)), glm::mat4(1.0f));
                    ASSERT_GE(draw.batched_objects, 2u);
                    ASSERT_GE(draw.vertex_offset, 7u);
                    ASSERT_GE(draw.first_index, 9u);
                    ASSERT_LE(draw.first_index + draw.index_count, s.indices.size());
                    for (std::uint32_t i = 0; i < draw.index_count; ++i) {
                        const std::uint32_t v = draw.vertex_offset + s.indices[draw.first_index + i];
                        ASSERT_LT(v, s.vertices.size());
                    }
                } else {
                    ASSERT_EQ(draw.batched_objects, draw.instance_count);
                    ASSERT_LT(draw.mesh, s.meshes.size());
                    for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                        ASSERT_LT(s.instances[draw.first_instance + i], 2000u) << "a renderable's own object";
                    }
                }
            }
            EXPECT_EQ(next_instance, s.instances.size());
            EXPECT_EQ(next_batch_object, s.objects.size());
            EXPECT_EQ(covered, 2000u);
        }
    }
}

TEST(Batching, ObjectsCarryTheModelAndNormalsFollowTheInverseTranspose) {
    const glm::mat4 model = placed(7, 2.5f);
    const ObjectGpu object = make_object_gpu(model, 3);
    EXPECT_EQ(model_matrix(object), model);
    EXPECT_EQ(object.material, 3u);
    EXPECT_EQ(object.probe[0], kNoObjectProbe);
    EXPECT_EQ(object.probe[1], kNoObjectProbe);
    EXPECT_EQ(object.probe_weight, 1.0f);

    // The shader's cofactor normal matrix points normals where the inverse-transpose does, also
    // when mirrored (the normals stay outside the flipped surface).
    const glm::mat4 non_uniform = glm::scale(model, glm::vec3(3.0f, 0.5f, 1.0f));
    const glm::mat4 mirrored = glm::scale(model, glm::vec3(-1.0f, 1.0f, 1.0f));
    for (const glm::mat4& m : {model, non_uniform, mirrored}) {
        const glm::mat3 expected = glm::transpose(glm::inverse(glm::mat3(m)));
        const glm::mat3 actual = normal_matrix(make_object_gpu(m, 0));
        for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::normalize(glm::vec3(1, 2, 3))}) {
            expect_vec_near(glm::normalize(actual * n), glm::normalize(expected * n));
        }
    }

    // Flattened to nothing on one axis: finite, and it still points the flat side's normal up.
    const glm::mat3 flat = normal_matrix(make_object_gpu(glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.0f, 2.0f)), 0));
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) EXPECT_TRUE(std::isfinite(flat[c][r]));
    }
    EXPECT_GT(flat[1].y, 0.0f);
}

} // namespace
} // namespace engine::render

namespace engine::render {
namespace {

// The opaque key holds mesh ids of 14 bits and material ids of 13 whole: batching reads them from
// the keys only when every id of the frame fits.
TEST(Batching, IdsFitTheOpaqueKeyUpTo14And13Bits) {
    EXPECT_TRUE(ids_fit_opaque_key(0, 0));
    EXPECT_TRUE(ids_fit_opaque_key(16384, 8192));
    EXPECT_FALSE(ids_fit_opaque_key(16385, 1));
    EXPECT_FALSE(ids_fit_opaque_key(1, 8193));
    static_assert(ids_fit_opaque_key(1u << 14, 1u << 13) && !ids_fit_opaque_key(1u << 16, 1));
}

// Batching that reads the ids from the keys (and finds instanced runs by comparing key bits) must
// give exactly the draws of batching that looks every id up, including where lights past the
// key's 254 share its saturated light slot, mirrored objects and transparent items sit between
// opaque runs.
TEST(Batching, IdsFromTheKeysGiveTheSameDrawsAsLookups) {
    std::mt19937 rng(5);
    Scene s;
    const MeshHandle meshes[] = {s.meshes.add(geometry::make_cube()), s.meshes.add(sphere(8, 8))};
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f));
    for (int i = 0; i < 3000; ++i) {
        const std::uint32_t group = static_cast<std::uint32_t>(i / 7);
        const glm::mat4 world = rng() % 11 == 0 ? placed(i) * mirror : placed(i);
        const std::uint32_t light = group % 3 == 0 ? kNoLight : 250u + static_cast<std::uint32_t>(rng() % 8);
        const std::uint32_t index = s.add(meshes[group % 2], group % 4, world, light);
        SortKeyFields f;
        f.pass = PassId::ForwardAdd;
        f.queue = group % 5 == 4 ? RenderQueue::Transparent : RenderQueue::Opaque;
        f.pipeline = light == kNoLight ? 0 : 1;
        f.mirrored = s.renderables.mirrored[index] != 0;
        f.light = light;
        f.material = s.renderables.material[index];
        f.mesh = s.renderables.mesh[index];
        f.view_depth = static_cast<float>(rng() % 100);
        s.items.back().key = make_sort_key(f);
    }
    std::stable_sort(s.items.begin(), s.items.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.key < b.key; });
    for (const bool dynamic : {false, true}) {
        for (const bool instancing : {false, true}) {
            SCOPED_TRACE(testing::Message() << "dynamic " << dynamic << " instancing " << instancing);
            std::vector<DrawCommand> draws[2];
            std::vector<std::uint32_t> instances[2];
            for (const bool keys_hold_ids : {false, true}) {
                s.clear_output();
                BatchOutput out{s.draws, s.objects, s.instances, s.vertices, s.indices};
                build_draws(s.items, {s.renderables, s.meshes, s.attributes, s.lights_affecting, {}, keys_hold_ids},
                            {dynamic, instancing}, out);
                draws[keys_hold_ids] = s.draws;
                instances[keys_hold_ids] = s.instances;
            }
            ASSERT_EQ(draws[0].size(), draws[1].size());
            for (std::size_t d = 0; d < draws[0].size(); ++d) {
                SCOPED_TRACE(d);
                EXPECT_EQ(draws[0][d].mesh, draws[1][d].mesh);
                EXPECT_EQ(draws[0][d].material, draws[1][d].material);
                EXPECT_EQ(draws[0][d].light, draws[1][d].light);
                EXPECT_EQ(draws[0][d].mirrored, draws[1][d].mirrored);
                EXPECT_EQ(draws[0][d].first_instance, draws[1][d].first_instance);
                EXPECT_EQ(draws[0][d].instance_count, draws[1][d].instance_count);
                EXPECT_EQ(draws[0][d].batched_objects, draws[1][d].batched_objects);
                EXPECT_EQ(draws[0][d].break_reason, draws[1][d].break_reason);
            }
            EXPECT_EQ(instances[0], instances[1]);
        }
    }
}

} // namespace
} // namespace engine::render
