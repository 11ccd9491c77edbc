#include "demo_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

#include <imgui.h>

#include "frame_report.hpp"

namespace game {
namespace {

using engine::render::DebugView;
using engine::render::DeferredReflections;
using engine::render::RenderingPath;

// Shader hot reload (Backend::watch_shaders, windowed runs): how many swaps so far, glslang's
// message when the last attempt failed (the last good pipelines stay), what the last swap changed.
void shader_reload_section(const engine::vulkan::Backend& backend) {
    const engine::vulkan::ShaderReloadStatus& status = backend.shader_reload_status();
    ImGui::Text("Shader reload: generation %llu", static_cast<unsigned long long>(status.generation));
    if (!status.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.3f, 0.3f, 1.0f), "%s", status.error.c_str());
    for (const std::string& name : status.reloaded) ImGui::BulletText("%s", name.c_str());
}

void radio(const char* label, bool active, std::vector<Action>& out, Action action) {
    if (ImGui::RadioButton(label, active)) out.push_back(std::move(action));
}

// The frame's reflection probes (extraction order): each one's map slot, whether it has been
// captured, a button to capture it again (as F5 does for all of them), and one to show its cube
// map as a cross in place of the image, at a chosen mip.
void probes_section(const PanelFrame& frame, std::vector<Action>& out) {
    const std::vector<engine::render::ProbeGpu>& probes = frame.plan->probes;
    if (probes.empty() || !ImGui::CollapsingHeader("reflection probes")) return;
    if (ImGui::Button("capture all again")) out.push_back({ActionKind::RecaptureProbes, -1});
    const int shown = frame.settings->shown_probe;
    if (shown >= 0) {
        ImGui::SameLine();
        if (ImGui::Button("back to the image")) out.push_back({ActionKind::ShowProbe, -1});
        int mip = frame.settings->shown_probe_mip;
        if (ImGui::SliderInt("mip (0 mirror .. 6 roughest)", &mip, 0, 6)) out.push_back({ActionKind::SetProbeMip, mip});
    }
    for (std::size_t p = 0; p < probes.size(); ++p) {
        const int slot = static_cast<int>(probes[p].position_map.w);
        const bool ready = slot >= 0 && frame.backend->environment_map_ready(static_cast<std::uint32_t>(slot));
        ImGui::PushID(static_cast<int>(p));
        ImGui::Text("probe %zu: map %d, %s", p, slot, ready ? "captured" : "not captured (reflects the sky)");
        ImGui::SameLine();
        if (ImGui::Button("capture again")) out.push_back({ActionKind::RecaptureProbes, static_cast<int>(p)});
        ImGui::SameLine();
        radio("show", shown == static_cast<int>(p), out, {ActionKind::ShowProbe, static_cast<int>(p)});
        ImGui::PopID();
    }
}

} // namespace

double shown_setting_value(const PanelFrame& frame, const engine::render::SettingDecl& decl) {
    const std::optional<double> resolved = frame.plan ? frame.plan->settings.find(decl.name) : std::nullopt;
    if (resolved) return *resolved;
    const std::optional<double> chosen = frame.settings->feature_settings.find(decl.name);
    return chosen ? *chosen : decl.default_for(std::clamp(frame.active_tier, 1, 3));
}

Action setting_action(const engine::render::SettingDecl& decl, double edited) {
    double value = std::clamp(edited, decl.min, decl.max);
    if (decl.type != engine::render::SettingType::Float) value = std::round(value);
    Action action{ActionKind::SetSetting, 0, decl.name};
    action.number = value;
    return action;
}

void feature_settings_section(const PanelFrame& frame, std::vector<Action>& out) {
    using engine::render::SettingType;
    const std::vector<engine::render::SettingDecl>& decls = frame.settings->setting_decls;
    if (decls.empty() || !ImGui::CollapsingHeader("Feature settings")) return;
    for (const engine::render::SettingDecl& decl : decls) {
        ImGui::PushID(decl.name.c_str());
        const double now = shown_setting_value(frame, decl);
        switch (decl.type) {
            case SettingType::Bool: {
                bool on = now != 0.0;
                if (ImGui::Checkbox(decl.name.c_str(), &on)) out.push_back(setting_action(decl, on ? 1.0 : 0.0));
                break;
            }
            case SettingType::Int: {
                int value = static_cast<int>(std::lround(now));
                if (ImGui::SliderInt(decl.name.c_str(), &value, static_cast<int>(decl.min),
                                     static_cast<int>(decl.max))) {
                    out.push_back(setting_action(decl, value));
                }
                break;
            }
            case SettingType::Float: {
                float value = static_cast<float>(now);
                if (ImGui::SliderFloat(decl.name.c_str(), &value, static_cast<float>(decl.min),
                                       static_cast<float>(decl.max))) {
                    out.push_back(setting_action(decl, value));
                }
                break;
            }
        }
        if (!decl.description.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", decl.description.c_str());
        if (frame.settings->feature_settings.has(decl.name)) {
            ImGui::SameLine();
            if (ImGui::SmallButton("tier's")) out.push_back({ActionKind::ResetSetting, 0, decl.name});
        }
        ImGui::PopID();
    }
}

namespace {

// In the editor's columns: the panel's rectangle, fixed; else where it floats first.
ImGuiWindowFlags place_in_column(const PanelFrame& frame, const editor::PanelRect editor::EditorLayout::*rect,
                                 ImGuiWindowFlags floating) {
    if (frame.layout == nullptr) return floating;
    const editor::PanelRect& r = frame.layout->*rect;
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.width, r.height), ImGuiCond_Always);
    return ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
}

void settings_panel(const PanelFrame& frame, PanelState& state, std::vector<Action>& out) {
    const DemoSettings& s = *frame.settings;
    const engine::render::FramePlan& plan = *frame.plan;
    const ImGuiWindowFlags flags =
        place_in_column(frame, &editor::EditorLayout::demo, ImGuiWindowFlags_AlwaysAutoResize);
    if (!ImGui::Begin("Demo", nullptr, flags)) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginCombo("scene", s.scene.c_str())) {
        for (const std::string& name : frame.scene_names) {
            if (ImGui::Selectable(name.c_str(), name == s.scene)) out.push_back({ActionKind::SetScene, 0, name});
        }
        ImGui::EndCombo();
    }
    ImGui::InputText("file", state.scene_file.data(), state.scene_file.size());
    ImGui::SameLine();
    if (ImGui::Button("open") && state.scene_file[0] != '\0') {
        out.push_back({ActionKind::SetScene, 0, state.scene_file.data()});
    }
    if (s.scene == "manylights") {
        ImGui::SliderInt("lights", &state.lights, 0, 512);
        if (ImGui::IsItemDeactivatedAfterEdit()) out.push_back({ActionKind::SetLights, state.lights});
    }

    ImGui::Separator();
    ImGui::Text("graphics emulation (tier %d)", frame.active_tier);
    for (int tier = 1; tier <= 3; ++tier) {
        const std::string label = "tier " + std::to_string(tier);
        ImGui::SameLine();
        radio(label.c_str(), frame.active_tier == tier, out, {ActionKind::SetTier, tier});
    }
    ImGui::Text("screen-space shadows: %s", plan.screen_space_shadows ? "on" : "off (sampled in the lighting)");
    ImGui::Text("shadow maps: %s", plan.shadow_maps_32bit ? "32-bit where the device has them" : "16-bit");
    ImGui::Text("rendering path");
    ImGui::SameLine();
    radio("use tier", s.path == PathChoice::UseTier, out, {ActionKind::SetPath, static_cast<int>(PathChoice::UseTier)});
    ImGui::SameLine();
    radio("forward", s.path == PathChoice::Forward, out, {ActionKind::SetPath, static_cast<int>(PathChoice::Forward)});
    ImGui::SameLine();
    radio("deferred", s.path == PathChoice::Deferred, out,
          {ActionKind::SetPath, static_cast<int>(PathChoice::Deferred)});
    ImGui::Text("now: %s%s%s", std::string(engine::render::path_name(plan.path)).c_str(),
                plan.path_fallback_reason.empty() ? "" : ", fallback: ", plan.path_fallback_reason.c_str());
    bool hdr = plan.hdr;
    if (ImGui::Checkbox("HDR", &hdr)) out.push_back({ActionKind::SetHdr, hdr ? 1 : 0});
    ImGui::SameLine();
    bool fxaa = s.fxaa;
    if (ImGui::Checkbox("FXAA (deferred)", &fxaa)) out.push_back({ActionKind::ToggleFxaa});
    ImGui::Text("deferred reflections");
    ImGui::SameLine();
    radio("built-in", frame.reflections == DeferredReflections::BuiltIn, out,
          {ActionKind::SetReflections, static_cast<int>(DeferredReflections::BuiltIn)});
    ImGui::SameLine();
    radio("no support", frame.reflections == DeferredReflections::NoSupport, out,
          {ActionKind::SetReflections, static_cast<int>(DeferredReflections::NoSupport)});

    static constexpr std::array<int, 5> kMsaa = {0, 1, 2, 4, 8};
    const std::string msaa_now =
        s.msaa == 0 ? "tier's (" + std::to_string(plan.msaa_samples) + "x)" : std::to_string(s.msaa) + "x";
    if (ImGui::BeginCombo("MSAA (forward)", msaa_now.c_str())) {
        for (const int samples : kMsaa) {
            const std::string label = samples == 0 ? "tier's" : std::to_string(samples) + "x";
            if (ImGui::Selectable(label.c_str(), s.msaa == samples)) out.push_back({ActionKind::SetMsaa, samples});
        }
        ImGui::EndCombo();
    }
    int pixel_lights = s.pixel_lights;
    if (ImGui::SliderInt("pixel lights (0: tier's)", &pixel_lights, 0, 16)) {
        out.push_back({ActionKind::SetPixelLights, pixel_lights});
    }
    ImGui::TextUnformatted("shadows");
    for (const auto choice :
         {engine::render::ShadowSwitch::Scene, engine::render::ShadowSwitch::On, engine::render::ShadowSwitch::Off}) {
        ImGui::SameLine();
        radio(std::string(engine::render::shadow_switch_name(choice)).c_str(), s.shadows == choice, out,
              {ActionKind::SetShadows, static_cast<int>(choice)});
    }
    ImGui::TextUnformatted("lights");
    const int lighting_now = s.lighting ? static_cast<int>(*s.lighting) : -1;
    for (const auto& [label, value] : {std::pair{"tier's", -1}, std::pair{"volumes", 0}, std::pair{"tiled", 1}}) {
        ImGui::SameLine();
        radio(label, lighting_now == value, out, {ActionKind::SetLighting, value});
    }
    ImGui::TextUnformatted("deferred passes");
    const int passes_now = s.deferred_passes ? static_cast<int>(*s.deferred_passes) : -1;
    for (const auto& [label, value] : {std::pair{"tier's", -1}, std::pair{"unity", 0}, std::pair{"fused", 1}}) {
        ImGui::SameLine();
        radio(label, passes_now == value, out, {ActionKind::SetDeferredPasses, value});
    }
    ImGui::TextUnformatted("BRDF");
    for (int brdf = 0; brdf <= 3; ++brdf) {
        ImGui::SameLine();
        const std::string label = brdf == 0 ? "tier's (" + std::to_string(plan.brdf) + ")" : std::to_string(brdf);
        radio(label.c_str(), s.brdf == brdf, out, {ActionKind::SetBrdf, brdf});
    }
    ImGui::TextUnformatted("HDR format");
    const int format_now = s.hdr_format ? static_cast<int>(*s.hdr_format) : -1;
    for (const auto& [label, value] : {std::pair{"tier's", -1}, std::pair{"RGBA16F", 0}, std::pair{"R11G11B10F", 1}}) {
        ImGui::SameLine();
        radio(label, format_now == value, out, {ActionKind::SetHdrFormat, value});
    }
    const std::string view_now(engine::render::debug_view_name(s.view));
    if (ImGui::BeginCombo("view (deferred)", view_now.c_str())) {
        for (int v = 0; v < engine::render::kSceneViewCount; ++v) {
            const DebugView view = static_cast<DebugView>(v);
            const std::string name(engine::render::debug_view_name(view));
            if (ImGui::Selectable(name.c_str(), view == s.view)) out.push_back({ActionKind::SetView, v});
        }
        ImGui::EndCombo();
    }
    ImGui::Checkbox("stats", &state.show_stats);
    ImGui::SameLine();
    ImGui::Checkbox("frame debugger", &state.show_frame_debugger);
    if (!frame.status.empty()) ImGui::TextWrapped("%s", frame.status.c_str());

    probes_section(frame, out);
    feature_settings_section(frame, out);
    ImGui::Separator();
    shader_reload_section(*frame.backend);
    if (ImGui::CollapsingHeader("keys")) {
        for (const KeyHelp& help : key_help()) {
            ImGui::BulletText("%.*s: %.*s", static_cast<int>(help.keys.size()), help.keys.data(),
                              static_cast<int>(help.what.size()), help.what.data());
        }
    }
    ImGui::End();
}

void stats_panel(const PanelFrame& frame) {
    const engine::render::FramePlan& plan = *frame.plan;
    const engine::render::FrameStats& st = plan.stats;
    ImGui::SetNextWindowPos(ImVec2(10, 420), ImGuiCond_FirstUseEver);
    const ImGuiWindowFlags flags =
        place_in_column(frame, &editor::EditorLayout::stats, ImGuiWindowFlags_AlwaysAutoResize);
    if (!ImGui::Begin("Stats", nullptr, flags)) {
        ImGui::End();
        return;
    }
    char gpu[32] = "n/a";
    if (frame.gpu_ms) std::snprintf(gpu, sizeof(gpu), "%.3f ms", *frame.gpu_ms);
    ImGui::Text("frame %.2f ms, CPU %.3f ms, GPU %s", frame.frame_ms, frame.cpu_ms, gpu);
    if (!frame.frame_ms_history.empty()) {
        const auto [lowest, highest] =
            std::minmax_element(frame.frame_ms_history.begin(), frame.frame_ms_history.end());
        char overlay[64];
        std::snprintf(overlay, sizeof(overlay), "%.1f .. %.1f ms", *lowest, *highest);
        ImGui::PlotLines("##frame times", frame.frame_ms_history.data(),
                         static_cast<int>(frame.frame_ms_history.size()), 0, overlay, 0.0f, *highest * 1.2f,
                         ImVec2(360, 60));
    }
    if (frame.last) {
        ImGui::Text("triangles %llu, vertices %llu, SetPass calls %u",
                    static_cast<unsigned long long>(frame.last->triangles),
                    static_cast<unsigned long long>(frame.last->vertices), frame.last->pipeline_binds);
        ImGui::Text("render targets: %.1f MiB", double(frame.last->render_target_bytes) / (1024.0 * 1024.0));
        if (frame.backend) {
            const engine::vulkan::BackendStats held = frame.backend->stats();
            constexpr double kMiB = 1024.0 * 1024.0;
            ImGui::Text("memory: resident %.1f MiB, device %.1f MiB in %lld allocations (%.1f MiB used)",
                        double(frame.resident_bytes) / kMiB, double(held.device_bytes) / kMiB,
                        static_cast<long long>(held.device_allocations), double(held.device_used_bytes) / kMiB);
            ImGui::Text("device budget: %.0f MiB, %.1f MiB used%s", double(held.budget_bytes) / kMiB,
                        double(held.budget_usage_bytes) / kMiB,
                        held.budget_from_extension ? "" : " (no VK_EXT_memory_budget: heap size)");
        }
        for (const engine::vulkan::PassTime& pass : frame.last->gpu_pass_ms) {
            ImGui::BulletText("GPU %s: %.3f ms", pass.name.c_str(), pass.ms);
        }
    }
    ImGui::Text("draw calls: %zu", plan.draw_call_count());
    for (const auto& [pass, count] : draw_calls_by_pass(plan)) {
        ImGui::BulletText("%.*s: %d", static_cast<int>(pass.size()), pass.data(), count);
    }
    ImGui::Text("batches %u merging %u objects", st.batches, st.batched_objects);
    ImGui::Text("visible objects %u of %u: gbuffer %u, forward %u, forward-only opaque %u, transparent %u",
                st.visible_objects, st.renderables, st.gbuffer_objects, st.forward_objects, st.forward_opaque_objects,
                st.transparent_objects);
    ImGui::Text("lights %u: directional %u, point %u, spot %u (%u volume batches)", st.visible_lights,
                st.directional_lights, st.point_lights, st.spot_lights, st.light_volume_batches);
    if (plan.path == RenderingPath::Deferred) {
        const engine::vulkan::GBufferInfo gbuffer = frame.backend->gbuffer_info(plan.hdr, plan.hdr_format);
        const double bytes =
            double(gbuffer.bits_per_pixel) / 8.0 * frame.backend->output_width() * frame.backend->output_height();
        ImGui::Text("G-buffer: %d bits per pixel, %.1f MiB at %ux%u", gbuffer.bits_per_pixel, bytes / (1024.0 * 1024.0),
                    frame.backend->output_width(), frame.backend->output_height());
        for (std::size_t i = 0; i < gbuffer.targets.size(); ++i) {
            ImGui::BulletText("%s: %s", i < 4 ? ("RT" + std::to_string(i)).c_str() : "depth",
                              gbuffer.targets[i].c_str());
        }
    } else {
        ImGui::TextDisabled("G-buffer: none (forward)");
    }
    ImGui::End();
}

void frame_debugger(const PanelFrame& frame, PanelState& state, std::vector<Action>& out) {
    const engine::render::FramePlan& plan = *frame.plan;
    // Against the right edge, out of the way of the Demo and Stats panels on the left.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(std::max(10.0f, display.x - 430.0f), 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(420, std::min(400.0f, std::max(100.0f, display.y - 20.0f))),
                             ImGuiCond_FirstUseEver);
    const ImGuiWindowFlags flags = place_in_column(frame, &editor::EditorLayout::frame_debugger, 0);
    if (!ImGui::Begin("Frame debugger", nullptr, flags)) {
        ImGui::End();
        return;
    }
    if (plan.path == RenderingPath::Deferred) {
        ImGui::Text("show G-buffer target:");
        ImGui::SameLine();
        radio("off", frame.settings->view == DebugView::Shaded, out,
              {ActionKind::SetView, static_cast<int>(DebugView::Shaded)});
        for (const bool alpha : {false, true}) {
            for (int target = 0; target < 4; ++target) {
                const DebugView view = engine::render::gbuffer_target_view(target, alpha);
                const std::string label = "RT" + std::to_string(target) + (alpha ? " A" : " RGB");
                if (target > 0) ImGui::SameLine();
                radio(label.c_str(), frame.settings->view == view, out, {ActionKind::SetView, static_cast<int>(view)});
            }
        }
    }
    // Unity's frame debugger: the frame rendered up to the chosen event (the list shows what was
    // rendered, so the slider's range is the events of the whole frame, kept from the last one).
    bool cut = frame.settings->until_event >= 0;
    if (!cut) state.whole_frame_events = static_cast<int>(plan.draw_call_count());
    if (ImGui::Checkbox("render up to event", &cut)) {
        out.push_back({ActionKind::SetUntilEvent, cut ? std::max(0, state.whole_frame_events - 1) : -1});
    }
    if (cut && state.whole_frame_events > 0) {
        int event = frame.settings->until_event;
        if (ImGui::SliderInt("event", &event, 0, state.whole_frame_events - 1)) {
            out.push_back({ActionKind::SetUntilEvent, event});
        }
    }
    int index = 0;
    for (const engine::render::PassPlan& pass : plan.passes) {
        const std::string header = std::string(engine::render::pass_name(pass.id)) + " (" +
                                   std::to_string(pass.draws.size()) + ")##" + std::to_string(index);
        if (!ImGui::TreeNode(header.c_str())) {
            index += static_cast<int>(pass.draws.size());
            continue;
        }
        for (const engine::render::DrawCommand& draw : pass.draws) {
            const FrameEvent e = describe_draw(pass, draw);
            char label[160];
            std::snprintf(label, sizeof(label), "#%d %.*s %u, material %u, x%u##e%d", index,
                          static_cast<int>(e.mesh.size()), e.mesh.data(), e.mesh_id, e.material, e.instances, index);
            if (ImGui::Selectable(label, state.selected_event == index)) state.selected_event = index;
            if (state.selected_event == index) {
                ImGui::Indent();
                ImGui::Text("objects merged: %u", e.batched_objects);
                if (e.light != engine::render::kNoLight) ImGui::Text("light %u", e.light);
                // A deferred probe box: its probe is its instance's material (Unity's event
                // shows the probe's cube map; here a button shows it in place of the image).
                if (pass.id == engine::render::PassId::Reflections &&
                    draw.mesh != engine::render::kFullscreenTriangle && draw.first_instance < plan.instances.size()) {
                    const std::uint32_t probe = plan.objects[plan.instances[draw.first_instance]].material;
                    ImGui::Text("reflection probe %u", probe);
                    ImGui::SameLine();
                    if (ImGui::SmallButton("show its cube map")) {
                        out.push_back({ActionKind::ShowProbe, static_cast<int>(probe)});
                    }
                }
                ImGui::Text("not batched with the previous: %.*s", static_cast<int>(e.break_reason.size()),
                            e.break_reason.data());
                ImGui::Unindent();
            }
            ++index;
        }
        ImGui::TreePop();
    }
    ImGui::End();
}

} // namespace

std::vector<Action> draw_panels(const PanelFrame& frame, PanelState& state) {
    std::vector<Action> actions;
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    settings_panel(frame, state, actions);
    if (state.show_stats) stats_panel(frame);
    if (state.show_frame_debugger) frame_debugger(frame, state, actions);
    return actions;
}

} // namespace game
