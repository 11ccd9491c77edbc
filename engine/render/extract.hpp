#pragma once
// Extraction: one read-only pass over the ECS that copies what rendering needs into plain
// structure-of-arrays render data (Bevy's extract step). Runs before culling; the output vectors
// keep their capacity between frames, so a steady scene allocates nothing.
#include <vector>

#include <cstdint>
#include <span>

#include "engine/ecs/registry.hpp"
#include "engine/render/culling.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/render/render_data.hpp"

namespace engine::render {

struct ExtractedScene {
    RenderableSoa renderables;
    LightSoa lights;
    ProbeSoa probes;
    DecalSoa decals;
    // Whether the MeshRef, MaterialRef and WorldTransform storages lined up, for the storage order
    // versions it was decided at (ecs::SparseSet::order_version): a steady scene decides it once.
    struct StorageOrder {
        std::uint64_t mesh = 0, material = 0, world = 0;
        bool aligned = false;
    } storage_order;
};

// Renderables: entities with MeshRef, MaterialRef and WorldTransform. Lights: Light +
// WorldTransform. Probes: ReflectionProbe + WorldTransform. Iteration order is the ECS's
// (deterministic), so indices are stable for an unchanged scene. `objects` is overwritten with one
// ObjectGpu per renderable, same index (model rows, material, no probes): the world matrices go
// straight into the GPU's layout in one sequential write, and every later step refers to them by
// index (a draw's instances are indices into them), so no step copies a matrix in sorted order.
void extract_scene(const ecs::Registry& registry, ExtractedScene& out, std::vector<ObjectGpu>& objects);

// Takes the visible renderables from extract_scene's culling, block by block.
class VisibleRenderables {
public:
    // `visible`: the indices of one block's visible renderables (at most kCullBlock, increasing,
    // each block after the one before); `boxes`: the block's world boxes as culling read them, box
    // j being renderable first + j. The block's columns and objects are written; later ones not yet.
    virtual void add(std::span<const std::uint32_t> visible, const BoxColumns& boxes, std::uint32_t first) = 0;

    // For receivers that test the boxes against views of their own too (a shadow caster outside
    // the camera's frustum still casts into a light's view): when every_block() is true (asked
    // once, before the first block), extraction calls add_block for every block instead of add,
    // those with nothing visible included. `visible` is what add would get (maybe nothing);
    // `length` the block's boxes (1 to kCullBlock; the columns past them repeat its last box).
    virtual bool every_block() const { return false; }
    virtual void add_block(std::span<const std::uint32_t> visible, const BoxColumns& boxes, std::uint32_t first,
                           std::uint32_t length) {
        (void)length;
        if (!visible.empty()) add(visible, boxes, first);
    }

protected:
    ~VisibleRenderables() = default;
};

// The lights alone (extract_scene's `lights`): the planner extracts them before the renderables,
// whose culling needs the shadowed lights' views.
void extract_lights(const ecs::Registry& registry, LightSoa& out);
// The reflection probes alone (extract_scene's `probes`): what the probe captures are scheduled from.
void extract_probes(const ecs::Registry& registry, ProbeSoa& out);
// The decals alone (extract_scene's `decals`).
void extract_decals(const ecs::Registry& registry, DecalSoa& out);

// extract_scene that also culls, and leaves `out.lights` alone (extract_lights fills them): every kCullBlock
// renderables it tests the world boxes it just wrote against `planes` and hands the visible ones to `visible`, so
// culling and whatever the receiver does per visible renderable read the columns from L1 instead of streaming them from
// memory again in passes of their own. Same outputs as extract_scene. `planes` are the camera's;
// a receiver with views of its own culls every block against them itself (every_block()).
void extract_scene(const ecs::Registry& registry, ExtractedScene& out, std::vector<ObjectGpu>& objects,
                   const CullPlanes& planes, VisibleRenderables& visible);

// The camera entity's view for an output of the given aspect (width / height). Throws
// engine::Error when the entity is gone or lacks Camera or WorldTransform.
ViewInfo extract_view(const ecs::Registry& registry, ecs::Entity camera, float aspect);

} // namespace engine::render
