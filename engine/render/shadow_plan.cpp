#include "engine/render/shadow_plan.hpp"

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_transform.hpp>

#include "engine/render/shadow_cascades.hpp"
#include "engine/render/shadow_views.hpp"

namespace engine::render {
namespace {

// Unity's light bias is about a twentieth of a texel per unit; receivers move toward the light by
// this many texels per unit of bias (0.05, the default, is one texel).
constexpr float kBiasTexelsPerUnit = 20.0f;
// Unity's normal bias (0.4 by default) moves casters in along their normals; one unit is this
// many texels (the default is one texel).
constexpr float kNormalBiasTexelsPerUnit = 2.5f;
// Shadows fade out over the last tenth of the shadow distance.
constexpr float kFadeStart = 0.9f;

std::uint32_t views_needed(scene::LightType type, int cascades) {
    switch (type) {
        case scene::LightType::Directional:
            return static_cast<std::uint32_t>(cascades);
        case scene::LightType::Spot:
            return 1;
        case scene::LightType::Point:
            return 6;
    }
    return 0;
}

ShadowMapKind map_kind(scene::LightType type) {
    switch (type) {
        case scene::LightType::Directional:
            return ShadowMapKind::Cascades;
        case scene::LightType::Spot:
            return ShadowMapKind::Spot;
        case scene::LightType::Point:
            break;
    }
    return ShadowMapKind::Point;
}

} // namespace

scene::ShadowMode effective_shadow_mode(scene::ShadowMode light, const ShadowSettings& settings) {
    scene::ShadowMode mode = light;
    if (settings.lights == ShadowSwitch::On) mode = scene::ShadowMode::Soft;
    if (settings.lights == ShadowSwitch::Off || settings.quality == ShadowQuality::Disable) {
        mode = scene::ShadowMode::None;
    }
    if (mode == scene::ShadowMode::Soft && settings.quality == ShadowQuality::HardOnly) mode = scene::ShadowMode::Hard;
    return mode;
}

glm::mat4 world_to_map(const DepthViewRequest& view) {
    // Clip x, y in -1..1 -> u, v in 0..1 (Vulkan's clip y already points down the image); depth as is.
    glm::mat4 to_uv = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.5f, 0.0f));
    to_uv = glm::scale(to_uv, glm::vec3(0.5f, 0.5f, 1.0f));
    return to_uv * view.projection * view.view;
}

void plan_shadows(const LightSoa& lights, std::span<const std::uint32_t> visible, std::uint32_t main_light,
                  const ViewInfo& camera, const ShadowSettings& settings, std::size_t view_budget, ShadowPlan& out) {
    out.views.clear();
    out.view_light.clear();
    out.shadows.clear();
    out.kernel.clear();
    out.light_shadow.assign(lights.size(), kNoShadow);
    out.screen_layer.assign(lights.size(), kNoShadow);
    out.map_size = {settings.directional_resolution, settings.spot_resolution, settings.point_resolution};
    out.map_layers = {};
    out.screen_layers = 0;
    out.dropped = 0;

    // Main light first, then the others in visible order; each map kind's layers in that order.
    std::array<std::vector<std::uint32_t>, kShadowMapKinds>& by_kind = out.lights_by_kind;
    for (std::vector<std::uint32_t>& lights_of_kind : by_kind) lights_of_kind.clear();
    std::size_t views_taken = 0;
    std::uint32_t directional = 0;
    const auto consider = [&](std::uint32_t light) {
        if (effective_shadow_mode(lights.shadow[light].mode, settings) == scene::ShadowMode::None) return;
        const scene::LightType type = lights.type[light];
        // The same lights are shadowed with or without the screen-space pass.
        if (type == scene::LightType::Directional && (camera.orthographic || directional == kMaxScreenShadowLayers)) {
            ++out.dropped;
            return;
        }
        const std::uint32_t needed = views_needed(type, settings.cascades);
        if (views_taken + needed > view_budget) {
            ++out.dropped;
            return;
        }
        if (type == scene::LightType::Directional) {
            ++directional;
            if (settings.screen_space) out.screen_layer[light] = out.screen_layers++;
        }
        by_kind[static_cast<std::size_t>(map_kind(type))].push_back(light);
        views_taken += needed;
    };
    if (main_light != kNoLight) consider(main_light);
    for (const std::uint32_t light : visible) {
        if (light != main_light) consider(light);
    }

    for (std::size_t kind = 0; kind < kShadowMapKinds; ++kind) {
        const auto map = kShadowMapIds + static_cast<std::uint32_t>(kind);
        const std::uint32_t size = out.map_size[kind];
        // With the screen-space pass the cascades are read there alone, one light after another:
        // every directional light draws into the same layers once the light before it has been
        // collected (Unity renders, collects and releases one light's shadow map at a time).
        const bool shares_layers = kind == static_cast<std::size_t>(ShadowMapKind::Cascades) && settings.screen_space;
        for (const std::uint32_t light : by_kind[kind]) {
            const LightShadow& shadow = lights.shadow[light];
            const bool soft = effective_shadow_mode(shadow.mode, settings) == scene::ShadowMode::Soft;
            const float kernel = soft ? static_cast<float>(settings.soft_kernel) : 1.0f;
            const std::uint32_t kernel_texels = soft ? static_cast<std::uint32_t>(settings.soft_kernel) : 1u;
            // Casters shrink by kNormalBiasTexels texels per unit of normal bias; a wider filter
            // reaches farther across a slope, so receivers move by its half width too.
            const float normal_texels = shadow.normal_bias * kNormalBiasTexelsPerUnit;
            const float bias_texels = shadow.bias * kBiasTexelsPerUnit + 0.5f * (kernel - 1.0f);
            ShadowGpu gpu{};
            const std::uint32_t first_layer = shares_layers ? 0u : out.map_layers[kind];
            const auto first_view = out.views.size();
            gpu.params = glm::vec4(std::clamp(shadow.strength, 0.0f, 1.0f), static_cast<float>(kind),
                                   static_cast<float>(first_layer), 0.0f);
            gpu.filter = glm::vec4(1.0f / static_cast<float>(size), kernel, bias_texels, settings.cascade_blend);
            gpu.fade = glm::vec4(kFadeStart * settings.distance, settings.distance, 0.0f, 0.0f);
            gpu.position = glm::vec4(lights.position[light], 1.0f);
            switch (static_cast<ShadowMapKind>(kind)) {
                case ShadowMapKind::Cascades: {
                    const CascadeSettings cascade_settings{
                        .shadow_distance = settings.distance,
                        .cascades = settings.cascades,
                        .resolution = size,
                        // Without depth clamp, casters between a cascade and the light must fit its
                        // depth range: reach back as far again as shadows reach.
                        .extra_reach = settings.depth_clamp ? 0.0f : settings.distance,
                        .blend = settings.cascade_blend};
                    const std::vector<ShadowCascade> cascades =
                        directional_cascades(camera, lights.direction[light], cascade_settings, {}, map);
                    for (std::size_t i = 0; i < cascades.size(); ++i) {
                        DepthViewRequest view = cascades[i].view;
                        view.layer = first_layer + static_cast<std::uint32_t>(i);
                        view.normal_offset = normal_texels * cascades[i].texel_size;
                        gpu.world_to_map[i] = world_to_map(view);
                        gpu.cascade_far[static_cast<int>(i)] = cascades[i].split_far;
                        gpu.cascade_texel[static_cast<int>(i)] = cascades[i].texel_size;
                        out.views.push_back(view);
                    }
                    gpu.params.w = static_cast<float>(cascades.size());
                    break;
                }
                case ShadowMapKind::Spot: {
                    DepthViewRequest view =
                        spot_shadow_view(lights.position[light], lights.direction[light],
                                         lights.spot_angle_degrees[light], lights.range[light], size, map);
                    view.layer = first_layer;
                    // A texel's world size per unit of distance: the map spans 2 tan(half angle).
                    const float texel_per_distance =
                        2.0f / (std::abs(view.projection[1][1]) * static_cast<float>(size));
                    view.normal_offset = normal_texels * texel_per_distance;
                    view.offset_grows_with_distance = true;
                    gpu.world_to_map[0] = world_to_map(view);
                    gpu.cascade_texel.x = texel_per_distance;
                    out.views.push_back(view);
                    break;
                }
                case ShadowMapKind::Point: {
                    const float range = lights.range[light];
                    const std::array<DepthViewRequest, 6> faces =
                        point_shadow_views(lights.position[light], range, size, map);
                    const float texel_per_distance = 2.0f / static_cast<float>(size); // 90 degrees: 2 tan 45
                    for (std::uint32_t f = 0; f < 6; ++f) {
                        DepthViewRequest view = faces[f];
                        view.layer = first_layer + f;
                        view.normal_offset = normal_texels * texel_per_distance;
                        view.offset_grows_with_distance = true;
                        view.stores_distance = true;
                        gpu.world_to_map[f] = world_to_map(view);
                        out.views.push_back(view);
                    }
                    gpu.cascade_texel.x = texel_per_distance;
                    gpu.fade.z = 1.0f / range;
                    break;
                }
            }
            const auto light_layers = static_cast<std::uint32_t>(out.views.size() - first_view);
            out.map_layers[kind] =
                shares_layers ? std::max(out.map_layers[kind], light_layers) : out.map_layers[kind] + light_layers;
            out.view_light.resize(out.views.size(), light);
            out.light_shadow[light] = static_cast<std::uint32_t>(out.shadows.size());
            out.shadows.push_back(gpu);
            out.kernel.push_back(kernel_texels);
        }
    }
    for (std::size_t kind = 0; kind < kShadowMapKinds; ++kind) {
        if (out.map_layers[kind] == 0) out.map_size[kind] = 0;
    }
}

} // namespace engine::render
