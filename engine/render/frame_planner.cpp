#include "engine/render/frame_planner.hpp"

#include <algorithm>
#include <bit>
#include <string>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"
#include "engine/render/culling.hpp"
#include "engine/render/planner_passes.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/render/shadow_plan.hpp"

namespace engine::render {
namespace {

// Shader variants in the key's pipeline field: a transparent object's base draw (0) precedes its
// additive draws (1) at equal depth.
constexpr std::uint8_t kBasePipeline = 0;
constexpr std::uint8_t kAddPipeline = 1;

// A visible renderable naming a material the table, or a mesh the library, does not hold.
[[noreturn]] void throw_missing_ids(std::uint32_t object, std::size_t material_count, std::size_t mesh_count,
                                    const RenderableSoa& renderables) {
    if (renderables.material[object] >= material_count) {
        throw Error("frame plan", "renderable " + std::to_string(object) + " uses material " +
                                      std::to_string(renderables.material[object]) + ", but the table holds " +
                                      std::to_string(material_count));
    }
    throw Error("frame plan", "renderable " + std::to_string(object) + " uses mesh " +
                                  std::to_string(renderables.mesh[object]) + ", but the library holds " +
                                  std::to_string(mesh_count));
}

} // namespace

// What a draw item's key is made of: the renderable's columns, read through local pointers (the
// compiler cannot prove that the item stores leave the vectors' own pointers alone), the
// material's queue, and the view's depth axis pre-scaled to the far plane (so the key's division by
// the far plane is by 1, folded away).
struct BaseKeyInputs {
    const std::uint32_t* material_of;
    const std::uint32_t* mesh_of;
    const std::uint8_t* mirrored;
    const scene::Bounds* bounds;
    const RenderQueue* queue_of; // per material
    glm::vec3 depth_axis;
    float depth_offset;

    BaseKeyInputs(const RenderableSoa& renderables, const RenderQueue* queues, const ViewInfo& view)
        : material_of(renderables.material.data()),
          mesh_of(renderables.mesh.data()),
          mirrored(renderables.mirrored.data()),
          bounds(renderables.world_bounds.data()),
          queue_of(queues),
          depth_axis(view.forward * (1.0f / view.far_plane)),
          depth_offset(glm::dot(view.position, depth_axis)) {}

    // The key fields of an object's base draw; additive draws change the pass, pipeline and light.
    SortKeyFields fields(std::uint32_t object, PassId pass) const {
        const std::uint32_t material = material_of[object];
        return SortKeyFields{.pass = pass,
                             .queue = queue_of[material],
                             .pipeline = kBasePipeline,
                             .mirrored = mirrored[object] != 0,
                             .light = kNoLight,
                             .material = material,
                             .mesh = mesh_of[object],
                             .view_depth = view_depth(object),
                             .far_plane = 1.0f};
    }

    float view_depth(std::uint32_t object) const {
        return glm::dot(bounds[object].center(), depth_axis) - depth_offset;
    }
};

namespace {

// The opaque key's depth bucket of every box of a block, from the doubled centres culling read:
// BaseKeyInputs::view_depth (glm::dot of the centre (min + max) * 0.5, its products summed in
// glm's order) quantised, bit for bit, eight boxes a lane group where the CPU has AVX2. Not
// built with FMA, which would round the sums differently.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void depth_buckets(const BoxColumns& boxes, glm::vec3 axis, float offset, std::uint32_t* bucket) {
    for (std::size_t j = 0; j < kCullBlock; ++j) {
        const float x = boxes.cx[j] * 0.5f * axis.x;
        const float y = boxes.cy[j] * 0.5f * axis.y;
        const float z = boxes.cz[j] * 0.5f * axis.z;
        bucket[j] = quantize_depth(x + y + z - offset, 1.0f, kOpaqueDepthBits);
    }
}

// A material whose objects no depth view draws (Fade and Transparent: they cast no shadow). A real
// key part never has every bit set: its depth bucket bits are 0.
constexpr std::uint64_t kNoShadowKey = ~std::uint64_t{0};

// The set bits of a block mask, lowest first: f(j) for each.
template <typename F>
[[gnu::always_inline]] inline void for_each_bit(std::uint32_t mask, F&& f) {
    while (mask != 0) {
        f(static_cast<std::uint32_t>(std::countr_zero(mask)));
        mask &= mask - 1;
    }
}

// The view mask bits of depth views 0..view_count-1 (bits 1..view_count) ORed into each box's word
// of a block: a transpose of one mask a view (bit j = box j) into one word a box, written lane by
// lane so it vectorises (eight boxes a vector with AVX2) instead of a store per set bit.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void add_view_bits(const std::uint32_t* in_view, std::size_t view_count, std::uint32_t* masks) {
    for (std::size_t v = 0; v < view_count; ++v) {
        const std::uint32_t bits = in_view[v];
        const auto bit = static_cast<std::uint32_t>(v + 1);
        for (std::uint32_t j = 0; j < kCullBlock; ++j) masks[j] |= ((bits >> j) & 1u) << bit;
    }
}

// Classify's first step, run by extraction on each block of renderables as it culls them, while
// their columns are still in L1: the G-buffer items for the camera-visible objects the G-buffer
// draws, the others listed for the forward passes; and, when the frame has depth views, every
// block's boxes tested against each depth view's planes, the renderables' view masks and each
// depth view's items for the casters it sees. `items` grows as needed and is trimmed by the caller.
class VisibleClassifier final : public VisibleRenderables {
public:
    VisibleClassifier(const ExtractedScene& scene, const std::vector<RenderQueue>& material_queue,
                      const std::vector<std::uint64_t>& gbuffer_key, const std::vector<std::uint64_t>& shadow_key,
                      std::span<const DepthViewCull> depth_views, std::size_t mesh_count, const ViewInfo& view,
                      std::vector<DrawItem>& items, std::vector<std::uint32_t>& forward_lit,
                      std::vector<std::uint32_t>& view_masks)
        : scene_(scene),
          material_queue_(material_queue),
          gbuffer_key_(gbuffer_key),
          shadow_key_(shadow_key),
          depth_views_(depth_views),
          mesh_count_(mesh_count),
          view_(view),
          items_(items),
          forward_lit_(forward_lit),
          view_masks_(view_masks) {}

    void add(std::span<const std::uint32_t> visible, const BoxColumns& boxes, std::uint32_t first) override {
        const RenderableSoa& renderables = scene_.renderables;
        // Room for the whole block, so the loop stores by index: only a growing scene resizes.
        reserve_items(visible.size());
        DrawItem* const items = items_.data();
        // Made per block: extraction sizes the columns before the first block, after this was built.
        const BaseKeyInputs keys(renderables, material_queue_.data(), view_);
        std::uint32_t depth_bucket[kCullBlock];
        depth_buckets(boxes, keys.depth_axis, keys.depth_offset, depth_bucket);
        const std::uint64_t* const gbuffer_key = gbuffer_key_.data();
        const std::size_t material_count = gbuffer_key_.size();
        std::size_t count = item_count;
        for (const std::uint32_t object : visible) {
            const std::uint32_t material = keys.material_of[object];
            const std::uint32_t mesh = keys.mesh_of[object];
            if (material >= material_count || mesh >= mesh_count_) {
                throw_missing_ids(object, material_count, mesh_count_, renderables);
            }
            if (gbuffer_key[material] != 0) {
                // make_draw_item(keys.fields(object, PassId::GBuffer), object), with the material's
                // part of the key made once per frame.
                const std::uint64_t key =
                    gbuffer_key[material] |
                    opaque_object_key_bits(keys.mirrored[object] != 0, mesh, depth_bucket[object - first]);
                items[count++] = DrawItem{key, object, kNoLight};
            } else {
                forward_lit_.push_back(object);
            }
        }
        item_count = count;
        visible_objects += visible.size();
    }

    // Only with depth views: the camera-only frame keeps add() and skips the blocks it culled.
    bool every_block() const override { return !depth_views_.empty(); }

    void add_block(std::span<const std::uint32_t> visible, const BoxColumns& boxes, std::uint32_t first,
                   std::uint32_t length) override {
        if (!visible.empty()) add(visible, boxes, first);
        // Which depth views see each box: one mask a view, a bit a box, from the columns in L1.
        const std::size_t view_count = depth_views_.size();
        std::uint32_t in_view[kMaxViews];
        std::uint32_t seen = 0;
        for (std::size_t v = 0; v < view_count; ++v) {
            in_view[v] = cull_box_mask(depth_views_[v].planes, boxes, length);
            seen |= in_view[v];
        }
        write_view_masks(visible, in_view, first, length);
        if (seen == 0) return;

        // What every view's key of a box shares (material part, winding, mesh), made once for the
        // boxes some depth view sees, and which of them cast (opaque and cutout materials).
        const RenderableSoa& renderables = scene_.renderables;
        const std::uint32_t* const material_of = renderables.material.data();
        const std::uint32_t* const mesh_of = renderables.mesh.data();
        const std::uint8_t* const mirrored = renderables.mirrored.data();
        const std::uint8_t* const switches = renderables.switches.data();
        const std::uint64_t* const shadow_key = shadow_key_.data();
        const std::size_t material_count = shadow_key_.size();
        std::uint64_t shared[kCullBlock];
        std::uint32_t casters = 0;
        for_each_bit(seen, [&](std::uint32_t j) {
            const std::uint32_t object = first + j;
            const std::uint32_t material = material_of[object];
            const std::uint32_t mesh = mesh_of[object];
            if (material >= material_count || mesh >= mesh_count_) {
                throw_missing_ids(object, material_count, mesh_count_, renderables);
            }
            const std::uint64_t part = shadow_key[material];
            shared[j] = part | opaque_object_key_bits(mirrored[object] != 0, mesh, 0);
            // Opaque and cutout materials cast, unless the renderer's cast switch is off.
            casters |= static_cast<std::uint32_t>(part != kNoShadowKey && (switches[object] & kCastsShadows)) << j;
        });

        // Each view's items: its constant key part, the box's shared bits, its own depth bucket.
        reserve_items(view_count * length);
        DrawItem* const items = items_.data();
        std::size_t count = item_count;
        for (std::size_t v = 0; v < view_count; ++v) {
            const std::uint32_t drawn = in_view[v] & casters;
            if (drawn == 0) continue;
            const DepthViewCull& view = depth_views_[v];
            std::uint32_t depth_bucket[kCullBlock];
            depth_buckets(boxes, view.depth_axis, view.depth_offset, depth_bucket);
            for_each_bit(drawn, [&](std::uint32_t j) {
                items[count++] = DrawItem{view.key | shared[j] | depth_bucket[j], first + j, kNoLight};
            });
        }
        depth_view_items += count - item_count;
        item_count = count;
    }

    std::size_t visible_objects = 0;  // in the camera
    std::size_t item_count = 0;       // G-buffer and depth-view items written
    std::size_t depth_view_items = 0; // of which the depth views'

private:
    // Grows the array to exactly what the next stores need: resize fills only the new elements,
    // and within the capacity (a steady scene's) it neither reallocates nor touches the rest.
    void reserve_items(std::size_t more) {
        if (items_.size() < item_count + more) items_.resize(item_count + more);
    }

    // The block's view masks: bit 0 for the camera's visible boxes, bit 1 + v for depth view v's.
    void write_view_masks(std::span<const std::uint32_t> visible, const std::uint32_t* in_view, std::uint32_t first,
                          std::uint32_t length) {
        // Extraction sizes the columns before the first block: the masks follow them.
        if (view_masks_.size() < scene_.renderables.size()) view_masks_.resize(scene_.renderables.size());
        std::uint32_t masks[kCullBlock] = {};
        for (const std::uint32_t object : visible) masks[object - first] = 1u;
        add_view_bits(in_view, depth_views_.size(), masks);
        std::copy_n(masks, length, view_masks_.data() + first);
    }

    const ExtractedScene& scene_;
    const std::vector<RenderQueue>& material_queue_;
    const std::vector<std::uint64_t>& gbuffer_key_;
    const std::vector<std::uint64_t>& shadow_key_;
    std::span<const DepthViewCull> depth_views_;
    std::size_t mesh_count_;
    const ViewInfo& view_;
    std::vector<DrawItem>& items_;
    std::vector<std::uint32_t>& forward_lit_;
    std::vector<std::uint32_t>& view_masks_;
};

} // namespace

MaterialGpu to_gpu(const scene::Material& material) {
    MaterialGpu gpu{};
    gpu.albedo = material.albedo;
    gpu.emission = glm::vec4(material.emission, material.normal_scale);
    const auto slot = [](scene::TextureHandle texture, std::uint32_t fallback) {
        return texture.valid() ? kFirstSceneTexture + texture.id : fallback;
    };
    gpu.albedo_texture = slot(material.albedo_texture, kWhiteTexture);
    gpu.normal_texture = slot(material.normal_map, kFlatNormalTexture);
    gpu.occlusion_texture = slot(material.occlusion_map, kWhiteTexture);
    gpu.emission_texture = slot(material.emission_map, kWhiteTexture);
    gpu.metallic = material.metallic;
    gpu.smoothness = material.smoothness;
    gpu.alpha_cutoff = material.alpha_cutoff;
    gpu.mode = static_cast<std::uint32_t>(material.mode);
    return gpu;
}

void FramePlanner::plan(const ecs::Registry& registry, const scene::MaterialTable& materials,
                        const geometry::MeshLibrary& meshes, const PlanRequest& request, FramePlan& out) {
    // Extract, cull, and classify the visible renderables that fill the G-buffer, in one pass over
    // the renderables: extraction culls each block of boxes it wrote and hands the visible ones to
    // the classifier while their columns are in L1.
    // Depth views test the same blocks against their own planes and add their items to the same
    // array, so the one sort below orders every view's draws.
    capture_ = request.capture.has_value();
    const ViewInfo view = capture_ ? cube_face_view(request.capture->position, request.capture->face,
                                                    request.capture->near_plane, request.capture->far_plane)
                                   : extract_view(registry, request.camera, request.aspect);
    const Frustum frustum = frustum_from_view_projection(view.view_projection);
    // The lights first: the shadowed ones' views are culled with the camera's.
    LightSoa& lights = scene_.lights;
    extract_lights(registry, lights);
    visible_lights_.clear();
    cull_lights(frustum, lights, visible_lights_);
    main_light_ = pick_main_light(lights, visible_lights_);
    const std::size_t shadow_view_budget = kMaxViews - 1 - std::min(request.depth_views.size(), kMaxViews - 1);
    plan_shadows(lights, visible_lights_, main_light_, view, request.view.shadows, shadow_view_budget, shadows_);
    prepare_depth_views(request, out);
    prepare_classify(materials, request);
    VisibleClassifier classifier(scene_, material_queue_, material_gbuffer_key_, material_shadow_key_, depth_views_,
                                 meshes.size(), view, items_, forward_lit_, out.view_masks);
    extract_scene(registry, scene_, out.objects, cull_planes(frustum), classifier);
    items_.resize(classifier.item_count);
    const RenderableSoa& renderables = scene_.renderables;

    out.path = request.view.path;
    out.hdr = request.view.hdr;
    out.path_fallback_reason = request.view.fallback_reason;
    out.hdr_format_fallback_reason = request.view.hdr_format_fallback_reason;
    out.lighting_fallback_reason = request.view.lighting_fallback_reason;
    out.lighting = request.view.lighting;
    const bool deferred_path = request.view.path == RenderingPath::Deferred;
    out.deferred_passes = deferred_path && request.view.debug_view == DebugView::Shaded ? request.view.deferred_passes
                                                                                        : DeferredPasses::Unity;
    out.brdf = request.view.brdf;
    out.hdr_format = request.view.hdr_format;
    out.tier = request.view.tier;
    out.msaa_samples = request.view.msaa_samples;
    out.screen_space_shadows = request.view.shadows.screen_space;
    out.shadow_maps_32bit = request.view.shadows.prefer_32bit_maps;
    out.debug_view = request.view.debug_view;
    out.fxaa = request.view.fxaa;
    out.settings = request.view.settings; // the features' declared settings, resolved
    out.stats = FrameStats{};
    out.instances.clear();
    out.materials.clear();
    out.lights.clear();
    out.light_info.clear();
    out.volume_lights.clear();
    out.probes.clear();
    out.decals.clear();
    out.decals_not_drawn.clear();
    out.batched_vertices.clear();
    out.batched_indices.clear();
    out.passes.clear();
    out.shadows = shadows_.shadows;
    out.shadow_map_size = shadows_.map_size;
    out.shadow_map_layers = shadows_.map_layers;

    write_lights_and_probes(request.view, out);
    out.stats.shadowed_lights = static_cast<std::uint32_t>(shadows_.shadows.size());
    out.stats.shadows_dropped = shadows_.dropped;
    out.stats.renderables = static_cast<std::uint32_t>(renderables.size());
    out.stats.visible_objects = static_cast<std::uint32_t>(classifier.visible_objects);
    out.stats.visible_lights = static_cast<std::uint32_t>(visible_lights_.size());
    out.stats.views = static_cast<std::uint32_t>(out.views.size());
    out.stats.depth_view_items = static_cast<std::uint32_t>(classifier.depth_view_items);
    if (depth_views_.empty()) {
        out.view_masks.clear();
    } else {
        out.view_masks.resize(renderables.size());
    }

    // Each shadow view names its light's slot (the request's own depth views name none).
    const std::size_t first_shadow_view = 1 + request.depth_views.size();
    for (std::size_t v = 0; v < shadows_.views.size(); ++v) {
        out.views[first_shadow_view + v].light = light_slot_[shadows_.view_light[v]];
    }
    ViewPlan& camera = out.views.front(); // the depth views after it are filled already
    camera.kind = ViewKind::Camera;
    camera.constants.view = view.view;
    camera.constants.projection = view.projection;
    camera.constants.view_projection = view.view_projection;
    camera.constants.inverse_view_projection = glm::inverse(view.view_projection);
    camera.constants.eye_position = glm::vec4(view.position, 1.0f);
    camera.near_plane = view.near_plane;
    camera.far_plane = view.far_plane;
    camera.orthographic = view.orthographic;
    camera.size = 0;
    camera.layer = 0;
    camera.map = 0;
    camera.stores_distance = false;
    camera.light = kNoLight;
    camera.constants.depth_params = glm::vec4(0.0f);

    FrameConstants& c = out.constants;
    const Environment& environment = request.environment;
    if (!environment.ambient_from_sky) {
        ambient_ = uniform_ambient_sh(environment.ambient);
        ambient_sky_.reset();
    } else if (const std::array<glm::vec3, 3> sky = {environment.sky_zenith, environment.sky_horizon,
                                                     environment.ground};
               !ambient_sky_ || ambient_sky_->first != sky ||
               ambient_sky_->second != environment.sky_ambient_intensity) {
        // Projected again only when the sky changes: 8192 directions.
        ambient_ = sky_ambient_sh(sky[0], sky[1], sky[2], environment.sky_ambient_intensity);
        ambient_sky_.emplace(sky, environment.sky_ambient_intensity);
    }
    c.ambient_sh = pack_ambient_sh(ambient_);
    c.sky_zenith = glm::vec4(request.environment.sky_zenith, 0.0f);
    c.sky_horizon = glm::vec4(request.environment.sky_horizon, 0.0f);
    c.ground = glm::vec4(request.environment.ground, 0.0f);
    const bool reflections_in_gbuffer = request.view.path == RenderingPath::Deferred &&
                                        request.view.deferred_reflections == DeferredReflections::NoSupport;
    out.reflections_in_gbuffer = reflections_in_gbuffer; // the CPU's copy of c.reflections.y
    c.reflections =
        glm::vec4(request.environment.reflection_intensity, reflections_in_gbuffer ? 1.0f : 0.0f,
                  request.view.probe_box_projection ? 1.0f : 0.0f, request.view.probe_blending ? 1.0f : 0.0f);
    c.main_light_direction = glm::vec4(0.0f);
    c.main_light_color = glm::vec4(0.0f);
    if (main_light_ != kNoLight) {
        c.main_light_direction = glm::vec4(-glm::normalize(lights.direction[main_light_]), 1.0f);
        c.main_light_color = glm::vec4(lights.color[main_light_], 0.0f);
    }
    c.main_light_shadow = glm::vec4(0.0f);
    out.main_light_shadow_kernel = 0;
    if (main_light_ != kNoLight && shadows_.light_shadow[main_light_] != kNoShadow) {
        const std::uint32_t shadow = shadows_.light_shadow[main_light_];
        const std::uint32_t layer = shadows_.screen_layer[main_light_];
        c.main_light_shadow = glm::vec4(layer == kNoShadow ? 0.0f : static_cast<float>(layer + 1),
                                        static_cast<float>(shadow), 1.0f, 0.0f);
        out.main_light_shadow_kernel = shadows_.kernel[shadow];
    }

    out.materials.reserve(materials.size());
    attributes_per_vertex_.clear();
    for (const scene::Material& material : materials.materials()) {
        out.materials.push_back(to_gpu(material));
        // Dynamic batching counts the attributes the shader reads: the tangent only with a normal map.
        attributes_per_vertex_.push_back(material.normal_map.valid() ? 4 : 3);
    }

    // The forward-lit objects' draws, then one sort of every item.
    classify_forward_lit(materials, BaseKeyInputs(renderables, material_queue_.data(), view), request);
    radix_sort(items_, sort_scratch_);

    // The camera's passes, then each depth view's (in view order): the camera's instances, objects
    // and batches come first, the same whether or not depth views exist.
    const bool deferred = request.view.path == RenderingPath::Deferred;
    out.stats.decals = static_cast<std::uint32_t>(scene_.decals.size());
    out.decals_not_drawn = decals_not_drawn(request); // the forward path's reason included
    if (deferred) {
        add_gbuffer_passes(view, meshes, request, out); // planner_decals.cpp: with the decals between
        add_screen_shadow_passes(out);
        // Passes that can change nothing are left out: reflections, lights and the final decode
        // touch only pixels the G-buffer pass drew, and reflections at intensity 0 add nothing.
        const PassPlan* gbuffer = out.find_pass(PassId::GBuffer);
        const bool surfaces = gbuffer && !gbuffer->draws.empty();
        const bool fused = out.deferred_passes == DeferredPasses::Fused;
        if (surfaces && request.view.deferred_reflections == DeferredReflections::BuiltIn &&
            request.environment.reflection_intensity > 0.0f) {
            add_reflection_passes(view, fused, out);
        }
        // LDR: decode the light buffer; fused, the composite, with the light it takes from the lights.
        DrawCommand final_draw{kFullscreenTriangle};
        if (surfaces)
            add_light_passes(view, request.view.lighting, fused && !request.view.hdr ? &final_draw : nullptr, out);
        if (surfaces && !request.view.hdr) add_pass(out, PassId::Final).draws.push_back(final_draw);
        add_fullscreen_pass(out, PassId::Skybox);
        add_geometry_pass(PassId::ForwardOpaque, meshes, request, true, out);
    } else {
        add_geometry_pass(PassId::Depth, meshes, request, false, out);
        add_screen_shadow_passes(out);
        add_geometry_pass(PassId::ForwardBase, meshes, request, true, out);
        add_geometry_pass(PassId::ForwardAdd, meshes, request, true, out);
        add_fullscreen_pass(out, PassId::Skybox);
    }
    add_geometry_pass(PassId::Transparent, meshes, request, true, out);
    if (request.view.hdr) add_fullscreen_pass(out, PassId::Post); // HDR -> 8-bit output
    if (deferred && shadows_.screen_layers > 0) {
        // The forward-only opaque objects' depth, for the screen-space shadows, right after the
        // G-buffer: their base draws exactly (the same geometry, batches included), so the forward
        // opaque pass later meets depths equal to its own and draws over them (less or equal).
        const PassPlan* forward_opaque = out.find_pass(PassId::ForwardOpaque);
        if (forward_opaque) {
            PassPlan depth{PassId::Depth, {}, 0};
            for (const DrawCommand& draw : forward_opaque->draws) {
                if (draw.light == kNoLight) depth.draws.push_back(draw);
            }
            // After the G-buffer's passes (the decals and the objects drawn after them included).
            const auto gbuffer = std::find_if(out.passes.rbegin(), out.passes.rend(), [](const PassPlan& p) {
                return p.id == PassId::GBuffer || p.id == PassId::Decals || p.id == PassId::GBufferNoDecals;
            });
            out.passes.insert(gbuffer == out.passes.rend() ? out.passes.begin() : gbuffer.base(), std::move(depth));
        }
    }
    const auto camera_passes = static_cast<std::ptrdiff_t>(out.passes.size());
    for (std::uint32_t v = 1; v < out.views.size(); ++v) add_depth_view_pass(v, meshes, request, out);
    // Listed in execution order, though: the depth views' passes first (a camera pass may sample
    // their maps), which is also the order the frame debugger numbers events in.
    std::rotate(out.passes.begin(), out.passes.begin() + camera_passes, out.passes.end());

    for (const PassPlan& pass : out.passes) {
        for (const DrawCommand& draw : pass.draws) {
            if (draw.batched_objects > 1) {
                ++out.stats.batches;
                out.stats.batched_objects += draw.batched_objects;
            }
        }
    }
}

static_assert(PassId::GBuffer != PassId{0}, "a G-buffer key is never 0: 0 marks a material the G-buffer skips");

void FramePlanner::prepare_classify(const scene::MaterialTable& materials, const PlanRequest& request) {
    const bool deferred = request.view.path == RenderingPath::Deferred;
    const std::span<const scene::Material> table = materials.materials();
    // items_ is not cleared: the classifier overwrites last frame's items instead of zeroing new ones.
    forward_lit_.clear();
    // Per material, once: its queue and, when its objects go to the G-buffer, their keys' material
    // part (0 otherwise: a G-buffer key's pass field is never 0), so the loop over objects reads a
    // few bytes a material instead of the whole Material.
    material_queue_.resize(table.size());
    material_gbuffer_key_.resize(table.size());
    for (std::size_t i = 0; i < table.size(); ++i) {
        material_queue_[i] = queue_for(table[i].mode);
        const bool in_gbuffer =
            deferred && material_queue_[i] != RenderQueue::Transparent && table[i].supports_deferred;
        material_gbuffer_key_[i] = in_gbuffer ? make_sort_key({.pass = PassId::GBuffer,
                                                               .queue = material_queue_[i],
                                                               .pipeline = kBasePipeline,
                                                               .light = kNoLight,
                                                               .material = static_cast<std::uint32_t>(i)})
                                              : 0;
    }
    // The depth views' part, for their views' opaque and cutout casters in either path, whether or
    // not the material has a deferred pass (every material has a depth pass). Cutout casters keep
    // their own material: the alpha test needs it. Opaque ones all draw with the first opaque
    // material, as Unity batches shadow casters of different materials whose caster pass reads
    // nothing of them: their depth draws then merge across materials.
    material_shadow_key_.clear();
    if (depth_views_.empty()) return;
    material_shadow_key_.resize(table.size());
    std::uint32_t shared_opaque = 0;
    while (shared_opaque < table.size() && material_queue_[shared_opaque] != RenderQueue::Opaque) ++shared_opaque;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const bool opaque = material_queue_[i] == RenderQueue::Opaque;
        material_shadow_key_[i] =
            material_queue_[i] == RenderQueue::Transparent
                ? kNoShadowKey
                : make_sort_key({.view = 0, // each view ORs in its own
                                 .pass = PassId::Shadows,
                                 .queue = material_queue_[i],
                                 .pipeline = kBasePipeline,
                                 .light = kNoLight,
                                 .material = opaque ? shared_opaque : static_cast<std::uint32_t>(i)});
    }
}

void FramePlanner::classify_forward_lit(const scene::MaterialTable& materials, const BaseKeyInputs& keys,
                                        const PlanRequest& request) {
    const RenderableSoa& renderables = scene_.renderables;
    const bool deferred = request.view.path == RenderingPath::Deferred;
    const std::span<const scene::Material> table = materials.materials();
    // Forward-lit objects: per-pixel lights, probes, a base draw and one additive draw per extra light.
    select_pixel_lights(renderables, forward_lit_, scene_.lights, visible_lights_, main_light_,
                        request.view.pixel_light_count, forward_lights_);
    lights_affecting_.assign(renderables.size(), 0);
    object_probes_.resize(renderables.size());
    for (std::size_t k = 0; k < forward_lit_.size(); ++k) {
        const std::uint32_t object = forward_lit_[k];
        const RenderQueue queue = queue_for(table[renderables.material[object]].mode);
        lights_affecting_[object] = forward_lights_.per_pixel[k];
        object_probes_[object] = capture_ ? ObjectProbes{{kNoProbe, kNoProbe}, {0.0f, 0.0f}, 0}
                                          : select_object_probes(scene_.probes, renderables.world_bounds[object]);
        const PassId base_pass = queue == RenderQueue::Transparent ? PassId::Transparent
                                 : deferred                        ? PassId::ForwardOpaque
                                                                   : PassId::ForwardBase;
        // Forward-only objects in the deferred path keep their additive draws in their own pass.
        const PassId add_pass = base_pass == PassId::ForwardBase ? PassId::ForwardAdd : base_pass;
        SortKeyFields fields = keys.fields(object, base_pass);
        items_.push_back(make_draw_item(fields, object));
        // Forward: the depth pre-pass the screen-space shadows read (deferred copies its forward
        // opaque draws instead, see plan()).
        if (base_pass == PassId::ForwardBase && shadows_.screen_layers > 0) {
            SortKeyFields depth = fields;
            depth.pass = PassId::Depth;
            items_.push_back(make_draw_item(depth, object));
        }
        fields.pass = add_pass;
        fields.pipeline = kAddPipeline;
        for (std::uint32_t i = 0; i < forward_lights_.count[k]; ++i) {
            const std::uint32_t slot = light_slot_[forward_lights_.lights[forward_lights_.first[k] + i]];
            fields.light = slot;
            items_.push_back(make_draw_item(fields, object));
        }
    }
}

void FramePlanner::add_geometry_pass(PassId pass, const geometry::MeshLibrary& meshes, const PlanRequest& request,
                                     bool forward_lit, FramePlan& out) {
    add_geometry_pass(pass, pass_range(items_, 0, pass), meshes, request, forward_lit, out);
}

void FramePlanner::add_geometry_pass(PassId pass, std::span<const DrawItem> range, const geometry::MeshLibrary& meshes,
                                     const PlanRequest& request, bool forward_lit, FramePlan& out) {
    if (range.empty()) return;
    const bool gbuffer = pass == PassId::GBuffer || pass == PassId::GBufferNoDecals;
    PassPlan& plan = add_pass(out, pass);
    // Forward lighting samples up to two probes per object, and so does the G-buffer pass under
    // deferred reflections "no support": objects of a draw share theirs.
    const bool gbuffer_probes = gbuffer && request.view.deferred_reflections == DeferredReflections::NoSupport;
    const bool samples_probes = (forward_lit || gbuffer_probes) && !capture_ && scene_.probes.size() > 0;
    if (gbuffer_probes && samples_probes) {
        for (const DrawItem& item : range) {
            object_probes_[item.index] =
                select_object_probes(scene_.probes, scene_.renderables.world_bounds[item.index]);
        }
    }
    BatchingInputs inputs{
        scene_.renderables,
        meshes,
        attributes_per_vertex_,
        forward_lit ? std::span<const std::uint8_t>(lights_affecting_) : std::span<const std::uint8_t>(),
        samples_probes ? std::span<const ObjectProbes>(object_probes_) : std::span<const ObjectProbes>(),
        ids_fit_opaque_key(meshes.size(), attributes_per_vertex_.size())};
    BatchOutput output{plan.draws, out.objects, out.instances, out.batched_vertices, out.batched_indices};
    build_draws(range, inputs, request.batching, output);

    // Queue statistics count objects, not draws: additive draws repeat their object. A draw
    // merges only items of one light, so the objects are those of the draws without a light.
    std::uint32_t objects = 0;
    for (const DrawCommand& draw : plan.draws) {
        if (draw.light == kNoLight) objects += draw.batched_objects;
    }
    switch (pass) {
        case PassId::GBuffer:
        case PassId::GBufferNoDecals:
            out.stats.gbuffer_objects += objects;
            break;
        case PassId::ForwardBase:
            out.stats.forward_objects += objects;
            break;
        case PassId::ForwardOpaque:
            out.stats.forward_opaque_objects += objects;
            break;
        case PassId::Transparent:
            out.stats.transparent_objects += objects;
            break;
        default:
            break;
    }
    if (!samples_probes) return;
    // The batcher wrote the instances in item order, one per item (or one per dynamic batch, its
    // own object, which takes its first item's probes), so walk both together.
    std::size_t item = 0;
    for (const DrawCommand& draw : plan.draws) {
        for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
            ObjectGpu& object = out.objects[out.instances[draw.first_instance + i]];
            const ObjectProbes& probes = object_probes_[range[item + i].index];
            object.probe[0] = probes.count > 0 ? probes.probe[0] : kNoObjectProbe;
            object.probe[1] = probes.count > 1 ? probes.probe[1] : kNoObjectProbe;
            object.probe_weight = probes.count > 0 ? probes.weight[0] : 1.0f;
        }
        item += draw.batched_objects;
    }
}

FramePlan plan_frame(const ecs::Registry& registry, const scene::MaterialTable& materials,
                     const geometry::MeshLibrary& meshes, const PlanRequest& request) {
    FramePlanner planner;
    FramePlan plan;
    planner.plan(registry, materials, meshes, request, plan);
    return plan;
}

} // namespace engine::render
