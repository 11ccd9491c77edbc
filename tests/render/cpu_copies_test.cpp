// The CPU copies of meshes once the backend holds them (issue 26, "Memory"): MeshLibrary's release
// frees a mesh's vertices and indices but keeps its counts and bounds, release_uploaded_meshes
// keeps the meshes dynamic batching reads, and a frame planned after the release is the frame
// planned before it. No device.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "engine/geometry/primitives.hpp"
#include "engine/render/batching.hpp"
#include "engine/scene/mesh.hpp"
#include "planner_world.hpp"

namespace engine::render {
namespace {

using geometry::MeshData;
using geometry::MeshHandle;

TEST(CpuCopies, ReleasingAMeshFreesItsVerticesAndKeepsItsCountsAndBounds) {
    geometry::MeshLibrary meshes;
    const MeshHandle sphere = meshes.add(geometry::make_uv_sphere(0.5f, 16, 32));
    const MeshData before = meshes.get(sphere);
    meshes.release_cpu_copy(sphere);
    const MeshData& after = meshes.get(sphere);
    EXPECT_TRUE(after.cpu_copy_released);
    EXPECT_TRUE(after.vertices.empty());
    EXPECT_EQ(after.vertices.capacity(), 0u) << "the memory goes, not only the size";
    EXPECT_EQ(after.indices.capacity(), 0u);
    EXPECT_EQ(after.vertex_count(), before.vertices.size());
    EXPECT_EQ(after.index_count(), before.indices.size());
    EXPECT_EQ(after.bounds_min, before.bounds_min);
    EXPECT_EQ(after.bounds_max, before.bounds_max);
    meshes.release_cpu_copy(sphere); // again: nothing changes
    EXPECT_EQ(meshes.get(sphere).vertex_count(), before.vertices.size());

    // One marked as read after its upload keeps its copy.
    const MeshHandle kept = meshes.add(geometry::make_uv_sphere(0.5f, 16, 32));
    meshes.keep_cpu_copy(kept);
    meshes.release_cpu_copy(kept);
    EXPECT_FALSE(meshes.get(kept).cpu_copy_released);
    EXPECT_EQ(meshes.get(kept).vertices.size(), before.vertices.size());
    EXPECT_THROW(meshes.release_cpu_copy(MeshHandle{7}), std::out_of_range);
}

TEST(CpuCopies, AfterTheUploadOnlyTheMeshesDynamicBatchingMayReadKeepTheirVertices) {
    geometry::MeshLibrary meshes;
    const MeshHandle cube = meshes.add(geometry::make_cube(1.0f)); // 24 vertices
    const MeshHandle sphere = meshes.add(geometry::make_uv_sphere(0.5f, 16, 32));
    MeshData at_the_limit = geometry::make_uv_sphere(0.5f, 16, 32); // cut to the limit
    at_the_limit.vertices.resize(kMaxBatchableMeshVertices);
    at_the_limit.indices.clear();
    const MeshHandle limit = meshes.add(at_the_limit);
    ASSERT_GT(meshes.get(sphere).vertices.size(), kMaxBatchableMeshVertices);
    release_uploaded_meshes(meshes);
    EXPECT_FALSE(meshes.get(cube).cpu_copy_released);
    EXPECT_TRUE(meshes.get(cube).keep_cpu_copy);
    EXPECT_EQ(meshes.get(cube).vertices.size(), 24u);
    EXPECT_FALSE(meshes.get(limit).cpu_copy_released) << "batchable up to the limit, inclusive";
    EXPECT_TRUE(meshes.get(sphere).cpu_copy_released);
    EXPECT_TRUE(meshes.get(sphere).vertices.empty());
}

void expect_same_draws(const FramePlan& a, const FramePlan& b) {
    ASSERT_EQ(a.passes.size(), b.passes.size());
    for (std::size_t p = 0; p < a.passes.size(); ++p) {
        ASSERT_EQ(a.passes[p].draws.size(), b.passes[p].draws.size()) << "pass " << p;
        for (std::size_t d = 0; d < a.passes[p].draws.size(); ++d) {
            const DrawCommand& x = a.passes[p].draws[d];
            const DrawCommand& y = b.passes[p].draws[d];
            EXPECT_EQ(x.mesh, y.mesh);
            EXPECT_EQ(x.instance_count, y.instance_count);
            EXPECT_EQ(x.batched_objects, y.batched_objects);
            EXPECT_EQ(x.break_reason, y.break_reason);
            EXPECT_EQ(x.first_index, y.first_index);
            EXPECT_EQ(x.index_count, y.index_count);
            EXPECT_EQ(x.vertex_offset, y.vertex_offset);
        }
    }
    ASSERT_EQ(a.batched_vertices.size(), b.batched_vertices.size());
    EXPECT_EQ(0, std::memcmp(a.batched_vertices.data(), b.batched_vertices.data(),
                             a.batched_vertices.size() * sizeof(geometry::Vertex)));
    EXPECT_EQ(a.batched_indices, b.batched_indices);
}

// Cubes (batched dynamically with instancing off) and large spheres (never batchable): the plan
// after the spheres' vertices are gone draws and batches the same.
TEST(CpuCopies, AFramePlannedAfterTheReleaseIsTheFramePlannedBefore) {
    PlannerWorld world;
    const MeshHandle sphere = world.meshes.add(geometry::make_uv_sphere(0.5f, 16, 32));
    for (int i = 0; i < 4; ++i) world.add_object(glm::vec3(float(i) - 1.5f, 0.0f, 0.0f));
    for (int i = 0; i < 3; ++i) {
        const ecs::Entity e = world.add_object(glm::vec3(float(i) - 1.0f, 2.0f, 0.0f));
        const MeshData& data = world.meshes.get(sphere);
        world.registry.get<scene::MeshRef>(e) = scene::MeshRef{sphere, {data.bounds_min, data.bounds_max}};
    }
    world.add_light(scene::LightType::Directional, glm::vec3(0.0f, 5.0f, 0.0f));
    const geometry::MeshLibrary uploaded = world.meshes; // as it was before any release
    for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
        world.meshes = uploaded;
        const FramePlan before = world.plan(path, false, {.dynamic_batching = true, .instancing = false});
        ASSERT_FALSE(before.batched_vertices.empty()) << "the cubes are batched";
        release_uploaded_meshes(world.meshes);
        ASSERT_TRUE(world.meshes.get(sphere).cpu_copy_released);
        const FramePlan after = world.plan(path, false, {.dynamic_batching = true, .instancing = false});
        expect_same_draws(before, after);
    }
}

} // namespace
} // namespace engine::render
