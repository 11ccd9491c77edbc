#include "engine/render/frame_planner.hpp"

#include <algorithm>
#include <bit>
#include <string>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"
#include "engine/render/culling.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/render/shadow_plan.hpp"

namespace engine::render {
namespace {

// Shader variants in the key's pipeline field: a transparent object's base draw (0) precedes its
// additive draws (1) at equal depth.
constexpr std::uint8_t kBasePipeline = 0;
constexpr std::uint8_t kAddPipeline = 1;

LightGpu to_gpu(const LightSoa& lights, std::uint32_t i) {
    LightGpu gpu{};
    gpu.position_range = glm::vec4(lights.position[i], lights.range[i]);
    const float half_angle = glm::radians(std::clamp(lights.spot_angle_degrees[i], 1.0f, 179.0f) * 0.5f);
    gpu.direction_spot = glm::vec4(glm::normalize(lights.direction[i]), std::cos(half_angle));
    gpu.color_type = glm::vec4(lights.color[i], static_cast<float>(lights.type[i]));
    return gpu;
}

PassPlan& add_pass(FramePlan& plan, PassId id, std::uint32_t view = 0) {
    plan.passes.push_back(PassPlan{id, {}, view});
    return plan.passes.back();
}

// A depth view's constants: where it looks from (the view matrix's inverse translation) and its
// matrices, as the backend binds them.
ViewPlan depth_view_plan(const DepthViewRequest& request) {
    ViewPlan plan;
    plan.kind = ViewKind::Depth;
    plan.constants.view = request.view;
    plan.constants.projection = request.projection;
    plan.constants.view_projection = request.projection * request.view;
    plan.constants.inverse_view_projection = glm::inverse(plan.constants.view_projection);
    plan.constants.eye_position = glm::vec4(glm::vec3(glm::inverse(request.view)[3]), 1.0f);
    plan.near_plane = request.near_plane;
    plan.far_plane = request.far_plane;
    plan.orthographic = request.orthographic;
    plan.size = request.size;
    plan.layer = request.layer;
    plan.map = request.map;
    plan.stores_distance = request.stores_distance;
    plan.constants.depth_params =
        glm::vec4(request.normal_offset, request.stores_distance ? 1.0f / request.far_plane : 0.0f,
                  request.offset_grows_with_distance ? 1.0f : 0.0f, 0.0f);
    return plan;
}

// What the culling loop needs of depth view `view` (its FramePlan::views index). Its depth buckets
// span near..far, not 0..far as the camera's: a cascade's near plane is often pulled far back
// toward the light, so its casters would otherwise crowd into the few top buckets.
DepthViewCull depth_view_cull(const ViewPlan& plan, std::uint32_t view) {
    DepthViewCull cull;
    cull.planes = cull_planes(frustum_from_view_projection(plan.constants.view_projection));
    cull.key = key_layout::kView.encode(view) | key_layout::kPass.encode(static_cast<std::uint64_t>(PassId::Shadows));
    const glm::mat4 to_world = glm::inverse(plan.constants.view);
    const glm::vec3 forward = -glm::normalize(glm::vec3(to_world[2]));
    const float scale = 1.0f / (plan.far_plane - plan.near_plane);
    cull.depth_axis = forward * scale;
    cull.depth_offset = glm::dot(glm::vec3(plan.constants.eye_position), cull.depth_axis) + plan.near_plane * scale;
    return cull;
}

void add_fullscreen_pass(FramePlan& plan, PassId id) {
    add_pass(plan, id).draws.push_back(DrawCommand{kFullscreenTriangle});
}

// An instance of a full-screen or volume draw: the model places the unit mesh; `material` carries
// the light (or probe) index the shader reads. Returns the instance's index.
std::uint32_t add_volume_instance(FramePlan& plan, const glm::mat4& model, std::uint32_t payload) {
    plan.instances.push_back(static_cast<std::uint32_t>(plan.objects.size()));
    plan.objects.push_back(make_object_gpu(model, payload));
    return static_cast<std::uint32_t>(plan.instances.size() - 1);
}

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
        const std::uint8_t* const shadows = renderables.shadows.data();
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
            casters |= static_cast<std::uint32_t>(part != kNoShadowKey && (shadows[object] & kCastsShadows)) << j;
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
    out.lighting = request.view.lighting;
    out.brdf = request.view.brdf;
    out.hdr_format = request.view.hdr_format;
    out.tier = request.view.tier;
    out.msaa_samples = request.view.msaa_samples;
    out.debug_view = request.view.debug_view;
    out.fxaa = request.view.fxaa;
    out.settings = request.view.settings; // the features' declared settings, resolved
    out.stats = FrameStats{};
    out.instances.clear();
    out.materials.clear();
    out.lights.clear();
    out.probes.clear();
    out.batched_vertices.clear();
    out.batched_indices.clear();
    out.passes.clear();
    out.shadows = shadows_.shadows;
    out.shadow_map_size = shadows_.map_size;
    out.shadow_map_layers = shadows_.map_layers;

    // Lights the frame uses, in visible order; draws and volumes refer to their slot.
    light_slot_.assign(lights.size(), kNoLight);
    for (const std::uint32_t light : visible_lights_) {
        light_slot_[light] = static_cast<std::uint32_t>(out.lights.size());
        out.lights.push_back(to_gpu(lights, light));
        out.lights.back().shadow = shadows_.light_shadow[light];
        out.lights.back().screen_layer = shadows_.screen_layer[light];
        switch (lights.type[light]) {
            case scene::LightType::Directional:
                ++out.stats.directional_lights;
                break;
            case scene::LightType::Point:
                ++out.stats.point_lights;
                break;
            case scene::LightType::Spot:
                ++out.stats.spot_lights;
                break;
        }
    }
    // Every probe, in extraction order (what ObjectGpu::probe and the probe boxes index); a
    // capture samples none.
    if (!capture_) {
        const ProbeSoa& probes = scene_.probes;
        for (std::uint32_t p = 0; p < probes.size(); ++p) {
            const std::uint32_t map = probe_map_slot(p);
            out.probes.push_back({glm::vec4(probes.box[p].min, probes.blend_distance[p]),
                                  glm::vec4(probes.box[p].max, probes.box_projection[p] ? 1.0f : 0.0f),
                                  glm::vec4(probes.position[p], map == kNoProbeMap ? -1.0f : float(map))});
        }
    }
    // The probe shown in place of the image, when it exists and has a map (else the image).
    out.shown_map = {};
    const int shown = request.view.shown_probe;
    if (shown >= 0 && static_cast<std::size_t>(shown) < out.probes.size() && out.probes[shown].position_map.w >= 0.0f) {
        out.shown_map = {ShownMap::Kind::EnvironmentMap, static_cast<std::uint32_t>(out.probes[shown].position_map.w),
                         std::min(request.view.shown_probe_mip, kProbeMipSteps)};
    }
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
    if (main_light_ != kNoLight && shadows_.screen_layer[main_light_] != kNoShadow) {
        c.main_light_shadow.x = static_cast<float>(shadows_.screen_layer[main_light_] + 1);
        c.main_light_shadow.y = static_cast<float>(shadows_.light_shadow[main_light_]);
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
    if (deferred) {
        add_geometry_pass(PassId::GBuffer, meshes, request, false, out);
        add_screen_shadow_passes(out);
        // Passes that can change nothing are left out: reflections, lights and the final decode
        // touch only pixels the G-buffer pass drew, and reflections at intensity 0 add nothing.
        const PassPlan* gbuffer = out.find_pass(PassId::GBuffer);
        const bool surfaces = gbuffer && !gbuffer->draws.empty();
        if (surfaces && request.view.deferred_reflections == DeferredReflections::BuiltIn &&
            request.environment.reflection_intensity > 0.0f) {
            add_reflection_passes(view, out);
        }
        if (surfaces) add_light_passes(view, request.view.lighting, out);
        if (surfaces && !request.view.hdr) add_fullscreen_pass(out, PassId::Final); // decode the LDR light buffer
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
            const auto gbuffer = std::find_if(out.passes.begin(), out.passes.end(),
                                              [](const PassPlan& p) { return p.id == PassId::GBuffer; });
            out.passes.insert(gbuffer == out.passes.end() ? out.passes.begin() : gbuffer + 1, std::move(depth));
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

void FramePlanner::prepare_depth_views(const PlanRequest& request, FramePlan& out) {
    const std::size_t requested = request.depth_views.size();
    if (requested > kMaxViews - 1) {
        throw Error("frame plan", "the request has " + std::to_string(requested) + " depth views, but at most " +
                                      std::to_string(kMaxViews - 1) + " fit (kMaxViews = " + std::to_string(kMaxViews) +
                                      " views, the camera included)");
    }
    const std::size_t count = requested + shadows_.views.size();
    out.views.resize(1 + count);
    depth_views_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const DepthViewRequest& depth = i < requested ? request.depth_views[i] : shadows_.views[i - requested];
        if (!(depth.far_plane > depth.near_plane)) {
            throw Error("frame plan", "depth view " + std::to_string(i) + "'s far plane (" +
                                          std::to_string(depth.far_plane) + ") is not beyond its near plane (" +
                                          std::to_string(depth.near_plane) + ")");
        }
        out.views[1 + i] = depth_view_plan(depth);
        depth_views_[i] = depth_view_cull(out.views[1 + i], static_cast<std::uint32_t>(1 + i));
        // The view's own culling volume, when it has one (a cascade's slice, open toward the light).
        if (depth.cull_planes) {
            Frustum frustum{};
            std::copy(depth.cull_planes->begin(), depth.cull_planes->end(), frustum.planes);
            depth_views_[i].planes = cull_planes(frustum);
        }
    }
}

void FramePlanner::add_screen_shadow_passes(FramePlan& out) {
    if (shadows_.screen_layers == 0) return;
    // One full-screen draw per shadowed directional light, in screen layer order.
    PassPlan& pass = add_pass(out, PassId::ScreenShadows);
    pass.draws.resize(shadows_.screen_layers, DrawCommand{kFullscreenTriangle});
    for (const std::uint32_t light : visible_lights_) {
        const std::uint32_t layer = shadows_.screen_layer[light];
        if (layer == kNoShadow) continue;
        pass.draws[layer].light = light_slot_[light];
        pass.draws[layer].break_reason = layer == 0 ? BreakReason::FirstInPass : BreakReason::DifferentLight;
    }
}

void FramePlanner::add_depth_view_pass(std::uint32_t view, const geometry::MeshLibrary& meshes,
                                       const PlanRequest& request, FramePlan& out) {
    const std::span<const DrawItem> range = pass_range(items_, view, PassId::Shadows);
    if (range.empty()) {
        update_map_cache(view, nullptr, out);
        return;
    }
    PassPlan& plan = add_pass(out, PassId::Shadows, view);
    // Depth only: no light limits (empty lights_affecting), no probes.
    BatchingInputs inputs{scene_.renderables,
                          meshes,
                          attributes_per_vertex_,
                          {},
                          {},
                          ids_fit_opaque_key(meshes.size(), attributes_per_vertex_.size())};
    BatchOutput output{plan.draws, out.objects, out.instances, out.batched_vertices, out.batched_indices};
    build_draws(range, inputs, request.batching, output);
    update_map_cache(view, &plan, out);
}

namespace {

// FNV-1a over raw bytes: a change detector for the shadow map cache, not a lookup key.
struct Fnv {
    std::uint64_t hash = 1469598103934665603ull;
    template <typename T>
    void add(const T& value) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
        for (std::size_t i = 0; i < sizeof(T); ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
    }
};

} // namespace

void FramePlanner::update_map_cache(std::uint32_t view, const PassPlan* pass, FramePlan& out) {
    ViewPlan& plan = out.views[view];
    if (plan.light == kNoLight || plan.map < kShadowMapIds || plan.map >= kShadowMapIds + kShadowMapKinds) return;
    const std::size_t kind = plan.map - kShadowMapIds;
    if (static_cast<ShadowMapKind>(kind) == ShadowMapKind::Cascades) return; // they follow the camera
    // The light's part: everything the view draws with (matrices, size, biases, what it stores).
    Fnv light;
    light.add(plan.constants.view_projection);
    light.add(plan.constants.depth_params);
    light.add(plan.size);
    // The casters' part: each draw's state and every object it covers, as drawn.
    Fnv casters;
    if (pass) {
        for (const DrawCommand& draw : pass->draws) {
            casters.add(draw.mesh);
            casters.add(draw.material);
            casters.add(draw.instance_count);
            casters.add(draw.mirrored);
            for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                const ObjectGpu& object = out.objects[out.instances[draw.first_instance + i]];
                casters.add(object.model_rows);
                casters.add(object.material);
            }
            for (std::uint32_t i = 0; i < draw.index_count; ++i) {
                const geometry::Vertex& vertex =
                    out.batched_vertices[draw.vertex_offset + out.batched_indices[draw.first_index + i]];
                casters.add(vertex.position);
            }
        }
    }
    std::vector<CachedLayer>& layers = cached_layers_[kind];
    if (layers.size() <= plan.layer) layers.resize(plan.layer + 1);
    CachedLayer& cached = layers[plan.layer];
    plan.update = !cached.valid                    ? MapUpdate::First
                  : cached.light != light.hash     ? MapUpdate::LightChanged
                  : cached.casters != casters.hash ? MapUpdate::CastersChanged
                                                   : MapUpdate::Unchanged;
    cached = {light.hash, casters.hash, true};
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
    const std::span<const DrawItem> range = pass_range(items_, 0, pass);
    if (range.empty()) return;
    PassPlan& plan = add_pass(out, pass);
    // Forward lighting samples up to two probes per object, and so does the G-buffer pass under
    // deferred reflections "no support": objects of a draw share theirs.
    const bool gbuffer_probes =
        pass == PassId::GBuffer && request.view.deferred_reflections == DeferredReflections::NoSupport;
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

void FramePlanner::add_reflection_passes(const ViewInfo& view, FramePlan& out) {
    // The sky's reflection first over everything, then each visible probe's grown box, larger
    // volumes first, more important ones later (they win).
    PassPlan& pass = add_pass(out, PassId::Reflections);
    pass.draws.push_back(DrawCommand{kFullscreenTriangle});
    const ProbeSoa& probes = scene_.probes;
    const Frustum frustum = frustum_from_view_projection(view.view_projection);
    visible_probes_.clear();
    for (std::uint32_t p = 0; p < probes.size(); ++p) {
        const scene::Bounds grown = grown_box(probes, p);
        if (sphere_visible(frustum, grown.center(), glm::length(grown.half_extents()))) visible_probes_.push_back(p);
    }
    order_probes_for_deferred(probes, visible_probes_, probe_order_);
    for (const std::uint32_t p : probe_order_) {
        if (probe_map_slot(p) == kNoProbeMap) continue; // no map: the sky drawn first stands
        const scene::Bounds grown = grown_box(probes, p);
        // The unit cube spans [-0.5, 0.5]: scale it to the grown box. Its instance's material
        // names the probe (FramePlan::probes).
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), grown.center()), grown.max - grown.min);
        DrawCommand draw{kReflectionProbeBox};
        draw.first_instance = add_volume_instance(out, model, p);
        draw.break_reason = BreakReason::DifferentVolume;
        pass.draws.push_back(draw);
    }
    out.stats.visible_probes = static_cast<std::uint32_t>(probe_order_.size());
}

void FramePlanner::add_light_passes(const ViewInfo& view, LightingMode lighting, FramePlan& out) {
    build_light_volumes(scene_.lights, visible_lights_, view, volumes_, shadows_.light_shadow);
    if (lighting == LightingMode::Tiled) {
        // Every unshadowed visible light, directional ones included, in one dispatch, in the
        // volumes' batch order (so an LDR pixel multiplies its lights in the volumes' order): its
        // instances name the lights as a light volume's do. Shadowed lights stay volumes.
        DrawCommand tiles{kFullscreenTriangle};
        tiles.first_instance = static_cast<std::uint32_t>(out.instances.size());
        tiles.instance_count = 0;
        for (const LightVolumeBatch& batch : volumes_.batches) {
            if (batch.shadowed) continue;
            for (std::uint32_t v = batch.first; v < batch.first + batch.count; ++v) {
                add_volume_instance(out, glm::mat4(1.0f), light_slot_[volumes_.volumes[v].light]);
                ++tiles.instance_count;
            }
        }
        tiles.batched_objects = tiles.instance_count;
        if (tiles.instance_count > 0) add_pass(out, PassId::LightTiles).draws.push_back(tiles);
        out.stats.tiled_lights = tiles.instance_count;
        std::erase_if(volumes_.batches, [](const LightVolumeBatch& batch) { return !batch.shadowed; });
    }
    out.stats.light_volume_batches = static_cast<std::uint32_t>(volumes_.batches.size());
    bool first = true;
    for (const LightVolumeBatch& batch : volumes_.batches) {
        DrawCommand draw;
        draw.mesh = batch.kind == LightVolumeKind::FullScreen ? kFullscreenTriangle
                    : batch.kind == LightVolumeKind::Sphere   ? kLightSphere
                                                              : kLightPyramid;
        draw.first_instance = static_cast<std::uint32_t>(out.instances.size());
        draw.instance_count = batch.count;
        draw.batched_objects = batch.count;
        draw.break_reason = first ? BreakReason::FirstInPass : BreakReason::DifferentVolume;
        first = false;
        for (std::uint32_t v = batch.first; v < batch.first + batch.count; ++v) {
            const LightVolume& volume = volumes_.volumes[v];
            add_volume_instance(out, volume.model, light_slot_[volume.light]);
        }
        // Volumes that don't cross the near plane first mark the pixels whose geometry lies inside
        // them, then shade only those; the others are shaded directly (back faces or full screen).
        draw.stencil_marked = batch.stencil;
        draw.shadowed = batch.shadowed;
        // A shadowed batch has one light: the shaders read it (and its shadows) as the draw's light.
        if (batch.shadowed) draw.light = light_slot_[volumes_.volumes[batch.first].light];
        if (batch.stencil) add_pass(out, PassId::LightStencil).draws.push_back(draw);
        add_pass(out, PassId::Lights).draws.push_back(draw);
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
