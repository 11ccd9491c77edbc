#pragma once
// Extraction: one read-only pass over the ECS that copies what rendering needs into plain
// structure-of-arrays render data (Bevy's extract step). Runs before culling; the output vectors
// keep their capacity between frames, so a steady scene allocates nothing.
#include "engine/ecs/registry.hpp"
#include "engine/render/render_data.hpp"

namespace engine::render {

struct ExtractedScene {
    RenderableSoa renderables;
    LightSoa lights;
    ProbeSoa probes;
};

// Renderables: entities with MeshRef, MaterialRef and WorldTransform. Lights: Light +
// WorldTransform. Probes: ReflectionProbe + WorldTransform. Iteration order is the ECS's
// (deterministic), so indices are stable for an unchanged scene.
void extract_scene(const ecs::Registry& registry, ExtractedScene& out);

// The camera entity's view for an output of the given aspect (width / height). Throws
// engine::Error when the entity is gone or lacks Camera or WorldTransform.
ViewInfo extract_view(const ecs::Registry& registry, ecs::Entity camera, float aspect);

} // namespace engine::render
