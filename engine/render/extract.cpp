#include "engine/render/extract.hpp"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"
#include "engine/render/object_writer.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"

namespace engine::render {

namespace {

// The world AABB of a local AABB (Arvo's method, as scene::transform_bounds), written out on the
// matrix columns so it inlines into the extraction loop: this runs once per renderable per frame.
[[maybe_unused]] inline scene::Bounds world_box(const scene::Bounds& local, const glm::mat4& m) {
    const glm::vec3 centre = (local.min + local.max) * 0.5f;
    const glm::vec3 half = (local.max - local.min) * 0.5f;
    const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]), c3(m[3]);
    const glm::vec3 world_centre = c0 * centre.x + c1 * centre.y + c2 * centre.z + c3;
    const glm::vec3 extent = glm::abs(c0) * half.x + glm::abs(c1) * half.y + glm::abs(c2) * half.z;
    return {world_centre - extent, world_centre + extent};
}

// The sign of det(mat3(m)) without forming the determinant's full expression twice.
[[maybe_unused]] inline bool is_mirrored(const glm::mat4& m) {
    return glm::dot(glm::vec3(m[0]), glm::cross(glm::vec3(m[1]), glm::vec3(m[2]))) < 0.0f;
}

#if defined(__SSE2__)
// Lane i of v in all four lanes.
template <int i>
inline __m128 splat(__m128 v) {
    return _mm_shuffle_ps(v, v, _MM_SHUFFLE(i, i, i, i));
}

// (v.y, v.z, v.x) and (v.z, v.x, v.y): a cross product's operands.
inline __m128 yzx(__m128 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 0, 2, 1)); }
inline __m128 zxy(__m128 v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 1, 0, 2)); }
#endif

// The columns that the extraction loop writes, one entry per renderable.
struct RenderableColumns {
    ObjectGpu* objects;
    scene::Bounds* bounds;
    std::uint32_t* mesh;
    std::uint32_t* material;
    std::uint8_t* mirrored;
    std::uint8_t* switches;
};

// One renderable: its GPU object, world box, ids and winding. The SSE path does the box on the
// matrix columns four lanes at a time (the scalar form is world_box above), reusing the columns the
// object write loads: extraction is the frontend's largest step, once per renderable per frame.
[[gnu::always_inline]] inline void extract_renderable(const scene::MeshRef& mesh, std::uint32_t material,
                                                      const glm::mat4& m, const RenderableColumns& out, std::size_t n) {
    out.mesh[n] = mesh.mesh.id;
    out.material[n] = material;
    out.switches[n] = static_cast<std::uint8_t>((mesh.cast_shadows ? kCastsShadows : 0) |
                                                (mesh.receive_shadows ? kReceivesShadows : 0) |
                                                (mesh.receive_decals ? kReceivesDecals : 0));
    // The shaders read the receive switch from the object's material word (kObjectReceivesNoShadows).
    const std::uint32_t object_material = mesh.receive_shadows ? material : material | kObjectReceivesNoShadows;
#if defined(__SSE2__)
    const float* f = &m[0][0];
    const __m128 c0 = _mm_loadu_ps(f);
    const __m128 c1 = _mm_loadu_ps(f + 4);
    const __m128 c2 = _mm_loadu_ps(f + 8);
    const __m128 c3 = _mm_loadu_ps(f + 12);
    // A negative determinant mirrors the mesh, which flips its triangles' winding: is_mirrored's
    // dot(c0, cross(c1, c2)) on the loaded columns, the same products summed in the same order.
    const __m128 cross = _mm_sub_ps(_mm_mul_ps(yzx(c1), zxy(c2)), _mm_mul_ps(yzx(c2), zxy(c1)));
    const __m128 products = _mm_mul_ps(c0, cross);
    const __m128 determinant = _mm_add_ss(_mm_add_ss(products, splat<1>(products)), splat<2>(products));
    out.mirrored[n] = _mm_cvtss_f32(determinant) < 0.0f ? 1 : 0;
    // The local box's corners as two vectors in two loads (Bounds is min.xyz then max.xyz; the
    // fourth lanes are unused), its centre and half size in two operations each, for all axes.
    const float* local = &mesh.local_bounds.min.x;
    const __m128 lo = _mm_loadu_ps(local);                                             // min.x min.y min.z max.x
    const __m128 from_min_z = _mm_loadu_ps(local + 2);                                 // min.z max.x max.y max.z
    const __m128 hi = _mm_shuffle_ps(from_min_z, from_min_z, _MM_SHUFFLE(3, 3, 2, 1)); // max.x max.y max.z max.z
    // An empty local box (min > max on an axis) stays empty (culled), as scene::transform_bounds keeps it.
    if ((_mm_movemask_ps(_mm_cmplt_ps(hi, lo)) & 0x7) != 0) {
        write_object_gpu<true>(&out.objects[n], m, object_material);
        out.bounds[n] = scene::Bounds::empty();
        return;
    }
    const __m128 half = _mm_set1_ps(0.5f);
    const __m128 centre = _mm_mul_ps(_mm_add_ps(lo, hi), half);
    const __m128 extent = _mm_mul_ps(_mm_sub_ps(hi, lo), half);
    const __m128 sign_clear = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
    const __m128 world_centre =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, splat<0>(centre)), _mm_mul_ps(c1, splat<1>(centre))),
                   _mm_add_ps(_mm_mul_ps(c2, splat<2>(centre)), c3));
    const __m128 world_extent = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_and_ps(c0, sign_clear), splat<0>(extent)),
                                                      _mm_mul_ps(_mm_and_ps(c1, sign_clear), splat<1>(extent))),
                                           _mm_mul_ps(_mm_and_ps(c2, sign_clear), splat<2>(extent)));
    const __m128 box_min = _mm_sub_ps(world_centre, world_extent); // x y z _
    const __m128 box_max = _mm_add_ps(world_centre, world_extent); // x y z _
    // Bounds is min.xyz then max.xyz: two overlapping 16-byte stores, no shuffles (extraction is
    // bound by its shuffles). The first leaves junk in max.x, which the second overwrites; the
    // second leaves junk in the next box's min.x, which that box's store overwrites (the column
    // has one element of room past the last box, see extract).
    float* bounds = &out.bounds[n].min.x;
    _mm_storeu_ps(bounds, box_min);
    _mm_storeu_ps(bounds + 3, box_max);
    write_object_gpu<true>(&out.objects[n], m, object_material);
#else
    out.mirrored[n] = is_mirrored(m) ? 1 : 0;
    write_object_gpu(&out.objects[n], m, object_material);
    // An empty local box stays empty (culled), as scene::transform_bounds keeps it.
    out.bounds[n] = mesh.local_bounds.is_empty() ? scene::Bounds::empty() : world_box(mesh.local_bounds, m);
#endif
}

// Culls each block of renderables right after extraction wrote it, while its boxes are in L1, and
// hands the visible ones on (every block, when the receiver asks for them all). Without planes it
// does nothing (plain extraction).
class BlockCuller {
public:
    BlockCuller(const CullPlanes* planes, VisibleRenderables* visible, const scene::Bounds* bounds)
        : planes_(planes),
          visible_(visible),
          bounds_(bounds),
          every_block_(visible != nullptr && visible->every_block()) {}

    // Renderables [first, last) are written; last - first <= kCullBlock.
    void cull(std::size_t first, std::size_t last) {
        if (planes_ == nullptr || first == last) return;
        to_box_columns(bounds_ + first, last - first, columns_);
        const auto block = static_cast<std::uint32_t>(first);
        const std::size_t count = cull_box_columns(*planes_, columns_, last - first, block, indices_);
        if (every_block_) {
            visible_->add_block({indices_, count}, columns_, block, static_cast<std::uint32_t>(last - first));
        } else if (count > 0) {
            visible_->add({indices_, count}, columns_, block);
        }
    }

private:
    const CullPlanes* planes_;
    VisibleRenderables* visible_;
    const scene::Bounds* bounds_;
    bool every_block_;
    BoxColumns columns_;
    std::uint32_t indices_[kCullBlock];
};

// The dense walk over storages that line up. Built twice where the compiler can: for CPUs with
// AVX2 the same SSE code gets the three-operand (VEX) encoding, which drops the register copies
// the two-operand forms need (no FMA: the boxes stay bit for bit those of the default build).
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void extract_dense(std::span<const scene::MeshRef> mesh, std::span<const scene::MaterialRef> material,
                   std::span<const scene::WorldTransform> world, const RenderableColumns& shared_columns,
                   BlockCuller& culler) {
    // A local copy: the compiler then knows the column stores cannot change the column pointers,
    // and keeps them in registers instead of reloading them for every renderable.
    const RenderableColumns columns = shared_columns;
    const std::size_t n = mesh.size();
    for (std::size_t first = 0; first < n; first += kCullBlock) {
        const std::size_t last = std::min(first + kCullBlock, n);
        for (std::size_t i = first; i < last; ++i) {
            extract_renderable(mesh[i], material[i].material.id, world[i].matrix, columns, i);
        }
        culler.cull(first, last);
    }
}

void extract(const ecs::Registry& registry, ExtractedScene& out, std::vector<ObjectGpu>& objects,
             const CullPlanes* planes, VisibleRenderables* visible) {
    RenderableSoa& r = out.renderables;
    auto renderables = registry.view<const scene::MeshRef, const scene::MaterialRef, const scene::WorldTransform>();
    // Sized once, then written by index: five push_backs a renderable cost more than the copies.
    const std::size_t capacity = renderables.candidate_count();
    objects.resize(capacity);
    r.world_bounds.resize(capacity + 1); // + 1: room for the last box's overlapping store
    r.mesh.resize(capacity);
    r.material.resize(capacity);
    r.mirrored.resize(capacity);
    r.switches.resize(capacity);
    const RenderableColumns columns{objects.data(),    r.world_bounds.data(), r.mesh.data(),
                                    r.material.data(), r.mirrored.data(),     r.switches.data()};
    BlockCuller culler(planes, visible, r.world_bounds.data());
    std::size_t n = 0;
    // Fast path: when the renderables lead the material and world storages in the same order
    // (components added together, the usual case; lights and cameras add world transforms after
    // them), walk the dense arrays side by side instead of looking every entity up in the other
    // sets. One comparison of the entity arrays decides it, redone only when a storage's order changed.
    const auto* meshes = registry.find_storage<scene::MeshRef>();
    const auto* materials = registry.find_storage<scene::MaterialRef>();
    const auto* worlds = registry.find_storage<scene::WorldTransform>();
    const auto leads = [](std::span<const ecs::Entity> a, std::span<const ecs::Entity> b) {
        return a.size() <= b.size() && std::equal(a.begin(), a.end(), b.begin());
    };
    bool aligned = false;
    if (meshes && materials && worlds) {
        ExtractedScene::StorageOrder& known = out.storage_order;
        if (known.mesh != meshes->order_version() || known.material != materials->order_version() ||
            known.world != worlds->order_version()) {
            known = {meshes->order_version(), materials->order_version(), worlds->order_version(),
                     leads(meshes->entities(), materials->entities()) && leads(meshes->entities(), worlds->entities())};
        }
        aligned = known.aligned;
    }
    if (aligned) {
        const std::span<const scene::MeshRef> mesh = meshes->components();
        const std::span<const scene::MaterialRef> material = materials->components();
        const std::span<const scene::WorldTransform> world = worlds->components();
        n = mesh.size();
        extract_dense(mesh, material, world, columns, culler);
#if defined(__SSE2__)
        _mm_sfence(); // the streaming object stores are ordered before anything after extraction
#endif
    } else {
        renderables.each(
            [&](const scene::MeshRef& mesh, const scene::MaterialRef& material, const scene::WorldTransform& world) {
                extract_renderable(mesh, material.material.id, world.matrix, columns, n++);
                if (n % kCullBlock == 0) culler.cull(n - kCullBlock, n);
            });
        culler.cull(n - n % kCullBlock, n);
    }
    objects.resize(n);
    r.world_bounds.resize(n);
    r.mesh.resize(n);
    r.material.resize(n);
    r.mirrored.resize(n);
    r.switches.resize(n);

    extract_probes(registry, out.probes);
    extract_decals(registry, out.decals);
}

} // namespace

void extract_probes(const ecs::Registry& registry, ProbeSoa& p) {
    p.clear();
    registry.view<const scene::ReflectionProbe, const scene::WorldTransform>().each(
        [&](const scene::ReflectionProbe& probe, const scene::WorldTransform& world) {
            p.box.push_back(scene::probe_bounds(probe, world.matrix));
            p.importance.push_back(probe.importance);
            p.blend_distance.push_back(probe.blend_distance);
            p.box_projection.push_back(probe.box_projection ? 1 : 0);
            p.position.push_back(scene::world_position(world.matrix));
            p.resolution.push_back(probe.resolution);
            p.clip_planes.push_back({probe.near_plane, probe.far_plane});
            p.type.push_back(probe.type);
            p.refresh.push_back(probe.refresh);
            p.time_slicing.push_back(probe.time_slicing);
        });
}

void extract_decals(const ecs::Registry& registry, DecalSoa& d) {
    d.clear();
    const auto slot = [](scene::TextureHandle texture, std::uint32_t none) {
        return texture.valid() ? kFirstSceneTexture + texture.id : none;
    };
    registry.view<const scene::Decal, const scene::WorldTransform>().each(
        [&](const scene::Decal& decal, const scene::WorldTransform& world) {
            d.world.push_back(world.matrix);
            d.color.push_back(decal.color * glm::vec4(1.0f, 1.0f, 1.0f, decal.opacity));
            d.albedo_map.push_back(slot(decal.albedo_texture, kWhiteTexture));
            d.normal_map.push_back(slot(decal.normal_map, kNoDecalNormalMap));
            d.angle_fade.push_back(decal.angle_fade);
        });
}

void extract_lights(const ecs::Registry& registry, LightSoa& out) {
    out.clear();
    registry.view<const scene::Light, const scene::WorldTransform>().each([&](const scene::Light& light,
                                                                              const scene::WorldTransform& world) {
        out.push_back(light.type, scene::world_position(world.matrix), scene::light_direction(world.matrix),
                      light.color * light.intensity, light.range, light.spot_angle_degrees,
                      LightShadow{light.shadows, light.shadow_strength, light.shadow_bias, light.shadow_normal_bias});
    });
}

void extract_scene(const ecs::Registry& registry, ExtractedScene& out, std::vector<ObjectGpu>& objects) {
    extract(registry, out, objects, nullptr, nullptr);
    extract_lights(registry, out.lights);
}

void extract_scene(const ecs::Registry& registry, ExtractedScene& out, std::vector<ObjectGpu>& objects,
                   const CullPlanes& planes, VisibleRenderables& visible) {
    extract(registry, out, objects, &planes, &visible);
}

ViewInfo extract_view(const ecs::Registry& registry, ecs::Entity camera_entity, float aspect) {
    const auto* camera = registry.alive(camera_entity) ? registry.try_get<scene::Camera>(camera_entity) : nullptr;
    const auto* world =
        registry.alive(camera_entity) ? registry.try_get<scene::WorldTransform>(camera_entity) : nullptr;
    if (!camera || !world) {
        throw Error("frame plan", "the camera entity " + ecs::to_string(camera_entity) +
                                      " needs Camera and WorldTransform components");
    }
    ViewInfo view;
    view.view = scene::view_matrix(world->matrix);
    view.projection = scene::projection_matrix(*camera, aspect);
    view.view_projection = view.projection * view.view;
    view.position = scene::world_position(world->matrix);
    view.forward = scene::world_forward(world->matrix);
    view.near_plane = camera->near_plane;
    view.far_plane = camera->far_plane;
    view.orthographic = camera->orthographic;
    return view;
}

} // namespace engine::render
