#include "engine/render/batching.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "engine/core/assert.hpp"
#include "engine/render/object_writer.hpp"

namespace engine::render {
namespace {

// The columns of inverse-transpose(mat3(model)) and the determinant. inverse(M) has the rows
// (b x c, c x a, a x b) / det for M's columns a, b, c, so its transpose has them as columns: three
// cross products, no general 3x3 inverse.
struct NormalMatrix {
    glm::mat3 matrix;
    float determinant;
};

NormalMatrix normal_matrix_of(const glm::mat4& model) {
    const glm::vec3 a(model[0]);
    const glm::vec3 b(model[1]);
    const glm::vec3 c(model[2]);
    NormalMatrix n{glm::mat3(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b)), 0.0f};
    n.determinant = glm::dot(a, n.matrix[0]);
    if (n.determinant != 0.0f) n.matrix *= 1.0f / n.determinant;
    return n;
}

inline glm::vec3 normalized_or_zero(const glm::vec3& v) {
    const float length_squared = glm::dot(v, v);
    return length_squared > 0.0f ? v * (1.0f / std::sqrt(length_squared)) : v;
}

// Appends `mesh` in world space; its indices are offset by `base_vertex` (relative to the batch).
void append_world_geometry(const geometry::MeshData& mesh, const glm::mat4& model, std::uint32_t base_vertex,
                           BatchOutput& out) {
    ENGINE_ASSERT(!mesh.cpu_copy_released, "release_uploaded_meshes keeps every dynamically batchable mesh's vertices");
    const NormalMatrix normal = normal_matrix_of(model);
    const glm::mat3 linear(model);
    const glm::vec3 translation(model[3]);
    // The batch's object is the identity, so what the mirroring did to the winding and to the
    // bitangent's handedness must be baked into the geometry here.
    const bool mirrored = normal.determinant < 0.0f;
    const float handedness = mirrored ? -1.0f : 1.0f;

    const std::size_t first_vertex = out.batched_vertices.size();
    out.batched_vertices.resize(first_vertex + mesh.vertices.size());
    geometry::Vertex* dst = out.batched_vertices.data() + first_vertex;
    for (const geometry::Vertex& v : mesh.vertices) {
        dst->position = linear * v.position + translation;
        dst->normal = normalized_or_zero(normal.matrix * v.normal);
        dst->uv = v.uv;
        // A tangent lies in the surface, so it follows the model matrix (as Unity's
        // UnityObjectToWorldDir), not the normal matrix; the two differ under non-uniform scale.
        dst->tangent = glm::vec4(normalized_or_zero(linear * glm::vec3(v.tangent)), v.tangent.w * handedness);
        ++dst;
    }

    const std::size_t first_index = out.batched_indices.size();
    const std::size_t index_count = mesh.indices.size();
    out.batched_indices.resize(first_index + index_count);
    std::uint32_t* idx = out.batched_indices.data() + first_index;
    const std::uint32_t* src = mesh.indices.data();
    if (mirrored) {
        for (std::size_t t = 0; t + 2 < index_count; t += 3) {
            idx[t] = src[t] + base_vertex;
            idx[t + 1] = src[t + 2] + base_vertex;
            idx[t + 2] = src[t + 1] + base_vertex;
        }
    } else {
        for (std::size_t t = 0; t < index_count; ++t) idx[t] = src[t] + base_vertex;
    }
}

template <typename T>
void reserve_for_append(std::vector<T>& v, std::size_t extra) {
    const std::size_t needed = v.size() + extra;
    // Geometric, so passes appending one after another do not reallocate once each.
    if (needed > v.capacity()) v.reserve(std::max(needed, v.capacity() * 2));
}

// What must match for two items to share a draw at all (mesh only for instancing).
struct MergeKey {
    std::uint32_t mesh;
    std::uint32_t material;
    std::uint32_t light;
    std::uint8_t mirrored;

    bool operator==(const MergeKey&) const = default;
};

enum class OpenKind : std::uint8_t { None, Single, Instanced, Batch };

// The last draw appended by this call: the only one an item may merge into.
struct OpenDraw {
    OpenKind kind = OpenKind::None;
    std::size_t draw = 0; // index in out.draws
    MergeKey key{};
    std::uint32_t renderable = 0;     // Single: its object, transformed when a second item joins
    std::uint32_t batch_vertices = 0; // Batch: vertices so far
};

class DrawBuilder {
public:
    DrawBuilder(const BatchingInputs& in, const BatchingSettings& settings, BatchOutput& out)
        : in_(in), settings_(settings), out_(out), ids_in_keys_(in.keys_hold_ids) {}

    void build(std::span<const DrawItem> sorted) {
        const std::size_t n = sorted.size();
        if (n == 0) return;
        ENGINE_ASSERT(out_.objects.size() >= in_.renderables.size(),
                      "out.objects must start with the renderables' objects (extract_scene)");
        reserve_for_append(out_.instances, n);
        reserve_for_append(out_.draws, n);

        std::size_t i = 0;
        while (i < n) {
            const MergeKey current = key_of(sorted[i]);
            const std::size_t j = settings_.instancing ? run_end(sorted, i, current) : i + 1;
            if (j - i >= 2) {
                // Two or more of one mesh in a row: instance them, even where they could batch.
                const BreakReason reason = open_.kind == OpenKind::None
                                               ? BreakReason::FirstInPass
                                               : state_break(current).value_or(BreakReason::DifferentMesh);
                begin_draw(current, sorted.subspan(i, j - i), reason, OpenKind::Instanced);
                i = j;
            } else {
                add_single(sorted[i], current);
                ++i;
            }
        }
    }

private:
    MergeKey key_of(const DrawItem& item) const {
        if (key_holds_ids(item)) {
            // The sorted keys already hold the ids whole: no lookups by index, which would read
            // three arrays in the sort's (random) order.
            namespace opaque = key_layout::opaque;
            // (The planner tests check every draw's ids against its instances' objects.)
            return {static_cast<std::uint32_t>(opaque::kMesh.decode(item.key)),
                    static_cast<std::uint32_t>(opaque::kMaterial.decode(item.key)), item.light,
                    static_cast<std::uint8_t>(opaque::kWinding.decode(item.key))};
        }
        const RenderableSoa& r = in_.renderables;
        return {r.mesh[item.index], r.material[item.index], item.light, r.mirrored[item.index]};
    }

    // Whether key_of reads the item's ids from its key.
    bool key_holds_ids(const DrawItem& item) const { return ids_in_keys_ && !sorts_back_to_front(key_queue(item.key)); }

    // The end of the run of sorted items from `first` on whose keys equal sorted[first]'s above
    // the opaque layout's depth field: exponential steps, then a binary search in the last one.
    static std::size_t end_of_equal_state(std::span<const DrawItem> sorted, std::size_t first) {
        const unsigned shift = key_layout::opaque::kMesh.shift; // the lowest field above the depth
        const std::uint64_t state = sorted[first].key >> shift;
        const auto same = [&](std::size_t i) { return (sorted[i].key >> shift) == state; };
        std::size_t known = first + 1; // every item before it matches
        std::size_t step = 1;
        while (known + step <= sorted.size() && same(known + step - 1)) {
            known += step;
            step *= 2;
        }
        std::size_t last = std::min(known + step - 1, sorted.size()); // the first mismatch is in [known, last]
        while (known < last) {
            const std::size_t middle = known + (last - known) / 2;
            if (same(middle)) {
                known = middle + 1;
            } else {
                last = middle;
            }
        }
        return known;
    }

    // The end of the run of items from `first` on whose MergeKey is `key` (sorted[first]'s). Where
    // both keys hold the ids it compares their bits (winding, material, mesh) and the light: two
    // comparisons instead of decoding four fields, and in a frame of long instanced runs this loop
    // sees almost every item.
    std::size_t run_end(std::span<const DrawItem> sorted, std::size_t first, const MergeKey& key) const {
        namespace opaque = key_layout::opaque;
        constexpr std::uint64_t kIds = opaque::kWinding.mask | opaque::kMaterial.mask | opaque::kMesh.mask;
        const bool first_holds_ids = key_holds_ids(sorted[first]);
        const std::uint64_t ids = sorted[first].key & kIds;
        std::size_t j = first + 1;
        if (first_holds_ids) {
            // Sorted keys that agree above the depth (pass, queue, light slot, pipeline, winding,
            // material, mesh) are contiguous and share the ids: find where they stop by galloping
            // and binary search, then only the lights (whose slot saturates) need a look each.
            const std::size_t same_state = end_of_equal_state(sorted, first);
            for (; j < same_state; ++j) {
                if (sorted[j].light != key.light || !same_probes(sorted[first].index, sorted[j].index, false)) return j;
            }
        }
        for (; j < sorted.size(); ++j) {
            const DrawItem& item = sorted[j];
            const bool same = first_holds_ids && key_holds_ids(item)
                                  ? (item.key & kIds) == ids && item.light == key.light
                                  : key_of(item) == key;
            if (!same || !same_probes(sorted[first].index, item.index, false)) break;
        }
        return j;
    }

    // Whether two renderables sample the same probes (and, for a dynamic batch, the same weights).
    bool same_probes(std::uint32_t a, std::uint32_t b, bool weights) const {
        if (in_.probes.empty()) return true;
        const ObjectProbes& pa = in_.probes[a];
        const ObjectProbes& pb = in_.probes[b];
        return pa.count == pb.count && pa.probe[0] == pb.probe[0] && pa.probe[1] == pb.probe[1] &&
               (!weights || pa.weight[0] == pb.weight[0]);
    }

    // The reasons that rule out any merge, whatever the technique.
    std::optional<BreakReason> state_break(const MergeKey& key) const {
        if (key.material != open_.key.material) return BreakReason::DifferentMaterial;
        if (key.light != open_.key.light) return BreakReason::DifferentLight;
        if (key.mirrored != open_.key.mirrored) return BreakReason::MirroredScale;
        return std::nullopt;
    }

    void add_single(const DrawItem& item, const MergeKey& key) {
        const std::uint32_t renderable = item.index;
        BreakReason reason = BreakReason::FirstInPass;
        if (open_.kind != OpenKind::None) {
            if (!settings_.dynamic_batching && !settings_.instancing) {
                reason = BreakReason::BatchingDisabled;
            } else if (const auto broken = state_break(key)) {
                reason = *broken;
            } else if (settings_.dynamic_batching &&
                       (open_.kind == OpenKind::Single || open_.kind == OpenKind::Batch)) {
                const auto refused = join_batch(renderable, key);
                if (!refused) return;
                reason = *refused;
            } else {
                // Only instancing could merge it, and that needs the mesh of an instanced run.
                reason = BreakReason::DifferentMesh;
            }
        }
        begin_draw(key, {&item, 1}, reason, OpenKind::Single);
    }

    std::uint8_t attributes_of(std::uint32_t material) const {
        return material < in_.attributes_per_vertex.size() ? in_.attributes_per_vertex[material] : kAllVertexAttributes;
    }

    const geometry::MeshData& mesh_of(std::uint32_t renderable) const {
        const std::uint32_t mesh = in_.renderables.mesh[renderable];
        ENGINE_ASSERT(mesh < in_.meshes.size(), "a renderable's mesh must be in the MeshLibrary");
        return in_.meshes.all()[mesh];
    }

    // A RenderableSoa made without the switches column (tests build them by hand) receives everywhere.
    bool receives_shadows(std::uint32_t renderable) const {
        const std::vector<std::uint8_t>& switches = in_.renderables.switches;
        return renderable >= switches.size() || (switches[renderable] & kReceivesShadows) != 0;
    }

    bool lit_by_several(std::uint32_t renderable) const {
        return !in_.lights_affecting.empty() && in_.lights_affecting[renderable] > 1;
    }

    // Dynamic batching into the open Single or Batch draw; nullopt when the item joined it.
    std::optional<BreakReason> join_batch(std::uint32_t renderable, const MergeKey& key) {
        const bool single = open_.kind == OpenKind::Single;
        if (lit_by_several(renderable) || (single && lit_by_several(open_.renderable))) {
            return BreakReason::MultipleLights;
        }
        // The batch is one object to the shaders, which read the receive switch from it.
        if (receives_shadows(renderable) != receives_shadows(open_.renderable)) {
            return BreakReason::DifferentReceiveShadows;
        }
        if (!same_probes(renderable, open_.renderable, true)) return BreakReason::DifferentReflectionProbes;
        const std::uint8_t attributes = attributes_of(key.material);
        const geometry::MeshData& mesh = mesh_of(renderable);
        if (!dynamically_batchable(mesh, attributes)) return BreakReason::TooManyVertices;
        const geometry::MeshData* open_mesh = single ? &mesh_of(open_.renderable) : nullptr;
        if (open_mesh && !dynamically_batchable(*open_mesh, attributes)) return BreakReason::TooManyVertices;

        const std::uint32_t vertices = static_cast<std::uint32_t>(mesh.vertex_count());
        const std::uint32_t so_far =
            single ? static_cast<std::uint32_t>(open_mesh->vertex_count()) : open_.batch_vertices;
        if (so_far + vertices > kMaxBatchVertices) return BreakReason::BatchFull;

        if (single) convert_to_batch(*open_mesh);
        append_to_batch(mesh, renderable);
        return std::nullopt;
    }

    // The open Single gets a second item: only now is its own object worth transforming.
    void convert_to_batch(const geometry::MeshData& mesh) {
        DrawCommand& draw = out_.draws[open_.draw];
        draw.mesh = kDynamicBatch;
        draw.mirrored = false; // batched geometry is re-wound counter-clockwise in world space
        draw.vertex_offset = static_cast<std::uint32_t>(out_.batched_vertices.size());
        draw.first_index = static_cast<std::uint32_t>(out_.batched_indices.size());
        draw.index_count = 0;
        draw.batched_objects = 0;
        open_.kind = OpenKind::Batch;
        open_.batch_vertices = 0;
        // The batch's one instance becomes an identity object of its own: the renderable's
        // object stays as it is for the other passes that draw it.
        out_.instances[draw.first_instance] = static_cast<std::uint32_t>(out_.objects.size());
        const std::uint32_t receive_bit = receives_shadows(open_.renderable) ? 0u : kObjectReceivesNoShadows;
        write_object_gpu(&out_.objects.emplace_back(), glm::mat4(1.0f), open_.key.material | receive_bit);
        append_to_batch(mesh, open_.renderable);
    }

    void append_to_batch(const geometry::MeshData& mesh, std::uint32_t renderable) {
        append_world_geometry(mesh, model_matrix(out_.objects[renderable]), open_.batch_vertices, out_);
        DrawCommand& draw = out_.draws[open_.draw];
        draw.index_count += static_cast<std::uint32_t>(mesh.index_count());
        ++draw.batched_objects;
        open_.batch_vertices += static_cast<std::uint32_t>(mesh.vertex_count());
    }

    // A new draw of `items` (one, or an instanced run): one instance each, the renderable's own
    // object (extraction wrote it), so a draw costs four bytes an instance, not a 64-byte copy.
    void begin_draw(const MergeKey& key, std::span<const DrawItem> items, BreakReason reason, OpenKind kind) {
        DrawCommand draw;
        draw.mesh = key.mesh;
        draw.material = key.material;
        draw.first_instance = static_cast<std::uint32_t>(out_.instances.size());
        draw.instance_count = draw.batched_objects = static_cast<std::uint32_t>(items.size());
        draw.break_reason = reason;
        draw.light = key.light;
        draw.mirrored = key.mirrored != 0;
        out_.draws.push_back(draw);
        const std::size_t first = out_.instances.size();
        out_.instances.resize(first + items.size()); // build() reserved room for every item
        std::uint32_t* const instances = out_.instances.data() + first;
        for (std::size_t i = 0; i < items.size(); ++i) instances[i] = items[i].index;
        open_ = {kind, out_.draws.size() - 1, key, items.front().index, 0};
    }

    const BatchingInputs& in_;
    const BatchingSettings& settings_;
    BatchOutput& out_;
    bool ids_in_keys_;
    OpenDraw open_;
};

} // namespace

ObjectGpu make_object_gpu(const glm::mat4& model, std::uint32_t material) {
    ObjectGpu object;
    write_object_gpu(&object, model, material);
    return object;
}

bool dynamically_batchable(const geometry::MeshData& mesh, std::uint8_t attributes) {
    const std::size_t vertices = mesh.vertex_count();
    return vertices <= kMaxBatchableMeshVertices && vertices * attributes < kMaxBatchableVertexAttributes;
}

void release_uploaded_meshes(geometry::MeshLibrary& meshes) {
    for (std::uint32_t m = 0; m < meshes.size(); ++m) {
        const geometry::MeshHandle handle{m};
        if (meshes.get(handle).vertex_count() <= kMaxBatchableMeshVertices) meshes.keep_cpu_copy(handle);
        meshes.release_cpu_copy(handle);
    }
}

void build_draws(std::span<const DrawItem> sorted, const BatchingInputs& inputs, const BatchingSettings& settings,
                 BatchOutput& out) {
    ENGINE_ASSERT(inputs.lights_affecting.empty() || inputs.lights_affecting.size() >= inputs.renderables.size(),
                  "lights_affecting must have one count per renderable (or be empty: deferred)");
    DrawBuilder(inputs, settings, out).build(sorted);
}

} // namespace engine::render
