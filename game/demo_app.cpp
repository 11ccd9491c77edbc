#include "demo_app.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <unistd.h> // sysconf

#include <imgui.h>

#include "builtin_scenes.hpp"
#include "demo_controls.hpp"
#include "demo_panel.hpp"
#include "editor/edit_script.hpp"
#include "editor/editor_panels.hpp"
#include "engine/core/error.hpp"
#include "engine/platform/window.hpp"
#include "engine/render/batching.hpp"
#include "engine/render/frame_debugger.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"
#include "engine/vulkan/probe_renderer.hpp"
#include "fly_camera.hpp"
#include "frame_report.hpp"

namespace game {
namespace {

using Clock = std::chrono::steady_clock;

// The process's resident memory (Linux's /proc/self/statm), 0 where it cannot be read.
std::uint64_t resident_memory_kib() {
    std::FILE* statm = std::fopen("/proc/self/statm", "r");
    if (!statm) return 0;
    unsigned long long pages = 0, resident = 0;
    const int read = std::fscanf(statm, "%llu %llu", &pages, &resident);
    std::fclose(statm);
    return read == 2 ? resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE)) / 1024 : 0;
}

// The most resident memory the process has had (/proc/self/status's VmHWM), 0 where it cannot be
// read: what the memory targets measure (on lavapipe the peak comes in the first frames, while
// their pipelines are compiled).
std::uint64_t peak_resident_memory_kib() {
    std::FILE* status = std::fopen("/proc/self/status", "r");
    if (!status) return 0;
    char line[256];
    unsigned long long kib = 0;
    while (std::fgets(line, sizeof line, status)) {
        if (std::sscanf(line, "VmHWM: %llu kB", &kib) == 1) break;
    }
    std::fclose(status);
    return kib;
}

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Writes the report whole or not at all: a temporary file renamed into place.
void write_report(const std::string& path, const nlohmann::json& report) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary);
        out << report.dump(2) << '\n';
        if (!out) {
            std::remove(temporary.c_str());
            throw engine::Error("--report " + path, "cannot write the file");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw engine::Error("--report " + path, "cannot move the finished report into place");
    }
}

// Shader hot reload's failures go to stderr, once per new message (the panel shows them too).
void print_new_shader_reload_error(const engine::vulkan::Backend& backend, std::string& shown) {
    const std::string& error = backend.shader_reload_status().error;
    if (error == shown) return;
    shown = error;
    if (!error.empty())
        std::fprintf(stderr, "demo: shader reload failed, the last good shaders stay:\n%s\n", error.c_str());
}

// The ImGui context of a windowed run; made before the Backend and destroyed after it, which
// shuts its ImGui backends down first. No imgui.ini: runs write nothing into the working folder.
struct ImGuiContextGuard {
    ImGuiContextGuard() {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::StyleColorsDark();
    }
    ~ImGuiContextGuard() { ImGui::DestroyContext(); }
    ImGuiContextGuard(const ImGuiContextGuard&) = delete;
    ImGuiContextGuard& operator=(const ImGuiContextGuard&) = delete;
};

FlyInput fly_input(const engine::platform::InputFrame& input, bool ui_has_mouse, bool ui_has_keyboard) {
    using engine::platform::Key;
    FlyInput fly;
    // As in Unity's scene view, the keys fly only while the right button is held: W, E and R
    // alone are the editor's.
    if (!ui_has_keyboard && input.right_button) {
        fly.forward = input.is_held(Key::W);
        fly.back = input.is_held(Key::S);
        fly.left = input.is_held(Key::A);
        fly.right = input.is_held(Key::D);
        fly.down = input.is_held(Key::Q);
        fly.up = input.is_held(Key::E);
        fly.fast = input.is_held(Key::LeftShift) || input.is_held(Key::RightShift);
    }
    if (!ui_has_mouse) {
        fly.look = input.right_button;
        fly.mouse_dx = static_cast<float>(input.cursor_dx);
        fly.mouse_dy = static_cast<float>(input.cursor_dy);
        fly.scroll = static_cast<float>(input.scroll);
    }
    return fly;
}

// Once on the device, the world's CPU copies go: nothing in the demo reads a texture's pixels
// again (a scene reload decodes the file anew; shader reload and the probes' captures use what
// the GPU holds), and only dynamic batching reads vertices, of small meshes, which
// release_uploaded_meshes keeps. Each texture goes as soon as it is up, so the largest is the
// only one held twice.
void upload_world(engine::vulkan::Backend& backend, SceneWorld& world, bool keep_cpu_copies) {
    backend.upload_meshes(world.meshes);
    if (keep_cpu_copies) {
        // An edited world: picking reads the triangles, save writes the vertices and pixels.
        backend.upload_textures(world.textures.all());
        return;
    }
    engine::render::release_uploaded_meshes(world.meshes);
    backend.upload_textures(world.textures.all(), [&world](std::size_t texture) {
        world.textures.release_pixels(engine::scene::TextureHandle{static_cast<std::uint32_t>(texture)});
    });
}

void add_pass_sample(ReportContext& context, const std::string& name, double ms) {
    auto found = std::find_if(context.gpu_pass_ms.begin(), context.gpu_pass_ms.end(),
                              [&](const auto& entry) { return entry.first == name; });
    if (found == context.gpu_pass_ms.end()) found = context.gpu_pass_ms.insert(found, {name, {}});
    found->second.push_back(ms);
}

std::string screenshot_path(const DemoOptions& options, const std::string& scene, int frame) {
    std::string name = scene;
    for (char& c : name) {
        if (c == '/' || c == '\\' || c == '.' || c == ' ') c = '_';
    }
    return options.screenshot_dir + "/demo-" + name + "-" + std::to_string(frame) + ".png";
}

} // namespace

DemoRun run_demo(const DemoOptions& options, const std::vector<ScriptedAction>& actions) {
    DemoSettings settings = settings_from(options);
    const std::vector<ScriptedKey> script = parse_script(options.script);
    const std::vector<editor::ScriptedEdit> edits =
        options.edit.empty() ? std::vector<editor::ScriptedEdit>{} : editor::load_edit_script(options.edit);
    // The editor: a window with the panel is one, and --edit drives one headless.
    const bool editing =
        !options.edit.empty() || (!(options.headless || !engine::platform::display_available()) && options.ui);
    if (std::error_code error; !std::filesystem::is_directory(options.screenshot_dir, error)) {
        throw engine::Error("--screenshot-dir " + options.screenshot_dir, "not a folder (F12 writes its PNGs there)");
    }
    std::unique_ptr<SceneWorld> world = open_scene(settings.scene, {.lights = settings.lights});
    const bool headless = options.headless || !engine::platform::display_available();

    std::unique_ptr<engine::platform::Window> window;
    if (!headless)
        window = std::make_unique<engine::platform::Window>("deferred-engine demo",
                                                            engine::platform::Extent{options.width, options.height});
    std::optional<ImGuiContextGuard> imgui;
    if (window && options.ui) imgui.emplace();

    engine::vulkan::BackendOptions backend_options;
    backend_options.validation = options.validation;
    backend_options.device_preference = options.device;
    backend_options.window = window.get();
    backend_options.width = options.width;
    backend_options.height = options.height;
    backend_options.vsync = options.vsync;
    engine::vulkan::Backend backend(backend_options);
    // Windowed runs watch the GLSL sources: a saved shader is swapped in on the next frame.
    std::string shown_reload_error;
    if (window) {
        try {
            backend.watch_shaders(engine::vulkan::default_shader_source_dir());
        } catch (const engine::Error& error) {
            std::fprintf(stderr, "demo: shader hot reload is off: %s\n", error.what());
        }
    }
    if (imgui) backend.enable_ui();
    upload_world(backend, *world, editing);
    std::unique_ptr<editor::SceneEditor> scene_editor;
    if (editing) scene_editor = std::make_unique<editor::SceneEditor>(*world);

    engine::render::PlanRequest request;
    request.batching.instancing = options.instancing;
    request.batching.dynamic_batching = options.dynamic_batching;
    engine::render::FramePlanner planner;
    engine::vulkan::ProbeRenderer probe_updater;
    FlyCamera fly = fly_camera_from(world->registry.get<engine::scene::Transform>(world->camera));

    const int frame_count = options.frames > 0 ? options.frames : (headless ? 1 : INT_MAX);
    const bool want_image = headless || !options.screenshot.empty();
    ReportContext context;
    context.gpu_timestamps = backend.gpu_timestamps();
    engine::render::FramePlan plan;
    const engine::render::DeviceCaps device_caps = backend.device_caps();
    const std::vector<std::string> scene_names = builtin_scene_names();
    // Rebuilt from the settings when a switch changes them, not every frame.
    engine::render::QualitySettings quality = make_quality(settings, device_caps);
    FrameState now;
    PanelState panel_state;
    editor::EditorPanelState editor_panel_state;
    std::vector<nlohmann::json> window_input; // this frame's scripted clicks and keys
    panel_state.lights = settings.lights;
    std::string status;
    std::vector<Action> pending; // from the panel: applied at the start of the next frame
    std::optional<double> gpu_ms;
    double last_frame_ms = 0.0, last_cpu_ms = 0.0;
    engine::vulkan::FrameResult last_result;
    FrameTimeHistory frame_times;
    bool captured_last = false;
    bool quit = false;
    Clock::time_point previous_frame = Clock::now();
    // A long headless run says how far it is, on stderr, at most once a second.
    const Clock::time_point run_started = previous_frame;
    Clock::time_point last_progress = run_started;

    // What went wrong during the run: on stderr, in the panel and in the report's actions.
    const auto report_error = [&](const engine::Error& error, int frame) {
        status = error.what();
        context.actions.push_back({{"frame", frame}, {"error", status}});
        std::fprintf(stderr, "demo: %s\n", error.what());
    };
    // Every switch goes through here, whatever produced it: a key, the panel or the script.
    bool screenshot_requested = false;
    const auto handle = [&](const Action& action, int frame) {
        const DemoSettings before = settings;
        try {
            const Effect effect = apply(settings, action, now);
            quality = make_quality(settings, device_caps);
            if (effect.reload_scene) {
                std::unique_ptr<SceneWorld> next = open_scene(settings.scene, {.lights = settings.lights});
                backend.release_scene();
                world = std::move(next);
                upload_world(backend, *world, editing);
                if (editing) scene_editor = std::make_unique<editor::SceneEditor>(*world);
                fly = fly_camera_from(world->registry.get<engine::scene::Transform>(world->camera));
                plan = {}; // it named the old world's meshes
                probe_updater.reset();
            }
            if (effect.recapture_probe) probe_updater.request_capture(*effect.recapture_probe);
            screenshot_requested |= effect.screenshot;
            quit |= effect.quit;
            status = effect.summary;
            context.actions.push_back({{"frame", frame}, {"action", effect.summary}});
        } catch (const engine::Error& error) {
            // Bad input from the panel (a file that does not load, ...): said, not fatal.
            settings = before;
            quality = make_quality(settings, device_caps);
            report_error(error, frame);
        }
    };

    for (int frame = 0; frame < frame_count && !quit; ++frame) {
        bool ui_has_mouse = false, ui_has_keyboard = false;
        engine::platform::InputFrame input;
        if (window) {
            window->poll_events();
            if (window->should_close()) break;
            input = window->take_input();
            if (imgui && settings.panel) {
                ui_has_mouse = ImGui::GetIO().WantCaptureMouse;
                ui_has_keyboard = ImGui::GetIO().WantCaptureKeyboard;
            }
        }
        for (const Action& action : pending) handle(action, frame);
        pending.clear();
        if (!ui_has_keyboard) {
            for (const engine::platform::Key key : input.pressed) {
                if (const std::optional<Action> action = key_action(key)) handle(*action, frame);
            }
        }
        for (const ScriptedKey& scripted : script) {
            if (scripted.frame != frame) continue;
            if (const std::optional<Action> action = key_action(scripted.key)) handle(*action, frame);
        }
        for (const ScriptedAction& scripted : actions) {
            if (scripted.frame == frame) handle(scripted.action, frame);
        }
        if (quit) break;
        if (scene_editor) {
            // This frame's edits, on the world as the last frame left it (picking reads its transforms).
            engine::scene::update_world_transforms(world->registry);
            const glm::vec2 view_size(window ? window->framebuffer_size().width : backend.output_width(),
                                      window ? window->framebuffer_size().height : backend.output_height());
            for (const editor::ScriptedEdit& edit : edits) {
                if (edit.frame != frame) continue;
                const std::string op = edit.command["op"].get<std::string>();
                if (op == "capture") {
                    probe_updater.request_capture(-1);
                    scene_editor->mark_probes_captured();
                    context.edits.push_back({{"frame", frame}, {"command", edit.command}, {"applied", true}});
                    continue;
                }
                if ((op == "click" || op == "key") && imgui && settings.panel) {
                    window_input.push_back(edit.command); // at the UI frame below, through the panels
                    continue;
                }
                const editor::EditResult result = editor::run_edit(*scene_editor, *world, edit.command, view_size);
                nlohmann::json entry = {{"frame", frame}, {"command", edit.command}, {"applied", result.applied}};
                if (!result.applied) {
                    entry["reason"] = result.reason;
                    std::fprintf(stderr, "demo: edit %s refused: %s\n", edit.command.dump().c_str(),
                                 result.reason.c_str());
                }
                context.edits.push_back(entry);
            }
            backend.upload_meshes(world->meshes); // what create() added
        }

        const Clock::time_point started = Clock::now();
        const float seconds = std::chrono::duration<float>(started - previous_frame).count();
        previous_frame = started;
        auto& camera_transform = world->registry.get<engine::scene::Transform>(world->camera);
        if (window) {
            update_fly_camera(fly, fly_input(input, ui_has_mouse, ui_has_keyboard), seconds);
            apply_fly_camera(fly, camera_transform);
        }
        engine::scene::update_world_transforms(world->registry);
        const std::uint32_t window_width = window ? window->framebuffer_size().width : backend.output_width();
        const std::uint32_t window_height = window ? window->framebuffer_size().height : backend.output_height();
        if (window_width == 0 || window_height == 0) {
            window->wait_events(); // minimised: wait instead of spinning
            continue;
        }
        // The editor's columns beside the view, which renders at the size left to it.
        const bool columns = imgui && scene_editor;
        const editor::EditorLayout layout = editor::editor_layout(
            static_cast<float>(window_width), static_cast<float>(window_height), columns && settings.panel);
        const std::uint32_t width = columns ? static_cast<std::uint32_t>(layout.view.width) : window_width;
        const std::uint32_t height = columns ? static_cast<std::uint32_t>(layout.view.height) : window_height;
        request.camera = world->camera;
        request.environment = world->environment;
        request.aspect = static_cast<float>(width) / static_cast<float>(height);
        request.view =
            engine::render::resolve_view_settings(quality, world->registry.get<engine::scene::Camera>(world->camera),
                                                  make_overrides(settings), settings.setting_decls);
        request.view.debug_view = settings.view; // view settings the plan carries to the backend
        request.view.fxaa = settings.fxaa;
        request.view.shown_probe = settings.shown_probe;
        request.view.shown_probe_mip = static_cast<std::uint32_t>(settings.shown_probe_mip);
        // Reflection probes first: the frame samples what they captured.
        const engine::vulkan::ProbeUpdateStats probes =
            probe_updater.update(world->registry, world->materials, world->meshes, request, backend);
        if (probes.faces > 0 || probes.prefilters > 0) {
            context.probe_updates.push_back(
                {{"frame", frame}, {"faces", probes.faces}, {"prefilters", probes.prefilters}, {"ms", probes.ms}});
        }
        planner.plan(world->registry, world->materials, world->meshes, request, plan);
        // The frame debugger's cut: what is rendered (and reported) is the frame up to that event.
        if (settings.until_event >= 0) {
            plan = engine::render::plan_until_event(plan, static_cast<std::size_t>(settings.until_event));
        }
        now = {plan.path, plan.hdr, request.view.deferred_reflections};
        const double plan_ms = ms_since(started);

        const bool draw_ui = imgui && settings.panel;
        if (draw_ui) {
            backend.begin_ui_frame();
            if (scene_editor) {
                editor::release_window_input(editor_panel_state);
                for (const nlohmann::json& command : window_input) {
                    const std::string problem = editor::inject_window_input(editor_panel_state, command);
                    nlohmann::json entry = {{"frame", frame}, {"command", command}, {"applied", problem.empty()}};
                    if (!problem.empty()) entry["reason"] = problem;
                    context.edits.push_back(entry);
                }
            }
            window_input.clear();
            ImGui::NewFrame();
            PanelFrame shown;
            shown.settings = &settings;
            shown.plan = &plan;
            shown.backend = &backend;
            shown.active_tier = quality.active_tier();
            shown.reflections = request.view.deferred_reflections;
            shown.cpu_ms = last_cpu_ms;
            shown.frame_ms = last_frame_ms;
            shown.gpu_ms = gpu_ms;
            shown.last = &last_result;
            shown.resident_bytes = resident_memory_kib() * 1024;
            shown.frame_ms_history = frame_times.oldest_first();
            shown.status = status;
            shown.scene_names = scene_names;
            if (columns) shown.layout = &layout;
            pending = draw_panels(shown, panel_state);
            if (columns) {
                editor::draw_editor_panels(*scene_editor, *world, layout, editor_panel_state, context.edits);
                if (editor_panel_state.capture_requested) {
                    editor_panel_state.capture_requested = false;
                    probe_updater.request_capture(-1);
                    scene_editor->mark_probes_captured();
                }
            }
            ImGui::Render();
        }

        const bool last = frame + 1 == frame_count;
        const bool capture = (last && want_image) || screenshot_requested;
        engine::vulkan::FrameRequest frame_request{
            .capture = capture, .draw_ui = draw_ui, .ui_in_capture = options.ui_in_screenshot};
        if (columns && settings.panel) {
            frame_request.view_rect = {static_cast<std::uint32_t>(layout.view.x),
                                       static_cast<std::uint32_t>(layout.view.y), width, height};
        }
        const engine::vulkan::FrameResult result = backend.render(plan, frame_request);
        print_new_shader_reload_error(backend, shown_reload_error);
        if (!result.rendered) continue;
        last_result = result;
        gpu_ms = result.gpu_ms;
        if (gpu_ms) context.gpu_frame_ms.push_back(*gpu_ms);
        for (const engine::vulkan::PassTime& pass : result.gpu_pass_ms) add_pass_sample(context, pass.name, pass.ms);
        if (screenshot_requested) {
            screenshot_requested = false;
            const std::string path = screenshot_path(options, world->name, frame);
            try {
                engine::assets::write_png(path, backend.captured());
                std::printf("demo: F12 wrote %s (%ux%u)\n", path.c_str(), backend.captured().width,
                            backend.captured().height);
                status = "screenshot: " + path;
            } catch (const engine::Error& error) {
                report_error(error, frame); // a full disk or a folder removed mid-run: the demo goes on
            }
        }
        captured_last = last && want_image;
        if (last) backend.wait_idle(); // the last frame's time includes finishing its GPU work
        last_cpu_ms = plan_ms + result.cpu_record_ms;
        last_frame_ms = ms_since(started);
        context.cpu_frame_ms.push_back(last_cpu_ms);
        context.frame_ms.push_back(last_frame_ms);
        frame_times.push(static_cast<float>(last_frame_ms));
        if (options.resource_sample_every > 0 && (frame + 1) % options.resource_sample_every == 0) {
            const engine::vulkan::BackendStats held = backend.stats();
            context.resources.push_back({{"frame", frame + 1},
                                         {"residentKiB", resident_memory_kib()},
                                         {"buffers", held.buffers},
                                         {"images", held.images},
                                         {"pipelines", held.pipelines},
                                         {"descriptorSets", held.descriptor_sets},
                                         {"deviceAllocations", held.device_allocations},
                                         {"retired", held.retired}});
        }
        if (headless && !last && Clock::now() - last_progress >= std::chrono::seconds(1)) {
            last_progress = Clock::now();
            std::fprintf(stderr, "demo: frame %d of %d, %.1f ms/frame\n", frame + 1, frame_count,
                         ms_since(run_started) / (frame + 1));
        }
    }
    if (want_image && !captured_last && !plan.passes.empty()) {
        backend.render(plan, {.capture = true}); // a window closed early: capture what it showed
    }
    backend.wait_idle();

    DemoRun run;
    run.validation_errors = backend.validation_errors();
    context.scene = world->name;
    context.tier = quality.active_tier();
    context.instancing = options.instancing;
    if (plan.path == engine::render::RenderingPath::Deferred) {
        const engine::vulkan::GBufferInfo gbuffer = backend.gbuffer_info(plan.hdr, plan.hdr_format);
        context.gbuffer_targets = gbuffer.targets;
        context.gbuffer_bits_per_pixel = gbuffer.bits_per_pixel;
    }
    context.view = std::string(engine::render::debug_view_name(plan.debug_view));
    context.until_event = settings.until_event;
    context.width = backend.output_width();
    context.height = backend.output_height();
    const engine::vulkan::DeviceIdentity device = backend.device_identity();
    context.device = device.name;
    context.device_type = device.type;
    context.device_driver = device.driver;
    context.device_vulkan_version = device.vulkan_version;
    context.device_profile = backend.device_profile();
    const engine::vulkan::DeviceLimits limits = backend.device_limits();
    context.device_limits = {{"minUniformBufferOffsetAlignment", limits.min_uniform_buffer_offset_alignment},
                             {"maxMemoryAllocationCount", limits.max_memory_allocation_count},
                             {"maxPushConstantsSize", limits.max_push_constants_size},
                             {"maxImageDimension2D", limits.max_image_dimension_2d},
                             {"timestampValidBits", limits.timestamp_valid_bits},
                             {"msaaSamples", limits.msaa_samples},
                             {"hostVisibleDeviceLocal", limits.host_visible_device_local},
                             {"depthStencilFormat", limits.depth_stencil_format}};
    context.validation_errors = run.validation_errors;
    context.validation_warnings = backend.validation_warnings();
    context.validation_enabled = backend.validation_enabled();
    context.triangles = last_result.triangles;
    context.vertices = last_result.vertices;
    context.set_pass_calls = last_result.pipeline_binds;
    context.render_target_bytes = last_result.render_target_bytes;
    context.resident_bytes = resident_memory_kib() * 1024;
    context.peak_resident_bytes = peak_resident_memory_kib() * 1024;
    const engine::vulkan::BackendStats held = backend.stats();
    context.device_bytes = held.device_bytes;
    context.device_allocations = held.device_allocations;
    context.device_used_bytes = held.device_used_bytes;
    context.budget_bytes = held.budget_bytes;
    context.budget_usage_bytes = held.budget_usage_bytes;
    context.budget_from_extension = held.budget_from_extension;
    context.drawn_depth_views = last_result.drawn_depth_views;
    context.setting_decls = settings.setting_decls;
    context.editing = editing;
    if (scene_editor && !scene_editor->selected().is_null()) context.selection = scene_editor->selected_name();
    if (scene_editor) {
        for (const engine::ecs::Entity probe : scene_editor->stale_probes()) {
            const auto* name = world->registry.try_get<engine::scene::Name>(probe);
            context.stale_probes.push_back(name ? name->text : std::string());
        }
    }
    run.report = make_frame_report(plan, context);
    run.plan = plan;
    if (want_image) run.image = backend.captured();

    std::string wrote;
    if (!options.screenshot.empty() && !run.image.pixels.empty()) {
        engine::assets::write_png(options.screenshot, run.image);
        wrote = "; wrote " + options.screenshot;
    }
    if (!options.report.empty()) {
        write_report(options.report, run.report);
        wrote += (wrote.empty() ? "; wrote " : " and ") + options.report;
    }
    // The run's one line on stdout.
    const nlohmann::json& gpu_median = run.report["timings"]["gpuFrameMs"];
    char gpu_summary[32] = "n/a";
    if (gpu_median.is_number()) std::snprintf(gpu_summary, sizeof(gpu_summary), "%.2f ms", gpu_median.get<double>());
    std::printf(
        "demo: %s, %s %s, %ux%u, %zu frames, median %.2f ms/frame (cpu %.3f ms, gpu %s), %zu draw calls, %u "
        "validation errors%s\n",
        world->name.c_str(), run.report["path"].get<std::string>().c_str(), plan.hdr ? "HDR" : "LDR", context.width,
        context.height, context.frame_ms.size(), median_after_first(context.frame_ms),
        median_after_first(context.cpu_frame_ms), gpu_summary, plan.draw_call_count(), run.validation_errors,
        wrote.c_str());
    return run;
}

} // namespace game
