#include "engine/scene/transform_system.hpp"

#include "engine/core/error.hpp"
#include "engine/scene/transform.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace engine::scene {
namespace {

constexpr std::uint32_t no_parent = ecs::SparseSet::npos;

enum class Progress : std::uint8_t { Pending, OnChain, Done };

// One step of a parent chain: a Transform's dense position and its parent's (or no_parent).
struct ChainLink {
    std::uint32_t position;
    std::uint32_t parent;
};

[[noreturn]] void throw_cycle(std::span<const ChainLink> chain, std::uint32_t repeated,
                              std::span<const ecs::Entity> entities) {
    std::string loop;
    bool in_loop = false;
    for (const ChainLink& link : chain) {
        in_loop = in_loop || link.position == repeated;
        if (in_loop) loop.append(ecs::to_string(entities[link.position])).append(" -> ");
    }
    loop.append(ecs::to_string(entities[repeated]));
    throw Error("scene::update_world_transforms",
                "parent cycle, entity " + ecs::to_string(entities[repeated]) + " is its own ancestor: " + loop);
}

} // namespace

TransformUpdateResult update_world_transforms(ecs::Registry& registry) {
    const ecs::ComponentStorage<Transform>& transforms = registry.storage<Transform>();
    const std::span<const Transform> locals = transforms.components();
    const std::span<const ecs::Entity> entities = transforms.entities();
    const std::size_t count = locals.size();

    // Everything is computed into `worlds` first, so a cycle error leaves no WorldTransform half-updated.
    std::vector<glm::mat4> worlds(count);
    std::vector<Progress> progress(count, Progress::Pending);
    std::vector<ChainLink> chain;
    TransformUpdateResult result;

    for (std::uint32_t start = 0; start < count; ++start) {
        // Walk up from `start` until a root, a gone parent, or an ancestor already computed...
        for (std::uint32_t position = start; progress[position] == Progress::Pending;) {
            progress[position] = Progress::OnChain;
            const ecs::Entity parent_entity = locals[position].parent;
            const std::uint32_t parent = parent_entity.is_null() ? no_parent : transforms.find(parent_entity);
            if (!parent_entity.is_null() && parent == no_parent) ++result.orphans;
            chain.push_back({position, parent});
            if (parent == no_parent) break;
            if (progress[parent] == Progress::OnChain) throw_cycle(chain, parent, entities);
            position = parent;
        }
        // ...then compute back down, each parent before its child.
        for (; !chain.empty(); chain.pop_back()) {
            const ChainLink link = chain.back();
            const glm::mat4 local = local_matrix(locals[link.position]);
            worlds[link.position] = link.parent == no_parent ? local : worlds[link.parent] * local;
            progress[link.position] = Progress::Done;
        }
    }

    for (std::size_t position = 0; position < count; ++position) {
        registry.emplace<WorldTransform>(entities[position], worlds[position]);
    }
    result.updated = count;
    return result;
}

} // namespace engine::scene
