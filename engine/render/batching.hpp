#pragma once
// Batching: a sorted run of one pass's draw items -> DrawCommands, merging neighbours the way Unity's
// dynamic batching does, plus GPU instancing (which Unity's built-in path has per material).
//
// Neighbouring items merge when they share the material, the light and the winding, and then:
//  - instancing (preferred, as Unity gives GPU instancing precedence): a run of two or more items
//    with the same mesh becomes one draw of that mesh, one instance per item;
//  - dynamic batching: small meshes (<= 300 vertices and vertices * attributes < 900), lit by at
//    most one per-pixel light in the forward path, are transformed to world space on the CPU into
//    one kDynamicBatch draw of at most 32768 vertices. The decision is lazy: an item that nothing
//    joins stays an ordinary draw of its own mesh, so a "batch of one" never pays the transform.
// Every draw that did not merge with the one before records why (BreakReason), in this priority:
// FirstInPass, BatchingDisabled, DifferentMaterial, DifferentLight, MirroredScale, MultipleLights,
// TooManyVertices, BatchFull, DifferentMesh.
//
// Instances are appended in draw order: draw.first_instance is the draw's first entry in
// out.instances, draw.instance_count how many; each entry is an index into out.objects, which
// starts with the renderables' own objects (extract_scene: object i = renderable i), so an instance
// is the renderable's index. A dynamic batch has exactly one instance, a new object appended for it
// (identity model, the material), and its geometry in batched_vertices /
// batched_indices: indices relative to draw.vertex_offset, always counter-clockwise in world space
// (a mirrored object's triangles are re-wound and its tangent handedness flipped, since the identity
// object no longer says it was mirrored), so a batch draws with the standard winding.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/geometry/mesh_data.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/render/reflection_probes.hpp"
#include "engine/render/render_data.hpp"
#include "engine/render/sort_key.hpp"

namespace engine::render {

// Unity's dynamic batching limits.
inline constexpr std::uint32_t kMaxBatchableMeshVertices = 300;     // per mesh, inclusive
inline constexpr std::uint32_t kMaxBatchableVertexAttributes = 900; // vertices * attributes, exclusive
inline constexpr std::uint32_t kMaxBatchVertices = 32768;           // per batch, inclusive
// Assumed for a material that attributes_per_vertex does not describe: every attribute of
// geometry::Vertex, the most conservative count.
inline constexpr std::uint8_t kAllVertexAttributes = 4;

struct BatchingSettings {
    bool dynamic_batching = true;
    bool instancing = true;
};

struct BatchingInputs {
    const RenderableSoa& renderables;
    const geometry::MeshLibrary& meshes;
    // Per material id: the vertex attributes its shader reads (3 = position, normal, uv; 4 with a
    // normal map's tangent). Materials past its end count as kAllVertexAttributes.
    std::span<const std::uint8_t> attributes_per_vertex;
    // Per renderable: how many per-pixel lights light it (forward path). Empty = deferred, where no
    // light limit applies.
    std::span<const std::uint8_t> lights_affecting;
    // Per renderable: the reflection probes it samples (forward, and the G-buffer under "no
    // support"). Empty = none sampled. Objects of one draw must share them: the shaders index the
    // probes' maps by the draw's (dynamically uniform) probe; a dynamic batch is one object, so
    // its items share the weights too.
    std::span<const ObjectProbes> probes;
    // True when the items' keys were made by make_sort_key from the renderables' own ids and every
    // mesh and material id fits the opaque layout's fields whole (ids_fit_opaque_key): batching
    // then reads opaque items' ids from the sorted keys instead of from the renderables by index,
    // which in the sort's order is a cache miss each.
    bool keys_hold_ids = false;
};

// Whether mesh and material ids below these counts fit the opaque key layout unshortened.
constexpr bool ids_fit_opaque_key(std::size_t mesh_count, std::size_t material_count) {
    namespace opaque = key_layout::opaque;
    return mesh_count <= (opaque::kMesh.mask >> opaque::kMesh.shift) + 1 &&
           material_count <= (opaque::kMaterial.mask >> opaque::kMaterial.shift) + 1;
}

// Appended to, never cleared, so several passes fill one plan's arrays (objects, batched geometry)
// while each pass has its own draws.
struct BatchOutput {
    std::vector<DrawCommand>& draws;
    std::vector<ObjectGpu>& objects; // starts with one object per renderable (extract_scene)
    std::vector<std::uint32_t>& instances;
    std::vector<geometry::Vertex>& batched_vertices;
    std::vector<std::uint32_t>& batched_indices;
};

// `sorted`: one pass's items, sorted by key (radix_sort, then pass_range). The first draw it appends
// is FirstInPass: it never merges with draws already in out.draws.
void build_draws(std::span<const DrawItem> sorted, const BatchingInputs& inputs, const BatchingSettings& settings,
                 BatchOutput& out);

// The GPU form of one object: model matrix, the columns of inverse-transpose(mat3(model)) and the
// material. A singular model (zero scale on an axis) gets the cofactor matrix instead of the
// inverse-transpose: same directions, no infinities, and normals are normalised after it anyway.
ObjectGpu make_object_gpu(const glm::mat4& model, std::uint32_t material);

// Whether a mesh is small enough for dynamic batching with a shader reading `attributes` attributes.
bool dynamically_batchable(const geometry::MeshData& mesh, std::uint8_t attributes);

// The release step after Backend::upload_meshes: the GPU holds every mesh of the library, so the
// CPU copies go (MeshLibrary::release_cpu_copy), but for those the CPU reads again. Dynamic
// batching transforms a mesh of at most kMaxBatchableMeshVertices vertices on the CPU each frame
// it batches it (whatever its material), so those are marked keep_cpu_copy and keep theirs, as do
// meshes marked already. Counts and bounds stay for the planner.
void release_uploaded_meshes(geometry::MeshLibrary& meshes);

} // namespace engine::render
