#include "engine/render/reflection_probes.hpp"

#include <algorithm>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "engine/core/assert.hpp"

namespace engine::render {
namespace {

float box_volume(const scene::Bounds& box) noexcept {
    const glm::vec3 size = glm::max(box.max - box.min, glm::vec3(0.0f));
    return size.x * size.y * size.z;
}

// How much of the object the box contains: the intersection volume, where an axis on which the
// object is flat contributes 1 if the object lies within the box's slab on that axis and 0 if not.
float shared_volume(const scene::Bounds& object, const scene::Bounds& box) noexcept {
    float volume = 1.0f;
    for (int axis = 0; axis < 3; ++axis) {
        const float object_size = object.max[axis] - object.min[axis];
        if (object_size > 0.0f) {
            volume *=
                std::max(0.0f, std::min(object.max[axis], box.max[axis]) - std::max(object.min[axis], box.min[axis]));
        } else {
            volume *= (object.min[axis] >= box.min[axis] && object.min[axis] <= box.max[axis]) ? 1.0f : 0.0f;
        }
    }
    return volume;
}

struct Candidate {
    std::uint32_t probe;
    int importance;
    float volume;
};

// Higher importance first, then more of the object inside, then the lower index.
bool outranks(const Candidate& a, const Candidate& b) noexcept {
    if (a.importance != b.importance) return a.importance > b.importance;
    if (a.volume != b.volume) return a.volume > b.volume;
    return a.probe < b.probe;
}

} // namespace

void order_probes_for_deferred(const ProbeSoa& probes, std::span<const std::uint32_t> visible,
                               std::vector<std::uint32_t>& order) {
    order.assign(visible.begin(), visible.end());
    for (const std::uint32_t probe : order) {
        ENGINE_ASSERT(probe < probes.size(), "a visible probe index is past the end of the probes");
    }
    // Later draws overwrite earlier ones inside their box, so what must win goes last.
    std::sort(order.begin(), order.end(), [&probes](std::uint32_t a, std::uint32_t b) {
        if (probes.importance[a] != probes.importance[b]) return probes.importance[a] < probes.importance[b];
        const float volume_a = box_volume(probes.box[a]);
        const float volume_b = box_volume(probes.box[b]);
        if (volume_a != volume_b) return volume_a > volume_b;
        return a < b;
    });
}

scene::Bounds grown_box(const ProbeSoa& probes, std::uint32_t probe) {
    ENGINE_ASSERT(probe < probes.size(), "probe index past the end of the probes");
    const float grow = std::max(0.0f, probes.blend_distance[probe]);
    const scene::Bounds& box = probes.box[probe];
    return scene::Bounds{box.min - glm::vec3(grow), box.max + glm::vec3(grow)};
}

float deferred_probe_weight(const scene::Bounds& box, float blend_distance, glm::vec3 point) noexcept {
    const glm::vec3 outside = glm::max(glm::max(box.min - point, point - box.max), glm::vec3(0.0f));
    const float distance = glm::length(outside);
    if (!(blend_distance > 0.0f)) return distance > 0.0f ? 0.0f : 1.0f;
    return glm::clamp(1.0f - distance / blend_distance, 0.0f, 1.0f);
}

ObjectProbes select_object_probes(const ProbeSoa& probes, const scene::Bounds& object_bounds) {
    ObjectProbes result{{kNoProbe, kNoProbe}, {0.0f, 0.0f}, 0};
    if (object_bounds.is_empty()) return result;

    // One pass keeping the best two: probes are few, and this runs per object per frame.
    Candidate first{kNoProbe, 0, 0.0f};
    Candidate second{kNoProbe, 0, 0.0f};
    std::uint32_t candidates = 0;
    const std::size_t n = probes.size();
    ENGINE_ASSERT(n <= std::numeric_limits<std::uint32_t>::max(), "probe indices must fit in 32 bits");
    for (std::size_t p = 0; p < n; ++p) {
        const float volume = shared_volume(object_bounds, probes.box[p]);
        if (!(volume > 0.0f)) continue;
        const Candidate candidate{static_cast<std::uint32_t>(p), probes.importance[p], volume};
        if (candidates == 0 || outranks(candidate, first)) {
            second = first;
            first = candidate;
        } else if (candidates == 1 || outranks(candidate, second)) {
            second = candidate;
        }
        ++candidates;
    }

    if (candidates == 0) return result;
    result.probe[0] = first.probe;
    result.weight[0] = 1.0f;
    result.count = 1;
    if (candidates >= 2 && first.importance == second.importance) {
        // Both volumes are > 0, so the sum is too.
        const float w0 = first.volume / (first.volume + second.volume);
        result.probe[1] = second.probe;
        result.weight[0] = w0;
        result.weight[1] = 1.0f - w0;
        result.count = 2;
    }
    return result;
}

void select_object_probes(const ProbeSoa& probes, std::span<const scene::Bounds> object_bounds,
                          std::span<const std::uint32_t> objects, std::vector<ObjectProbes>& out) {
    out.resize(objects.size());
    for (std::size_t i = 0; i < objects.size(); ++i) {
        ENGINE_ASSERT(objects[i] < object_bounds.size(), "an object index is past the end of the bounds");
        out[i] = select_object_probes(probes, object_bounds[objects[i]]);
    }
}

} // namespace engine::render
