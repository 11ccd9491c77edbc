#include "frame_report.hpp"

#include <algorithm>
#include <cmath>

namespace game {

double median_after_first(const std::vector<double>& samples) {
    if (samples.empty()) return 0.0;
    if (samples.size() == 1) return samples.front();
    std::vector<double> rest(samples.begin() + 1, samples.end());
    std::sort(rest.begin(), rest.end());
    const std::size_t mid = rest.size() / 2;
    return rest.size() % 2 ? rest[mid] : 0.5 * (rest[mid - 1] + rest[mid]);
}

FrameEvent describe_draw(const engine::render::PassPlan& pass, const engine::render::DrawCommand& draw) {
    return {engine::render::pass_name(pass.id),
            engine::render::mesh_label(draw.mesh),
            draw.mesh,
            draw.material,
            draw.light,
            draw.instance_count,
            draw.batched_objects,
            engine::render::break_reason_name(draw.break_reason)};
}

std::vector<std::pair<std::string_view, int>> draw_calls_by_pass(const engine::render::FramePlan& plan) {
    std::vector<std::pair<std::string_view, int>> counts;
    for (const engine::render::PassPlan& pass : plan.passes) {
        const std::string_view name = engine::render::pass_name(pass.id);
        const auto found = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == name; });
        if (found != counts.end()) {
            found->second += static_cast<int>(pass.draws.size());
        } else {
            counts.emplace_back(name, static_cast<int>(pass.draws.size()));
        }
    }
    return counts;
}

nlohmann::json settings_report(const engine::render::SettingValues& values,
                               std::span<const engine::render::SettingDecl> decls) {
    nlohmann::json out = nlohmann::json::object();
    for (const engine::render::SettingValues::Entry& entry : values) {
        const engine::render::SettingDecl* decl = engine::render::find_setting(decls, entry.name);
        const engine::render::SettingType type = decl ? decl->type : engine::render::SettingType::Float;
        if (type == engine::render::SettingType::Bool) {
            out[entry.name] = entry.value != 0.0;
        } else if (type == engine::render::SettingType::Int) {
            out[entry.name] = static_cast<long long>(std::llround(entry.value));
        } else {
            out[entry.name] = entry.value;
        }
    }
    return out;
}

nlohmann::json make_frame_report(const engine::render::FramePlan& plan, const ReportContext& context) {
    using engine::render::pass_name;
    nlohmann::json by_pass = nlohmann::json::object();
    for (const auto& [name, count] : draw_calls_by_pass(plan)) by_pass[std::string(name)] = count;
    nlohmann::json passes = nlohmann::json::array();
    for (const engine::render::PassPlan& pass : plan.passes) passes.push_back(std::string(pass_name(pass.id)));
    nlohmann::json report;
    report["schemaVersion"] = kReportSchemaVersion;
    report["scene"] = context.scene;
    report["path"] = std::string(engine::render::path_name(plan.path));
    if (!plan.path_fallback_reason.empty()) report["pathFallbackReason"] = plan.path_fallback_reason;
    if (!plan.hdr_format_fallback_reason.empty()) report["hdrFormatFallbackReason"] = plan.hdr_format_fallback_reason;
    if (!plan.lighting_fallback_reason.empty()) report["lightingFallbackReason"] = plan.lighting_fallback_reason;
    if (!plan.decals_not_drawn.empty()) report["decalsNotDrawn"] = plan.decals_not_drawn;
    report["tier"] = context.tier;
    report["lighting"] = std::string(engine::render::lighting_mode_name(plan.lighting));
    report["deferredPasses"] = std::string(engine::render::deferred_passes_name(plan.deferred_passes));
    report["brdf"] = plan.brdf;
    report["hdr"] = plan.hdr;
    if (plan.hdr) report["hdrFormat"] = std::string(engine::render::hdr_format_name(plan.hdr_format));
    report["width"] = context.width;
    report["height"] = context.height;
    report["device"] = context.device;
    if (context.editing) {
        report["selection"] = context.selection ? nlohmann::json(*context.selection) : nlohmann::json(nullptr);
        report["edits"] = context.edits;
        report["staleProbes"] = context.stale_probes;
    }
    report["deviceType"] = context.device_type;
    report["deviceDriver"] = context.device_driver;
    report["deviceVulkanVersion"] = context.device_vulkan_version;
    report["passes"] = passes;
    report["drawCalls"] = {{"total", plan.draw_call_count()}, {"byPass", by_pass}};
    // The shadow maps per light and cascade (or spot map, or cube face): one entry per depth view,
    // with its draws, why it was (or was not) drawn this frame and whether the backend drew it.
    nlohmann::json shadow_passes = nlohmann::json::array();
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        const engine::render::ViewPlan& view = plan.views[v];
        const auto pass = std::find_if(plan.passes.begin(), plan.passes.end(),
                                       [&](const engine::render::PassPlan& p) { return p.view == v; });
        const std::size_t draws = pass == plan.passes.end() ? 0 : pass->draws.size();
        const bool drawn = std::find(context.drawn_depth_views.begin(), context.drawn_depth_views.end(), v) !=
                           context.drawn_depth_views.end();
        nlohmann::json entry = {{"view", v},
                                {"draws", draws},
                                {"mapSize", view.size},
                                {"update", std::string(engine::render::map_update_name(view.update))},
                                {"drawn", drawn}};
        if (view.light != engine::render::kNoLight && view.light < plan.lights.size()) {
            const engine::render::LightGpu& light = plan.lights[view.light];
            const engine::render::ShadowGpu& shadow = plan.shadows.at(light.shadow);
            const auto index = static_cast<int>(view.layer) - static_cast<int>(shadow.params.z);
            static constexpr const char* kKinds[] = {"cascade", "spot", "cubeFace"};
            entry["light"] = view.light;
            entry[kKinds[static_cast<int>(shadow.params.y)]] = index;
        }
        shadow_passes.push_back(std::move(entry));
    }
    report["drawCalls"]["shadowPasses"] = std::move(shadow_passes);
    // The shadow maps this frame: each kind's array (square texels, layers), absent when unused.
    nlohmann::json shadow_maps = nlohmann::json::object();
    static constexpr const char* kMapKinds[] = {"cascades", "spot", "point"};
    for (std::size_t k = 0; k < engine::render::kShadowMapKinds; ++k) {
        if (plan.shadow_map_layers[k] == 0) continue;
        shadow_maps[kMapKinds[k]] = {{"size", plan.shadow_map_size[k]}, {"layers", plan.shadow_map_layers[k]}};
    }
    report["shadowMaps"] = std::move(shadow_maps);
    // The tier's "screen space shadows": false, the lighting passes sample the cascades themselves.
    report["screenSpaceShadows"] = plan.screen_space_shadows;
    // The tier's "prefer 32-bit shadow maps": the maps are D32 where the device has it, else D16.
    report["prefer32BitShadowMaps"] = plan.shadow_maps_32bit;
    report["msaaSamples"] = plan.msaa_samples;
    report["settings"] = settings_report(plan.settings, context.setting_decls);
    report["instancing"] = context.instancing;
    report["view"] = context.view;
    if (context.until_event >= 0) report["untilEvent"] = context.until_event;
    if (!context.gbuffer_targets.empty()) {
        report["gbuffer"] = {{"targets", context.gbuffer_targets}, {"bitsPerPixel", context.gbuffer_bits_per_pixel}};
    }
    const engine::render::FrameStats& s = plan.stats;
    report["stats"] = {
        {"renderables", s.renderables},
        {"visibleObjects", s.visible_objects},
        {"queues",
         {{"gbuffer", s.gbuffer_objects},
          {"forward", s.forward_objects},
          {"forwardOpaque", s.forward_opaque_objects},
          {"transparent", s.transparent_objects}}},
        {"lights",
         {{"visible", s.visible_lights},
          {"directional", s.directional_lights},
          {"point", s.point_lights},
          {"spot", s.spot_lights},
          {"volumeBatches", s.light_volume_batches},
          {"shadowed", s.shadowed_lights},
          {"shadowsDropped", s.shadows_dropped}}},
        {"views", s.views},
        {"reflectionProbes", s.visible_probes},
        {"decals", {{"inScene", s.decals}, {"drawn", s.visible_decals}}},
        {"batches", s.batches},
        {"batchedObjects", s.batched_objects},
        {"triangles", context.triangles},
        {"vertices", context.vertices},
        {"setPassCalls", context.set_pass_calls},
        {"renderTargetBytes", context.render_target_bytes},
    };
    report["memory"] = {{"residentBytes", context.resident_bytes},
                        {"peakResidentBytes", context.peak_resident_bytes},
                        {"deviceBytes", context.device_bytes},
                        {"deviceAllocations", context.device_allocations},
                        {"deviceUsedBytes", context.device_used_bytes},
                        {"budget",
                         {{"bytes", context.budget_bytes},
                          {"usageBytes", context.budget_usage_bytes},
                          {"fromExtension", context.budget_from_extension}}}};
    // Frame-debugger style: one event per draw, in execution order.
    nlohmann::json events = nlohmann::json::array();
    for (const engine::render::PassPlan& pass : plan.passes) {
        for (const engine::render::DrawCommand& draw : pass.draws) {
            const FrameEvent e = describe_draw(pass, draw);
            events.push_back(
                {{"pass", std::string(e.pass)},
                 {"view", pass.view},
                 {"mesh", std::string(e.mesh)},
                 {"meshId", e.mesh_id},
                 {"material", e.material},
                 {"light", e.light == engine::render::kNoLight ? nlohmann::json(nullptr) : nlohmann::json(e.light)},
                 {"instances", e.instances},
                 {"batchedObjects", e.batched_objects},
                 {"breakReason", std::string(e.break_reason)}});
        }
    }
    report["events"] = std::move(events);
    report["validationEnabled"] = context.validation_enabled;
    report["validationErrors"] = context.validation_errors;
    report["deviceLimits"] = context.device_limits;
    report["deviceProfile"] =
        context.device_profile.empty() ? nlohmann::json(nullptr) : nlohmann::json(context.device_profile);
    report["validationWarnings"] = nlohmann::json::object();
    for (const auto& [id, count] : context.validation_warnings) report["validationWarnings"][id] = count;
    report["timings"] = {
        {"frames", context.frame_ms.size()},
        {"cpuFrameMs", median_after_first(context.cpu_frame_ms)},
        {"frameMsMedian", median_after_first(context.frame_ms)},
        // GPU time from timestamp queries; null where the device writes none.
        {"gpuFrameMs", context.gpu_timestamps && !context.gpu_frame_ms.empty()
                           ? nlohmann::json(median_after_first(context.gpu_frame_ms))
                           : nlohmann::json(nullptr)},
    };
    // GPU time per backend pass, the same median as gpuFrameMs (empty without timestamps).
    nlohmann::json by_pass_ms = nlohmann::json::object();
    for (const auto& [name, samples] : context.gpu_pass_ms) by_pass_ms[name] = median_after_first(samples);
    report["timings"]["byPass"] = std::move(by_pass_ms);
    report["actions"] = context.actions;
    report["probeUpdates"] = context.probe_updates;
    if (!context.resources.empty()) report["resources"] = context.resources;
    return report;
}

} // namespace game
