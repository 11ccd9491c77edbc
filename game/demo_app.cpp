#include "demo_app.hpp"

#include <chrono>
#include <climits>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>

#include "builtin_scenes.hpp"
#include "engine/core/error.hpp"
#include "engine/platform/window.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"
#include "frame_report.hpp"

namespace game {
namespace {

using Clock = std::chrono::steady_clock;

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

} // namespace

DemoRun run_demo(const DemoOptions& options) {
    std::unique_ptr<SceneWorld> world = open_scene(options.scene, {.lights = options.lights});
    const bool headless = options.headless || !engine::platform::display_available();

    std::unique_ptr<engine::platform::Window> window;
    if (!headless)
        window = std::make_unique<engine::platform::Window>("deferred-engine demo: " + world->name,
                                                            engine::platform::Extent{options.width, options.height});

    engine::vulkan::BackendOptions backend_options;
    backend_options.validation = options.validation;
    backend_options.device_preference = options.device;
    backend_options.window = window.get();
    backend_options.width = options.width;
    backend_options.height = options.height;
    backend_options.vsync = options.vsync;
    const std::optional<engine::vulkan::DebugView> view = engine::vulkan::parse_debug_view(options.view);
    if (!view)
        throw engine::Error("--view " + options.view,
                            "not a view (shaded, albedo, specular, smoothness, "
                            "normal, emission, depth, light-overdraw)");
    backend_options.debug_view = *view;
    backend_options.fxaa = options.fxaa;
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
    backend.upload_meshes(world->meshes);
    backend.upload_textures(world->textures.all());

    // Graphics settings: the device picks the default tier; --tier emulates another one.
    engine::render::QualitySettings quality(backend.device_caps());
    if (options.tier != 0) quality.emulate(options.tier);
    if (options.pixel_lights > 0) quality.tier(quality.active_tier()).pixel_light_count = options.pixel_lights;
    if (options.msaa > 0) quality.tier(quality.active_tier()).msaa_samples = options.msaa;
    engine::render::ViewOverrides overrides;
    if (options.path == PathChoice::Forward) overrides.path = engine::render::RenderingPath::Forward;
    if (options.path == PathChoice::Deferred) overrides.path = engine::render::RenderingPath::Deferred;
    overrides.hdr = options.hdr;

    engine::render::PlanRequest request;
    request.camera = world->camera;
    request.batching.instancing = options.instancing;
    request.batching.dynamic_batching = options.dynamic_batching;
    request.environment = world->environment;
    engine::render::FramePlanner planner;

    const int frame_count = options.frames > 0 ? options.frames : (headless ? 1 : INT_MAX);
    const bool want_image = headless || !options.screenshot.empty();
    ReportContext context;
    engine::render::FramePlan plan;
    bool captured_last = false;
    for (int frame = 0; frame < frame_count; ++frame) {
        if (window) {
            window->poll_events();
            if (window->should_close()) break;
        }
        const Clock::time_point started = Clock::now();
        engine::scene::update_world_transforms(world->registry);
        const std::uint32_t width = window ? window->framebuffer_size().width : backend.output_width();
        const std::uint32_t height = window ? window->framebuffer_size().height : backend.output_height();
        if (width == 0 || height == 0) {
            window->wait_events(); // minimised: wait instead of spinning
            continue;
        }
        request.aspect = static_cast<float>(width) / static_cast<float>(height);
        request.view = engine::render::resolve_view_settings(
            quality, world->registry.get<engine::scene::Camera>(world->camera), overrides);
        planner.plan(world->registry, world->materials, world->meshes, request, plan);
        const double plan_ms = ms_since(started);
        const bool last = frame + 1 == frame_count;
        const engine::vulkan::FrameResult result = backend.render(plan, {.capture = last && want_image});
        print_new_shader_reload_error(backend, shown_reload_error);
        if (!result.rendered) continue;
        captured_last = last && want_image;
        if (last) backend.wait_idle(); // the last frame's time includes finishing its GPU work
        context.cpu_frame_ms.push_back(plan_ms + result.cpu_record_ms);
        context.frame_ms.push_back(ms_since(started));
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
        const engine::vulkan::GBufferInfo gbuffer = backend.gbuffer_info(plan.hdr);
        context.gbuffer_targets = gbuffer.targets;
        context.gbuffer_bits_per_pixel = gbuffer.bits_per_pixel;
    }
    context.view = options.view;
    context.width = backend.output_width();
    context.height = backend.output_height();
    context.device = backend.device_name();
    context.validation_errors = run.validation_errors;
    context.validation_enabled = backend.validation_enabled();
    run.report = make_frame_report(plan, context);
    if (want_image) run.image = backend.captured();

    if (!options.screenshot.empty() && !run.image.pixels.empty()) {
        engine::assets::write_png(options.screenshot, run.image);
        std::printf("demo: wrote %s (%ux%u, %s, %s)\n", options.screenshot.c_str(), run.image.width, run.image.height,
                    run.report["path"].get<std::string>().c_str(), plan.hdr ? "HDR" : "LDR");
    }
    if (!options.report.empty()) write_report(options.report, run.report);
    std::printf(
        "demo: %s, %s %s, %zu frames, median %.2f ms/frame (cpu %.3f ms), %zu draw calls, %u validation errors\n",
        world->name.c_str(), run.report["path"].get<std::string>().c_str(), plan.hdr ? "HDR" : "LDR",
        context.frame_ms.size(), median_after_first(context.frame_ms), median_after_first(context.cpu_frame_ms),
        plan.draw_call_count(), run.validation_errors);
    return run;
}

} // namespace game
