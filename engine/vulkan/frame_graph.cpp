// A frame as a render graph: the images it draws into and the passes that touch them, declared per
// rendering path, then the UI, the capture copy and the present blit. The graph (render_graph.hpp)
// orders them, makes the images and places every barrier; the callbacks only draw.
#include <algorithm>
#include <string>

#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/passes.hpp"
#include "engine/vulkan/ui_overlay.hpp"

namespace engine::vulkan {
namespace {

constexpr VkClearColorValue kBlack{{0.0f, 0.0f, 0.0f, 1.0f}};

[[noreturn]] void unexpected_pass(const render::PassPlan& pass, const char* path) {
    throw Error("backend: the " + std::string(path) + " frame plan has a '" + std::string(render::pass_name(pass.id)) +
                "' pass, which the " + path + " path does not execute");
}

bool in_depth_view(const render::FramePlan& plan, const render::PassPlan& pass) {
    return plan.views[pass.view].kind == render::ViewKind::Depth;
}

// Whether a cached view's layer is kept from an earlier frame: its map kind's image has the same
// shape as last frame's, was part of it, and the graph holds what was written into the layer.
// Records that the layer will hold its map after this frame either way (kept or drawn).
bool keeps_map_layer(Backend::Impl& backend, const RenderGraph& graph, const render::ViewPlan& view,
                     const std::string& name, std::uint32_t layer_count) {
    Backend::Impl::HeldMap& held = backend.held_maps.at(view.map - render::kShadowMapIds);
    const bool continuous =
        held.last_frame == backend.frames_declared || held.last_frame + 1 == backend.frames_declared;
    if (held.size != view.size || held.layer_count != layer_count || !continuous) {
        held = {view.size, layer_count, backend.frames_declared, std::vector<bool>(layer_count, false)};
    }
    held.last_frame = backend.frames_declared;
    const bool kept = view.cached() && held.layers.at(view.layer) && graph.holds(name, view.layer);
    held.layers[view.layer] = true;
    return kept;
}

// Depth views (shadow cascades, spot maps, cube faces) draw their casters into their layer of a
// depth map; views naming the same map share one image (a 2D array, one layer each). One graph
// pass per view, also for a view with nothing to draw: its layer is cleared, so the lighting never
// samples last frame's depths. The shadow maps (ids kShadowMapIds + kind) are what the lighting
// passes sample; declaring so orders them after these.
// Returns each view's depth map resource (kNoResource for the camera) and the shadow maps.
std::vector<ResourceId> declare_depth_views(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan,
                                            FrameTargets& t, PassInputs*& in) {
    struct Map {
        std::uint32_t id, size, layers;
        ResourceId resource;
        std::string name;
        bool cached_kind = false; // spot and point maps: persistent, their views maybe cached
    };
    std::vector<Map> maps;
    for (const render::PassPlan& pass : plan.passes) {
        if (in_depth_view(plan, pass) && pass.id != render::PassId::Shadows) {
            throw Error("backend: pass " + std::string(render::pass_name(pass.id)) + " draws depth view " +
                        std::to_string(pass.view) + "; depth views draw only shadow casters");
        }
    }
    const std::uint32_t max_size = backend.context->properties.limits.maxImageDimension2D;
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        const render::ViewPlan& view = plan.views[v];
        if (view.kind != render::ViewKind::Depth) continue;
        if (view.size == 0 || view.size > max_size) {
            throw Error("backend: depth view " + std::to_string(v) + " has a " + std::to_string(view.size) +
                        " texel map (1 to " + std::to_string(max_size) + ")");
        }
        auto found = std::find_if(maps.begin(), maps.end(), [&](const Map& m) { return m.id == view.map; });
        if (found == maps.end()) {
            maps.push_back({view.map, view.size, view.layer + 1, kNoResource, {}, false});
        } else if (found->size != view.size) {
            throw Error("backend: depth views of map " + std::to_string(view.map) + " have sizes " +
                        std::to_string(found->size) + " and " + std::to_string(view.size));
        } else {
            found->layers = std::max(found->layers, view.layer + 1);
        }
    }
    for (Map& map : maps) {
        // A shadow map is sampled as an array (shaders/shadows.glsl), however many layers it has.
        const bool shadow_map =
            map.id >= render::kShadowMapIds && map.id < render::kShadowMapIds + render::kShadowMapKinds;
        // Spot and point maps are kept from frame to frame: a cached view's layer is not redrawn.
        map.cached_kind =
            shadow_map && map.id - render::kShadowMapIds != static_cast<std::uint32_t>(render::ShadowMapKind::Cascades);
        map.name = shadow_map ? "shadow map " + std::to_string(map.id - render::kShadowMapIds)
                              : "depth map " + std::to_string(map.id);
        map.resource = graph.create({.name = map.name,
                                     .format = backend.context->depth_map_format,
                                     .shape = map.layers > 1 || shadow_map ? ImageShape::Array2D : ImageShape::Image2D,
                                     .extent = {map.size, map.size},
                                     .layers = map.layers,
                                     .persistent = map.cached_kind});
        if (shadow_map) t.shadow_maps[map.id - render::kShadowMapIds] = map.resource;
    }
    std::vector<ResourceId> map_of_view(plan.views.size(), kNoResource);
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        const render::ViewPlan& view = plan.views[v];
        if (view.kind != render::ViewKind::Depth) continue;
        const Map& map = *std::find_if(maps.begin(), maps.end(), [&](const Map& m) { return m.id == view.map; });
        map_of_view[v] = map.resource;
        // A cached view whose layer the image still holds keeps it (loaded, nothing drawn); every
        // other view clears its layer and draws.
        const bool keep = map.cached_kind && keeps_map_layer(backend, graph, view, map.name, map.layers);
        Access target = depth_stencil(
            map.resource, Use::DepthStencilWrite, keep ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR,
            VK_ATTACHMENT_STORE_OP_STORE, VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE);
        target.first_layer = view.layer;
        target.layer_count = 1;
        if (!keep) backend.drawn_depth_views.push_back(v);
        graph.add_pass({"depth view " + std::to_string(v), {target}}, [&in, v, keep](PassContext&) {
            if (!keep) record_depth_view(*in, v);
        });
    }
    return map_of_view;
}

// What a pass that shades with shadows reads besides its own inputs: the shadow maps and the
// screen-space shadow texture.
void add_shadow_reads(const FrameTargets& t, std::vector<Access>& accesses) {
    for (const ResourceId map : t.shadow_maps) {
        if (map != kNoResource) accesses.push_back(sampled(map));
    }
    if (t.screen_shadows != kNoResource) accesses.push_back(sampled(t.screen_shadows));
}

// Screen-space shadows (the plan's ScreenShadows pass): per shadowed directional light, its shadow
// term for every pixel from the camera's depth, into its layer of one R8 array. A graph pass per
// layer, after the depth they read (the G-buffer's, plus the forward-only objects' depth pass;
// the forward path's depth pre-pass) and before the passes that shade.
void declare_screen_shadows(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan, FrameTargets& t,
                            PassInputs*& in) {
    const render::PassPlan* pass = plan.find_pass(render::PassId::ScreenShadows);
    if (!pass || pass->draws.empty()) return;
    const auto layers = static_cast<std::uint32_t>(pass->draws.size());
    t.screen_shadows = graph.create({.name = "screen-space shadows",
                                     .format = kScreenShadowFormat,
                                     .shape = ImageShape::Array2D,
                                     .layers = layers});
    for (std::uint32_t layer = 0; layer < layers; ++layer) {
        std::vector<Access> accesses = {sampled(t.depth)};
        for (const ResourceId map : t.shadow_maps) {
            if (map != kNoResource) accesses.push_back(sampled(map));
        }
        Access target = color(t.screen_shadows, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
        target.first_layer = layer;
        target.layer_count = 1;
        accesses.push_back(target);
        graph.add_pass({"screen shadows " + std::to_string(layer), std::move(accesses)},
                       [&in, &backend, pass, layer](PassContext&) {
                           DrawRecorder& recorder = in->recorder;
                           recorder.bind_view(0);
                           const render::DrawCommand& draw = pass->draws[layer];
                           const float kernel = draw.light < in->plan.lights.size() &&
                                                        in->plan.lights[draw.light].shadow < in->plan.shadows.size()
                                                    ? in->plan.shadows[in->plan.lights[draw.light].shadow].filter.y
                                                    : 0.0f;
                           recorder.bind_pipeline(backend.deferred_pipeline(DeferredShader::ScreenShadows, false,
                                                                            shadow_kernel_variant(kernel)));
                           recorder.bind_deferred_inputs(in->frame.light_inputs);
                           recorder.draw(*pass, pass->draws[layer]);
                       });
    }
}

// The camera's depth before the screen-space shadows read it: the forward path's pre-pass of its
// opaque and cutout objects (into the single-sampled depth, which the forward pass then clears),
// or the deferred path's forward-only opaque objects after the G-buffer (kept: the forward opaque
// pass draws them again where their depth equals).
void declare_depth_pass(RenderGraph& graph, const render::FramePlan& plan, const FrameTargets& t, PassInputs*& in,
                        bool keep_depth) {
    if (!plan.find_pass(render::PassId::Depth)) return;
    const VkAttachmentLoadOp load = keep_depth ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    graph.add_pass({"depth",
                    {depth_stencil(t.depth, Use::DepthStencilWrite, load, VK_ATTACHMENT_STORE_OP_STORE, load,
                                   VK_ATTACHMENT_STORE_OP_STORE)}},
                   [&in](PassContext&) {
                       for (const render::PassPlan& pass : in->plan.passes) {
                           if (pass.id == render::PassId::Depth) record_depth_pass(*in, pass);
                       }
                   });
}

// The frame debugger's look at a shadow map: the view's layer copied to a host buffer.
void declare_depth_capture(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan,
                           const std::vector<ResourceId>& map_of_view, std::uint32_t view) {
    if (view >= plan.views.size() || map_of_view[view] == kNoResource) {
        throw Error("backend: FrameRequest::capture_depth_view names view " + std::to_string(view) +
                    ", which is not a depth view this plan draws");
    }
    const ResourceId map = map_of_view[view];
    const std::uint32_t layer = plan.views[view].layer;
    const std::uint32_t size = plan.views[view].size;
    const VkFormat format = backend.context->depth_map_format;
    const VkDeviceSize texel_bytes = format == VK_FORMAT_D32_SFLOAT ? 4 : 2;
    ensure_capacity(*backend.context, backend.recording->depth_readback, VkDeviceSize(size) * size * texel_bytes,
                    VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    backend.depth_capture_extent = {size, size};
    Access source = transfer_src(map);
    source.first_layer = layer;
    source.layer_count = 1;
    graph.add_pass({.name = "capture depth view", .accesses = {source}, .renders = false, .host_reads = true},
                   [&backend, &graph, map, layer, size](PassContext& pass) {
                       VkBufferImageCopy region{};
                       region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, layer, 1};
                       region.imageExtent = {size, size, 1};
                       vkCmdCopyImageToBuffer(pass.cmd, graph.handle(map), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                              backend.recording->depth_readback.handle(), 1, &region);
                   });
}

// FramePlan::shown_map: the depth view's map layer, or the screen-space shadow layer, drawn over
// the output by a full-screen pass (show_map.frag: the stored value as grey); or an environment
// map's mip as a cross of its faces (show_cube.frag).
void declare_shown_map(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan,
                       const std::vector<ResourceId>& map_of_view, FrameTargets& t, PassInputs*& in) {
    const render::ShownMap& shown = plan.shown_map;
    if (shown.kind == render::ShownMap::Kind::EnvironmentMap) {
        // The maps are no graph resource: they rest sampled between the passes that make them.
        if (shown.index >= render::kEnvironmentMaps) {
            throw Error("backend: the plan shows environment map " + std::to_string(shown.index) + " of " +
                        std::to_string(render::kEnvironmentMaps));
        }
        graph.add_pass({"shown environment map", {color(t.output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                       [&in, &backend, shown](PassContext& pass) {
                           record_output_pass(backend, pass.cmd, backend.shown_cube_pipeline(shown.index, shown.mip),
                                              in->frame.shown_map_set);
                       });
        return;
    }
    if (shown.kind == render::ShownMap::Kind::DepthView) {
        if (shown.index >= map_of_view.size() || map_of_view[shown.index] == kNoResource) {
            throw Error("backend: the plan shows depth view " + std::to_string(shown.index) +
                        ", which it does not draw");
        }
        t.shown_map = map_of_view[shown.index];
        t.shown_layer = plan.views[shown.index].layer;
    } else {
        if (t.screen_shadows == kNoResource)
            throw Error("backend: the plan shows screen-space shadows it does not make");
        t.shown_map = t.screen_shadows;
        t.shown_layer = shown.index;
    }
    Access source = sampled(t.shown_map);
    source.first_layer = t.shown_layer;
    source.layer_count = 1;
    graph.add_pass({"shown map", {source, color(t.output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                   [&in, &backend](PassContext& pass) {
                       record_output_pass(backend, pass.cmd, backend.shown_map_pipeline(), in->frame.shown_map_set);
                   });
}

// A probe capture's last pass: its HDR colour blitted into the face's layer (mip 0) of the
// probe's captured cube, mirrored left to right (the face's camera is a normal one; a cube's
// faces are seen from inside: render/probe_capture.hpp).
void declare_probe_face_copy(Backend::Impl& backend, RenderGraph& graph, const FrameTargets& t,
                             Backend::Impl::ProbeFace target) {
    const EnvironmentMap& map = backend.environment_maps.at(target.slot);
    const ImportedState rest{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                             VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
    const ResourceId cube =
        graph.import("probe " + std::to_string(target.slot) + " captured cube", map.captured.handle(),
                     kEnvironmentFormat, {map.resolution, map.resolution}, rest, rest, render::kCubeFaces);
    Access face = transfer_dst(cube);
    face.first_layer = target.face;
    face.layer_count = 1;
    const ResourceId source = t.hdr_color;
    const auto size = static_cast<std::int32_t>(map.resolution);
    graph.add_pass({.name = "probe face", .accesses = {transfer_src(source), face}, .renders = false},
                   [&graph, source, cube, target, size](PassContext& pass) {
                       VkImageBlit blit{};
                       blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                       blit.srcOffsets[0] = {size, 0, 0};
                       blit.srcOffsets[1] = {0, size, 1};
                       blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, target.face, 1};
                       blit.dstOffsets[1] = {size, size, 1};
                       vkCmdBlitImage(pass.cmd, graph.handle(source), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                      graph.handle(cube), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                                      VK_FILTER_NEAREST);
                   });
}

void check_deferred_plan(const render::FramePlan& plan) {
    for (const render::PassPlan& pass : plan.passes) {
        if (in_depth_view(plan, pass)) continue;
        switch (pass.id) {
            case render::PassId::GBuffer:
            case render::PassId::Depth:
            case render::PassId::ScreenShadows:
            case render::PassId::Reflections:
            case render::PassId::LightTiles:
            case render::PassId::LightStencil:
            case render::PassId::Lights:
            case render::PassId::Final:
            case render::PassId::Skybox:
            case render::PassId::ForwardOpaque:
            case render::PassId::Transparent:
            case render::PassId::Post:
                break;
            default:
                unexpected_pass(pass, "deferred");
        }
    }
    if (plan.hdr && !plan.find_pass(render::PassId::Post)) {
        throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    }
    const render::PassPlan* gbuffer = plan.find_pass(render::PassId::GBuffer);
    if (!plan.hdr && gbuffer && !gbuffer->draws.empty() && !plan.find_pass(render::PassId::Final)) {
        throw Error(
            "backend: an LDR deferred frame plan that draws a G-buffer needs a final pass to decode the light buffer");
    }
    // The light shader rebuilds positions along camera rays (deferred_light.frag), which needs a
    // perspective projection: clip w = -view z. The frontend draws orthographic cameras forward.
    const glm::mat4& projection = plan.camera().constants.projection;
    if (projection[2][3] != -1.0f || projection[3][3] != 0.0f) {
        throw Error(
            "backend: a deferred frame plan needs a perspective projection (the camera view's projection "
            "is not one; orthographic cameras take the forward path)");
    }
}

// The deferred frame after its lights: the forward phases (LDR: the final decode into the output,
// then the sky, forward opaque and transparent objects; HDR: those into RT3), then the post pass
// (HDR, or FXAA). `after_gbuffer` false: a frame that drew no G-buffer (an empty scene); the
// phases clear the depth and the colour themselves and there is no light buffer to decode.
void declare_forward_phases(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan, FrameTargets& t,
                            PassInputs*& in, bool after_gbuffer) {
    const bool hdr = plan.hdr;
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    const VkAttachmentLoadOp load = after_gbuffer ? VK_ATTACHMENT_LOAD_OP_LOAD : clear;
    // Without FXAA, LDR draws straight into the output; with it, into ldr_color first. The depth is
    // writable again (forward opaque objects write it) and not needed after this pass.
    if (plan.fxaa && !hdr) t.ldr_color = graph.create({"LDR colour before FXAA", kOutputFormat});
    const ResourceId ldr_target = plan.fxaa ? t.ldr_color : t.output;
    std::vector<Access> forward = {
        depth_stencil(t.depth, Use::DepthStencilWrite, load, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                      after_gbuffer ? VK_ATTACHMENT_LOAD_OP_DONT_CARE : clear, VK_ATTACHMENT_STORE_OP_DONT_CARE)};
    add_shadow_reads(t, forward);
    if (hdr) {
        forward.push_back(color(t.light_buffer, load, kBlack));
    } else {
        if (after_gbuffer) forward.push_back(sampled(t.light_buffer)); // the final decode
        forward.push_back(color(ldr_target, clear, kBlack));
    }
    graph.add_pass({"forward phases", std::move(forward)}, [&in](PassContext&) {
        for (const render::PassPlan& pass : in->plan.passes) {
            switch (pass.id) {
                case render::PassId::Final:
                    record_final(*in);
                    break;
                case render::PassId::Skybox:
                case render::PassId::ForwardOpaque:
                case render::PassId::Transparent:
                    record_forward_pass(*in, pass);
                    break;
                default:
                    break;
            }
        }
    });

    if (hdr || plan.fxaa) {
        const ResourceId source = hdr ? t.hdr_color : t.ldr_color;
        graph.add_pass({"post", {sampled(source), color(t.output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                       [&in, &backend, hdr](PassContext& pass) {
                           const VkPipeline pipeline = in->plan.fxaa ? backend.fxaa_post() : backend.post->handle();
                           record_output_pass(backend, pass.cmd, pipeline,
                                              hdr ? in->frame.post_set : in->frame.ldr_set);
                       });
    }
}

// The deferred path, as Unity's built-in deferred shading runs it (engine/vulkan/README.md,
// "Unity's deferred path: the facts we follow"):
//   gbuffer          RT0..RT3 + depth/stencil, cleared
//   lighting         the sky's reflection, stencil marks and lights into RT3, depth read-only
//                    (and sampled for world positions), stencil writable
//   forward phases   LDR: the final decode of RT3 into the output, then sky, forward opaque and
//                    transparent objects; HDR: those straight into RT3 (the RGBA16F scene colour)
//   post             HDR: the resolve into the output (with FXAA when on); LDR with FXAA: FXAA
// A debug view replaces the last two with one full-screen pass showing a G-buffer target.
void declare_deferred(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan, FrameTargets& t,
                      PassInputs*& in) {
    check_deferred_plan(plan);
    const bool hdr = plan.hdr;
    const bool overdraw = plan.debug_view == DebugView::LightOverdraw;
    // A shaded frame that draws no G-buffer (nothing deferred in view) has no surfaces to light:
    // no G-buffer targets, no lighting, only the forward phases over a cleared depth (saves the
    // four targets' clears, ~1 ms a 1280x720 frame on lavapipe).
    const render::PassPlan* surfaces = plan.find_pass(render::PassId::GBuffer);
    if ((!surfaces || surfaces->draws.empty()) && plan.debug_view == DebugView::Shaded &&
        !plan.find_pass(render::PassId::Depth) && !plan.find_pass(render::PassId::ScreenShadows) &&
        !plan.find_pass(render::PassId::Reflections) && !plan.find_pass(render::PassId::Final)) {
        t.light_buffer = hdr ? t.hdr_color : kNoResource;
        declare_forward_phases(backend, graph, plan, t, in, false);
        return;
    }
    t.albedo = graph.create({"RT0 albedo, occlusion", kAlbedoFormat});
    t.specular = graph.create({"RT1 specular, smoothness", kSpecularFormat});
    t.normal = graph.create({"RT2 normal", kNormalFormat});
    t.light_buffer = hdr ? t.hdr_color : graph.create({"RT3 light buffer (LDR)", kLdrLightFormat});

    // RT3 starts as no light: 0, or exp2(-0) = 1 in LDR.
    const VkClearColorValue no_light = hdr ? kBlack : VkClearColorValue{{1.0f, 1.0f, 1.0f, 1.0f}};
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    graph.add_pass({"gbuffer",
                    {color(t.albedo, clear), color(t.specular, clear), color(t.normal, clear),
                     color(t.light_buffer, clear, no_light),
                     depth_stencil(t.depth, Use::DepthStencilWrite, clear, VK_ATTACHMENT_STORE_OP_STORE, clear,
                                   VK_ATTACHMENT_STORE_OP_STORE)}},
                   [&in](PassContext&) { record_gbuffer(*in); });
    declare_depth_pass(graph, plan, t, in, true);
    declare_screen_shadows(backend, graph, plan, t, in);

    // Deferred reflections: the sky's map and the probes' boxes into a reflection buffer, from the
    // surfaces and the depth (world positions; tested read-only: boxes draw behind the geometry).
    // The lighting adds it to RT3 first. The emission and overdraw views show no reflections.
    const bool reflections = reflections_drawn(plan) && !overdraw && plan.debug_view != DebugView::Emission;
    if (reflections) {
        t.reflections = graph.create({"reflections", kHdrColorFormat});
        graph.add_pass({"reflections",
                        {sampled(t.albedo), sampled(t.specular), sampled(t.normal), sampled(t.depth),
                         depth_stencil(t.depth, Use::DepthReadStencilWrite, load, VK_ATTACHMENT_STORE_OP_NONE, load,
                                       VK_ATTACHMENT_STORE_OP_NONE),
                         color(t.reflections, clear, kBlack)}},
                       [&in](PassContext&) { record_reflections(*in); });
    }

    // The light-overdraw view counts into a target of its own instead of RT3.
    if (overdraw) t.overdraw = graph.create({"light overdraw", kOverdrawFormat});

    // Tiled lighting: one compute dispatch bins the unshadowed lights into screen tiles and
    // shades each pixel with its tile's, loading and storing RT3 (the overdraw view: it writes
    // every pixel's count). The shadowed lights' volumes follow in the lighting pass.
    const render::PassPlan* tiles = plan.find_pass(render::PassId::LightTiles);
    const bool tiled = tiles && !tiles->draws.empty() && plan.debug_view != DebugView::Emission;
    if (tiled) {
        if (!backend.tiled_lighting) {
            throw Error(
                "backend: the plan has tiled lighting, which this device cannot run (no storage image "
                "support for the light buffer formats)");
        }
        t.tiled_target = overdraw ? t.overdraw : t.light_buffer;
        graph.add_pass(
            {.name = "light tiles",
             .accesses = {compute_sampled(t.depth), compute_sampled(t.albedo), compute_sampled(t.specular),
                          compute_sampled(t.normal),
                          overdraw ? storage_write(t.tiled_target) : storage(t.tiled_target)},
             .renders = false},
            [&in, &backend](PassContext& pass) { record_light_tiles(*in, pass.cmd, backend.output_extent); });
    }

    // The lights read the surfaces and the depth (world positions) and test against the depth,
    // read-only, while the stencil takes the volumes' marks.
    std::vector<Access> lighting = {sampled(t.albedo),
                                    sampled(t.specular),
                                    sampled(t.normal),
                                    sampled(t.depth),
                                    depth_stencil(t.depth, Use::DepthReadStencilWrite, load,
                                                  VK_ATTACHMENT_STORE_OP_NONE, load, VK_ATTACHMENT_STORE_OP_DONT_CARE),
                                    overdraw ? color(t.overdraw, tiled ? load : clear) : color(t.light_buffer, load)};
    add_shadow_reads(t, lighting);
    if (reflections) lighting.push_back(sampled(t.reflections));
    graph.add_pass({"lighting", std::move(lighting)}, [&in, reflections](PassContext& pass) {
        // The emission view shows RT3 before any light.
        if (in->plan.debug_view == DebugView::Emission) return;
        if (reflections && in->plan.debug_view != DebugView::ProbeWeights) record_reflections_to_light(*in);
        record_light_volumes(*in, pass.extent);
    });

    if (plan.debug_view != DebugView::Shaded) {
        std::vector<Access> reads = {sampled(t.depth),        sampled(t.albedo),
                                     sampled(t.specular),     sampled(t.normal),
                                     sampled(t.light_buffer), color(t.output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)};
        if (overdraw) reads.push_back(sampled(t.overdraw));
        if (reflections) reads.push_back(sampled(t.reflections)); // the probe-weights view
        graph.add_pass({"debug view", std::move(reads)}, [&in](PassContext&) { record_debug_view(*in); });
        return;
    }

    declare_forward_phases(backend, graph, plan, t, in, true);
}

// The forward path: every scene pass into the scene colour (the output in LDR, RGBA16F in HDR)
// with depth/stencil, then in HDR the post pass. MSAA (forward only, per tier) draws into
// multisampled colour and depth and resolves the colour as the pass ends; the device's nearest
// count at or below the tier's is used (lavapipe offers 1 and 4).
void declare_forward(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan, FrameTargets& t,
                     PassInputs*& in) {
    const bool has_post = plan.find_pass(render::PassId::Post) != nullptr;
    if (plan.hdr && !has_post) throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    for (const render::PassPlan& pass : plan.passes) {
        if (in_depth_view(plan, pass)) continue;
        switch (pass.id) {
            case render::PassId::Depth:
            case render::PassId::ScreenShadows:
            case render::PassId::ForwardBase:
            case render::PassId::ForwardAdd:
            case render::PassId::ForwardOpaque:
            case render::PassId::Transparent:
            case render::PassId::Skybox:
            case render::PassId::Post:
                break;
            default:
                unexpected_pass(pass, "forward");
        }
    }
    const ResourceId scene_color = plan.hdr ? t.hdr_color : t.output;
    const VkFormat scene_format = plan.hdr ? backend.hdr_format : kOutputFormat;
    const VkSampleCountFlagBits samples = backend.supported_samples(plan.msaa_samples);
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    Access target = color(scene_color, VK_ATTACHMENT_LOAD_OP_CLEAR, kBlack);
    ResourceId depth = t.depth;
    if (msaa) {
        t.msaa_color = graph.create({.name = "MSAA colour", .format = scene_format, .samples = samples});
        t.msaa_depth = graph.create(
            {.name = "MSAA depth + stencil", .format = backend.context->depth_stencil_format, .samples = samples});
        // Only the resolved image is kept.
        target = color(t.msaa_color, VK_ATTACHMENT_LOAD_OP_CLEAR, kBlack, VK_ATTACHMENT_STORE_OP_DONT_CARE);
        target.resolve = scene_color;
        depth = t.msaa_depth;
    }
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    const VkAttachmentStoreOp dont_care = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    declare_depth_pass(graph, plan, t, in, false);
    declare_screen_shadows(backend, graph, plan, t, in);
    std::vector<Access> accesses = {target,
                                    depth_stencil(depth, Use::DepthStencilWrite, clear, dont_care, clear, dont_care)};
    add_shadow_reads(t, accesses);
    graph.add_pass({"forward", std::move(accesses)}, [&in, samples](PassContext&) {
        for (const render::PassPlan& pass : in->plan.passes) {
            switch (pass.id) {
                case render::PassId::Post:
                case render::PassId::Depth:
                case render::PassId::ScreenShadows:
                    break;
                default:
                    if (!in_depth_view(in->plan, pass)) record_forward_pass(*in, pass, samples);
            }
        }
    });
    // Resolve the HDR colour into the 8-bit output. No tone mapping: values are clamped, as Unity's
    // built-in path shows an HDR camera without post-processing.
    if (has_post) {
        graph.add_pass({"post", {sampled(t.hdr_color), color(t.output, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                       [&in, &backend](PassContext& pass) {
                           record_output_pass(backend, pass.cmd, backend.post->handle(), in->frame.post_set);
                       });
    }
}

} // namespace

FrameTargets declare_frame(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan,
                           const FrameRequest& request, std::optional<std::uint32_t> swapchain_image, PassInputs*& in) {
    FrameTargets t;
    const std::vector<ResourceId> map_of_view = declare_depth_views(backend, graph, plan, t, in);
    backend.depth_capture_extent = {};
    if (request.capture_depth_view)
        declare_depth_capture(backend, graph, plan, map_of_view, *request.capture_depth_view);
    t.output = graph.create({"output (sRGB)", kOutputFormat});
    t.depth = graph.create({"depth + stencil", backend.context->depth_stencil_format});
    if (plan.hdr) t.hdr_color = graph.create({"HDR colour / RT3 (HDR)", backend.hdr_format});
    if (plan.path == render::RenderingPath::Deferred) {
        declare_deferred(backend, graph, plan, t, in);
    } else {
        declare_forward(backend, graph, plan, t, in);
    }
    if (backend.capturing_face) {
        declare_probe_face_copy(backend, graph, t, *backend.capturing_face);
        return t; // a capture is not shown, read back or presented
    }

    // The frame debugger's cut inside a shadow pass shows that map layer over the output, as grey.
    if (plan.shown_map.kind != render::ShownMap::Kind::None)
        declare_shown_map(backend, graph, plan, map_of_view, t, in);

    // The UI is drawn before the capture copy when it belongs in the capture (or there is none),
    // else after it, so screenshots show the scene alone. It records a render pass of its own
    // (imgui_impl_vulkan 1.86 has no dynamic rendering), loading what the scene passes drew.
    const bool capture = request.capture;
    const bool ui = request.draw_ui && backend.ui;
    const bool ui_before_copy = ui && (request.ui_in_capture || !capture);
    const ResourceId output = t.output;
    const auto add_ui = [&] {
        graph.add_pass({.name = "ui", .accesses = {color(output, VK_ATTACHMENT_LOAD_OP_LOAD)}, .renders = false},
                       [&backend, &graph, output](PassContext& pass) {
                           backend.ui->record(pass.cmd, graph.image(output), backend.recording->retired);
                       });
    };
    if (ui_before_copy) add_ui();
    if (capture) {
        const VkExtent2D extent = backend.output_extent;
        ensure_capacity(*backend.context, backend.recording->readback, VkDeviceSize(extent.width) * extent.height * 4,
                        VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        graph.add_pass({.name = "capture", .accesses = {transfer_src(output)}, .renders = false, .host_reads = true},
                       [&backend, &graph, output, extent](PassContext& pass) {
                           VkBufferImageCopy region{};
                           region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                           region.imageExtent = {extent.width, extent.height, 1};
                           vkCmdCopyImageToBuffer(pass.cmd, graph.handle(output), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                  backend.recording->readback.handle(), 1, &region);
                       });
    }
    if (ui && !ui_before_copy) add_ui();

    if (swapchain_image) {
        // The acquire semaphore is waited at the blit stage: the swapchain image arrives there,
        // undefined, and leaves ready to present.
        const VkExtent2D dst = backend.swapchain->extent();
        const ResourceId target =
            graph.import("swapchain image", backend.swapchain->image(*swapchain_image), VK_FORMAT_B8G8R8A8_UNORM, dst,
                         {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE},
                         {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
        graph.add_pass(
            {.name = "present blit", .accesses = {transfer_src(output), transfer_dst(target)}, .renders = false},
            [&backend, &graph, output, target, dst](PassContext& pass) {
                const VkExtent2D src = backend.output_extent;
                VkImageBlit blit{};
                blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                blit.srcOffsets[1] = {static_cast<std::int32_t>(src.width), static_cast<std::int32_t>(src.height), 1};
                blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                blit.dstOffsets[1] = {static_cast<std::int32_t>(dst.width), static_cast<std::int32_t>(dst.height), 1};
                vkCmdBlitImage(pass.cmd, graph.handle(output), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               graph.handle(target), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            });
    }
    return t;
}

} // namespace engine::vulkan
