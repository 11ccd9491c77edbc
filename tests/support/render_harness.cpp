#include "render_harness.hpp"

#include <algorithm>

#include "engine/render/frame_debugger.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/probe_renderer.hpp"
#include "headless_runs.hpp"

namespace engine::testing {
namespace {

// The tier's settings with the run's edits (the demo's make_quality, game/demo_controls.cpp).
render::QualitySettings make_quality(const RenderSettings& settings, const render::DeviceCaps& caps) {
    render::QualitySettings quality(caps);
    if (settings.tier != 0) quality.emulate(settings.tier);
    render::TierSettings& tier = quality.tier(quality.active_tier());
    if (settings.pixel_lights > 0) tier.pixel_light_count = settings.pixel_lights;
    if (settings.msaa > 0) tier.msaa_samples = settings.msaa;
    if (settings.reflections) tier.deferred_reflections = *settings.reflections;
    return quality;
}

// The run's overrides of the view's settings (the demo's make_overrides).
render::ViewOverrides make_overrides(const RenderSettings& settings) {
    render::ViewOverrides overrides;
    overrides.path = settings.path;
    overrides.hdr = settings.hdr;
    overrides.shadows = settings.shadows;
    overrides.lighting = settings.lighting;
    overrides.deferred_passes = settings.deferred_passes;
    overrides.hdr_format = settings.hdr_format;
    if (settings.brdf != 0) overrides.brdf = settings.brdf;
    overrides.settings = settings.settings;
    return overrides;
}

} // namespace

RenderRun render_scene(TestScene& scene, const RenderSettings& settings) {
    vulkan::Backend backend(headless_backend(settings.width, settings.height));
    backend.upload_meshes(scene.meshes);
    backend.upload_textures(scene.textures.all());

    render::PlanRequest request;
    request.batching.instancing = settings.instancing;
    request.batching.dynamic_batching = settings.dynamic_batching;
    render::FramePlanner planner;
    vulkan::ProbeRenderer probes;
    const render::QualitySettings quality = make_quality(settings, backend.device_caps());
    const int frames = std::max(settings.frames, 1);

    RenderRun run;
    for (int frame = 0; frame < frames; ++frame) {
        if (std::find(settings.recapture_probes_at.begin(), settings.recapture_probes_at.end(), frame) !=
            settings.recapture_probes_at.end()) {
            probes.request_capture(-1);
        }
        scene::update_world_transforms(scene.registry);
        request.camera = scene.camera;
        request.environment = scene.environment;
        request.aspect = static_cast<float>(backend.output_width()) / static_cast<float>(backend.output_height());
        request.view = render::resolve_view_settings(quality, scene.registry.get<scene::Camera>(scene.camera),
                                                     make_overrides(settings), vulkan::declared_settings());
        request.view.debug_view = settings.view;
        request.view.fxaa = settings.fxaa;
        request.view.shown_probe = settings.shown_probe;
        request.view.shown_probe_mip = static_cast<std::uint32_t>(settings.probe_mip);
        // Reflection probes first: the frame samples what they captured.
        const vulkan::ProbeUpdateStats updated =
            probes.update(scene.registry, scene.materials, scene.meshes, request, backend);
        if (updated.faces > 0 || updated.prefilters > 0) {
            run.probe_updates.push_back({frame, updated.faces, updated.prefilters});
        }
        planner.plan(scene.registry, scene.materials, scene.meshes, request, run.plan);
        if (settings.until_event >= 0) {
            run.plan = render::plan_until_event(run.plan, static_cast<std::size_t>(settings.until_event));
        }
        const bool last = frame + 1 == frames;
        run.result = backend.render(run.plan, {.capture = last});
        if (last) backend.wait_idle();
    }
    backend.wait_idle();
    run.validation_errors = backend.validation_errors();
    run.tier = quality.active_tier();
    if (run.plan.path == render::RenderingPath::Deferred) {
        run.gbuffer = backend.gbuffer_info(run.plan.hdr, run.plan.hdr_format);
    }
    run.device = backend.device_name();
    run.image = backend.captured();
    return run;
}

RenderRun render_scene(const std::string& name_or_file, const RenderSettings& settings) {
    const std::unique_ptr<TestScene> scene = open_test_scene(name_or_file);
    return render_scene(*scene, settings);
}

std::size_t draws_in(const render::FramePlan& plan, render::PassId id) {
    std::size_t n = 0;
    for (const render::PassPlan& pass : plan.passes) n += pass.id == id ? pass.draws.size() : 0;
    return n;
}

std::vector<render::PassId> pass_ids(const render::FramePlan& plan) {
    std::vector<render::PassId> ids;
    for (const render::PassPlan& pass : plan.passes) ids.push_back(pass.id);
    return ids;
}

std::vector<FrameEvent> frame_events(const render::FramePlan& plan) {
    std::vector<FrameEvent> events;
    for (const render::PassPlan& pass : plan.passes) {
        for (const render::DrawCommand& draw : pass.draws) {
            events.push_back({pass.id, pass.view, draw.mesh, draw.material, draw.light, draw.instance_count,
                              draw.batched_objects, draw.break_reason});
        }
    }
    return events;
}

bool drew_depth_view(const vulkan::FrameResult& result, std::uint32_t view) {
    return std::find(result.drawn_depth_views.begin(), result.drawn_depth_views.end(), view) !=
           result.drawn_depth_views.end();
}

} // namespace engine::testing
