#include "engine/render/forward_lights.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace engine::render {
namespace {

float luminance(const glm::vec3& c) { return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f)); }

// The most additive lights one object can get (--pixel-lights goes up to 64, main light included).
constexpr std::size_t kMaxAdditiveLights = 63;

} // namespace

std::uint32_t pick_main_light(const LightSoa& lights, std::span<const std::uint32_t> visible) {
    std::uint32_t best = kNoLight;
    float best_brightness = -1.0f;
    for (const std::uint32_t i : visible) {
        if (lights.type[i] != scene::LightType::Directional) continue;
        const float brightness = luminance(lights.color[i]);
        if (brightness > best_brightness) {
            best_brightness = brightness;
            best = i;
        }
    }
    return best;
}

void ObjectLightLists::clear() {
    first.clear();
    count.clear();
    lights.clear();
    per_pixel.clear();
}

bool light_reaches(const LightSoa& lights, std::uint32_t light, const scene::Bounds& box) {
    if (lights.type[light] == scene::LightType::Directional) return true;
    // Sphere of the range against the box (a spot's cone lies inside that sphere).
    const glm::vec3 closest = glm::clamp(lights.position[light], box.min, box.max);
    const glm::vec3 d = closest - lights.position[light];
    return glm::dot(d, d) <= lights.range[light] * lights.range[light];
}

void select_pixel_lights(const RenderableSoa& renderables, std::span<const std::uint32_t> visible_objects,
                         const LightSoa& lights, std::span<const std::uint32_t> visible_lights,
                         std::uint32_t main_light, int pixel_light_count, ObjectLightLists& out) {
    out.clear();
    out.first.reserve(visible_objects.size());
    out.count.reserve(visible_objects.size());
    out.per_pixel.reserve(visible_objects.size());
    const std::size_t additive_limit =
        std::min<std::size_t>(kMaxAdditiveLights, static_cast<std::size_t>(std::max(1, pixel_light_count)) -
                                                      (main_light != kNoLight ? 1 : 0));

    struct Candidate {
        float importance;
        std::uint32_t light;
    };
    std::array<Candidate, kMaxAdditiveLights> best{};
    for (const std::uint32_t object : visible_objects) {
        const scene::Bounds& box = renderables.world_bounds[object];
        const glm::vec3 centre = box.center();
        std::size_t kept = 0;
        for (const std::uint32_t light : visible_lights) {
            if (light == main_light || !light_reaches(lights, light, box)) continue;
            // Directional lights rank above every local light; local ones by intensity over distance.
            const float importance =
                lights.type[light] == scene::LightType::Directional
                    ? std::numeric_limits<float>::max() * 0.5f + luminance(lights.color[light])
                    : luminance(lights.color[light]) / std::max(glm::distance(lights.position[light], centre), 1e-3f);
            if (kept < additive_limit) {
                best[kept++] = {importance, light};
            } else if (additive_limit > 0 && importance > best[kept - 1].importance) {
                best[kept - 1] = {importance, light};
            } else {
                continue;
            }
            // Keep `best` sorted (insertion of the new last element): most important first, and
            // for equal importance the lower light index first, so the choice is deterministic.
            for (std::size_t i = kept - 1; i > 0; --i) {
                const bool before = best[i].importance > best[i - 1].importance ||
                                    (best[i].importance == best[i - 1].importance && best[i].light < best[i - 1].light);
                if (!before) break;
                std::swap(best[i], best[i - 1]);
            }
        }
        out.first.push_back(static_cast<std::uint32_t>(out.lights.size()));
        out.count.push_back(static_cast<std::uint8_t>(kept));
        for (std::size_t i = 0; i < kept; ++i) out.lights.push_back(best[i].light);
        out.per_pixel.push_back(static_cast<std::uint8_t>(kept + (main_light != kNoLight ? 1 : 0)));
    }
}

} // namespace engine::render
