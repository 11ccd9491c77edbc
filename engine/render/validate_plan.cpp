#include "engine/render/validate_plan.hpp"

#include <cmath>
#include <string>

#include "engine/core/error.hpp"
#include "engine/render/shadow_plan.hpp"

namespace engine::render {
namespace {

using std::to_string;

[[noreturn]] void fail(const std::string& what) { throw Error("frame plan", what); }

std::string number(float value) {
    // Whole numbers without a fraction ("7", not "7.000000"), so messages read as the indices they are.
    if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e9f) {
        return to_string(static_cast<long long>(value));
    }
    return to_string(value);
}

bool is_builtin_mesh(MeshId mesh) {
    return mesh == kFullscreenTriangle || mesh == kDynamicBatch || mesh == kLightSphere || mesh == kLightPyramid ||
           mesh == kUnitCube;
}

// The passes whose draws the backend records with a material (their pipelines and textures come
// from it) and whose vertex shader reads each instance's object's material and probes.
bool reads_materials(PassId pass) {
    switch (pass) {
        case PassId::Shadows:
        case PassId::GBuffer:
        case PassId::Decals: // a decal's material: its colour and maps
        case PassId::GBufferNoDecals:
        case PassId::Depth:
        case PassId::ForwardBase:
        case PassId::ForwardAdd:
        case PassId::ForwardOpaque:
        case PassId::Transparent:
            return true;
        default:
            return false;
    }
}

// Light volume and tiled-lighting draws: their instances are lights (FramePlan::volume_lights).
bool shades_lights(PassId pass) {
    return pass == PassId::LightStencil || pass == PassId::Lights || pass == PassId::LightTiles;
}

std::string light_kind_of_gpu(float type) {
    if (type == 0.0f) return "0 (directional)";
    if (type == 1.0f) return "1 (point)";
    if (type == 2.0f) return "2 (spot)";
    return number(type);
}

float gpu_type(LightKind kind) { return static_cast<float>(static_cast<int>(kind)); }

void check_views(const FramePlan& plan, const PlanLimits& limits) {
    const std::size_t views = plan.views.size();
    if (views == 0 || views > kMaxViews) {
        fail("the plan has " + to_string(views) + " views (1 to " + to_string(kMaxViews) + ": views[0] is the camera)");
    }
    if (plan.views[0].kind != ViewKind::Camera) fail("views[0] is a depth view; it must be the camera");
    for (std::size_t v = 0; v < views; ++v) {
        const ViewPlan& view = plan.views[v];
        if (view.light != kNoLight && view.light >= plan.lights.size()) {
            fail("view " + to_string(v) + " is the shadow view of light " + to_string(view.light) + " of " +
                 to_string(plan.lights.size()));
        }
        if (view.kind != ViewKind::Depth) continue;
        if (view.size == 0 || view.size > limits.max_image_size) {
            fail("depth view " + to_string(v) + " has a " + to_string(view.size) + " texel map (1 to " +
                 to_string(limits.max_image_size) + ")");
        }
        if (view.layer >= limits.max_image_layers) {
            fail("depth view " + to_string(v) + " draws into layer " + to_string(view.layer) + " of map " +
                 to_string(view.map) + " (0 to " + to_string(limits.max_image_layers - 1) + ")");
        }
        for (std::size_t other = 1; other < v; ++other) {
            const ViewPlan& earlier = plan.views[other];
            if (earlier.kind == ViewKind::Depth && earlier.map == view.map && earlier.size != view.size) {
                fail("depth views " + to_string(other) + " and " + to_string(v) + " of map " + to_string(view.map) +
                     " have sizes " + to_string(earlier.size) + " and " + to_string(view.size) +
                     " (views of one map share its image)");
            }
        }
    }
    for (std::size_t p = 0; p < plan.passes.size(); ++p) {
        const PassPlan& pass = plan.passes[p];
        const std::string name = "pass " + std::string(pass_name(pass.id)) + " (passes[" + to_string(p) + "])";
        if (pass.view >= views) fail(name + " names view " + to_string(pass.view) + " of " + to_string(views));
        if (plan.views[pass.view].kind == ViewKind::Depth && pass.id != PassId::Shadows) {
            fail(name + " draws depth view " + to_string(pass.view) + "; depth views draw only shadow casters");
        }
    }
}

void check_lights(const FramePlan& plan) {
    const std::size_t lights = plan.lights.size();
    if (plan.light_info.size() != lights) {
        fail("light_info has " + to_string(plan.light_info.size()) + " entries for " + to_string(lights) +
             " lights (one each, same index)");
    }
    for (std::size_t i = 0; i < lights; ++i) {
        const LightGpu& light = plan.lights[i];
        const LightInfo& info = plan.light_info[i];
        const std::string name = "light " + to_string(i);
        if (light.color_type.w != gpu_type(info.kind)) {
            fail(name + " is a " + std::string(light_kind_name(info.kind)) +
                 " light in light_info, but its LightGpu::color_type.w is " + light_kind_of_gpu(light.color_type.w));
        }
        if (light.shadow == kNoShadow) {
            if (info.shadow_kernel != 0) {
                fail(name + " has no shadow, but light_info gives it shadow kernel " + to_string(info.shadow_kernel) +
                     " (0 when unshadowed)");
            }
        } else {
            if (light.shadow >= plan.shadows.size()) {
                fail(name + " names shadow " + to_string(light.shadow) + " of " + to_string(plan.shadows.size()));
            }
            if (info.shadow_kernel != 1 && info.shadow_kernel != 3 && info.shadow_kernel != 5) {
                fail(name + " has shadow kernel " + to_string(info.shadow_kernel) + " in light_info (1, 3 or 5)");
            }
            const float filter = plan.shadows[light.shadow].filter.y;
            if (filter != static_cast<float>(info.shadow_kernel)) {
                fail(name + " has shadow kernel " + to_string(info.shadow_kernel) +
                     " in light_info, but its ShadowGpu::filter.y is " + number(filter));
            }
        }
        if (light.screen_layer != kNoShadow) {
            if (!plan.screen_space_shadows) {
                fail(name + " has screen-space shadow layer " + to_string(light.screen_layer) +
                     ", but the plan has no screen-space shadows (screen_space_shadows false)");
            }
            if (light.screen_layer >= kMaxScreenShadowLayers) {
                fail(name + " has screen-space shadow layer " + to_string(light.screen_layer) + " (0 to " +
                     to_string(kMaxScreenShadowLayers - 1) + ")");
            }
            if (info.kind != LightKind::Directional) {
                fail(name + " is a " + std::string(light_kind_name(info.kind)) +
                     " light with a screen-space shadow layer (directional lights only)");
            }
        }
    }
    // The main light's shadow, which the forward base pass and the debug view read: its
    // screen-space layer, or (without the screen-space pass) its cascades with the plan's kernel.
    const glm::vec4& main = plan.constants.main_light_shadow;
    if (main.x > 0.0f) {
        if (!plan.screen_space_shadows) {
            fail("FrameConstants::main_light_shadow names screen-space shadow layer " + number(main.x - 1.0f) +
                 ", but the plan has no screen-space shadows (screen_space_shadows false)");
        }
        if (!(main.x - 1.0f < static_cast<float>(kMaxScreenShadowLayers))) {
            fail("FrameConstants::main_light_shadow names screen-space shadow layer " + number(main.x - 1.0f) +
                 " (0 to " + to_string(kMaxScreenShadowLayers - 1) + ")");
        }
    }
    if (main.x > 0.0f || main.z > 0.0f) {
        if (!(main.y >= 0.0f && main.y < static_cast<float>(plan.shadows.size()))) {
            fail("FrameConstants::main_light_shadow names shadow " + number(main.y) + " of " +
                 to_string(plan.shadows.size()));
        }
    }
    const float kernel = main.z > 0.0f ? plan.shadows[static_cast<std::size_t>(main.y)].filter.y : 0.0f;
    if (static_cast<float>(plan.main_light_shadow_kernel) != kernel) {
        fail("main_light_shadow_kernel is " + to_string(plan.main_light_shadow_kernel) +
             ", but FrameConstants::main_light_shadow gives the main light's shadow kernel " + number(kernel) +
             " (0 when unshadowed)");
    }
}

void check_probes_and_shown_map(const FramePlan& plan, const PlanLimits& limits) {
    for (std::size_t p = 0; p < plan.probes.size(); ++p) {
        const float slot = plan.probes[p].position_map.w;
        if (!(slot < static_cast<float>(limits.environment_maps))) {
            fail("probe " + to_string(p) + " names environment map " + number(slot) + " (slots 0 to " +
                 to_string(limits.environment_maps - 1) + ", or -1 for none)");
        }
    }
    const ShownMap& shown = plan.shown_map;
    switch (shown.kind) {
        case ShownMap::Kind::None:
            break;
        case ShownMap::Kind::EnvironmentMap:
            if (shown.index >= limits.environment_maps) {
                fail("the plan shows environment map " + to_string(shown.index) + " of " +
                     to_string(limits.environment_maps));
            }
            if (shown.mip > kProbeMipSteps) {
                fail("the plan shows mip " + to_string(shown.mip) + " of environment map " + to_string(shown.index) +
                     " (0 to " + to_string(kProbeMipSteps) + ")");
            }
            break;
        case ShownMap::Kind::DepthView:
            if (shown.index >= plan.views.size() || plan.views[shown.index].kind != ViewKind::Depth) {
                fail("the plan shows view " + to_string(shown.index) + "'s depth map, but it is not a depth view (" +
                     to_string(plan.views.size()) + " views)");
            }
            break;
        case ShownMap::Kind::ScreenShadows: {
            const PassPlan* pass = plan.find_pass(PassId::ScreenShadows);
            const std::size_t layers = pass ? pass->draws.size() : 0;
            if (shown.index >= layers) {
                fail("the plan shows screen-space shadow layer " + to_string(shown.index) + " of " + to_string(layers) +
                     " (its screenShadows draws)");
            }
            break;
        }
    }
    if (plan.brdf < 1 || plan.brdf > 3) fail("the plan asks for BRDF" + to_string(plan.brdf) + " (1, 2 or 3)");
}

// One draw's indices; `where` names it ("pass lights (passes[3]), draw 1").
class DrawChecker {
public:
    DrawChecker(const FramePlan& plan, const PlanLimits& limits) : plan_(plan), limits_(limits) {}

    void check(const PassPlan& pass, std::size_t pass_index, const DrawCommand& draw, std::size_t draw_index) {
        pass_ = &pass;
        pass_index_ = pass_index;
        draw_index_ = draw_index;
        if (draw.mesh >= limits_.meshes && !is_builtin_mesh(draw.mesh)) {
            fail(where() + ": mesh " + to_string(draw.mesh) + ", but " + to_string(limits_.meshes) +
                 " meshes are uploaded");
        }
        const bool materials = reads_materials(pass.id);
        if (materials && draw.material >= plan_.materials.size()) {
            fail(where() + ": material " + to_string(draw.material) + " of " + to_string(plan_.materials.size()));
        }
        if (draw.light != kNoLight && draw.light >= plan_.lights.size()) {
            fail(where() + ": light " + to_string(draw.light) + " of " + to_string(plan_.lights.size()));
        }
        // Full-screen draws read no object, except the lights' (a directional light's instance).
        const bool reads_objects = draw.mesh != kFullscreenTriangle || shades_lights(pass.id);
        if (reads_objects && std::uint64_t{draw.first_instance} + draw.instance_count > plan_.instances.size()) {
            fail(where() + ": instances " + to_string(draw.first_instance) + ".." +
                 to_string(std::uint64_t{draw.first_instance} + draw.instance_count) + " of " +
                 to_string(plan_.instances.size()));
        }
        if (materials && reads_objects) check_objects(draw);
        if (draw.mesh == kDynamicBatch) check_batch(draw);
        if (pass.id == PassId::ScreenShadows) {
            if (!plan_.screen_space_shadows) {
                fail(where() +
                     ": a screen-space shadow draw, but the plan has no screen-space shadows "
                     "(screen_space_shadows false)");
            }
            if (draw.light == kNoLight) fail(where() + ": a screen-space shadow draw names no light");
            if (plan_.lights[draw.light].shadow == kNoShadow) {
                fail(where() + ": light " + to_string(draw.light) + " casts no shadow to draw");
            }
        }
        if (shades_lights(pass.id)) check_volume_lights(draw);
        if (draw.mesh == kUnitCube && pass.id == PassId::Reflections) check_probe_box(draw);
        if (pass.id == PassId::Decals) check_decal(draw);
    }

private:
    std::string where() const {
        return "pass " + std::string(pass_name(pass_->id)) + " (passes[" + to_string(pass_index_) + "]), draw " +
               to_string(draw_index_);
    }

    const ObjectGpu& object_of(const DrawCommand& draw, std::uint32_t i) const {
        return plan_.objects[plan_.instances[draw.first_instance + i]]; // both checked before
    }

    // What forward.vert reads of each instance: its material and its two probes.
    void check_objects(const DrawCommand& draw) const {
        for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
            const ObjectGpu& object = object_of(draw, i);
            const std::uint32_t material = object.material & ~kObjectReceivesNoShadows;
            if (material >= plan_.materials.size()) {
                fail(where() + ": instance " + to_string(i) + "'s object " +
                     to_string(plan_.instances[draw.first_instance + i]) + " has material " + to_string(material) +
                     " of " + to_string(plan_.materials.size()));
            }
            for (const std::uint32_t probe : object.probe) {
                if (probe != kNoObjectProbe && probe >= plan_.probes.size()) {
                    fail(where() + ": instance " + to_string(i) + "'s object " +
                         to_string(plan_.instances[draw.first_instance + i]) + " samples probe " + to_string(probe) +
                         " of " + to_string(plan_.probes.size()));
                }
            }
        }
    }

    void check_batch(const DrawCommand& draw) const {
        const std::size_t indices = plan_.batched_indices.size();
        if (std::uint64_t{draw.first_index} + draw.index_count > indices) {
            fail(where() + ": dynamic batch indices " + to_string(draw.first_index) + ".." +
                 to_string(std::uint64_t{draw.first_index} + draw.index_count) + " of " + to_string(indices));
        }
        const std::size_t vertices = plan_.batched_vertices.size();
        for (std::uint32_t i = 0; i < draw.index_count; ++i) {
            const std::uint64_t vertex =
                std::uint64_t{draw.vertex_offset} + plan_.batched_indices[draw.first_index + i];
            if (vertex >= vertices) {
                fail(where() + ": dynamic batch index " + to_string(draw.first_index + i) + " reaches vertex " +
                     to_string(vertex) + " of " + to_string(vertices));
            }
        }
    }

    // Instance i shades plan.lights[volume_lights[first_volume_light + i]]; the shaders read the
    // same light from the instance's object's material.
    void check_volume_lights(const DrawCommand& draw) const {
        const std::size_t listed = plan_.volume_lights.size();
        if (std::uint64_t{draw.first_volume_light} + draw.instance_count > listed) {
            fail(where() + ": volume lights " + to_string(draw.first_volume_light) + ".." +
                 to_string(std::uint64_t{draw.first_volume_light} + draw.instance_count) + " of " + to_string(listed) +
                 " (FramePlan::volume_lights, one per instance)");
        }
        const std::size_t lights = plan_.lights.size();
        for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
            const std::uint32_t light = plan_.volume_lights[draw.first_volume_light + i];
            if (light >= lights) {
                fail(where() + ": instance " + to_string(i) + " shades light " + to_string(light) + " of " +
                     to_string(lights) + " (volume_lights)");
            }
            const std::uint32_t named = object_of(draw, i).material;
            if (named >= lights) {
                fail(where() + ": instance " + to_string(i) + "'s object names light " + to_string(named) + " of " +
                     to_string(lights));
            }
            if (named != light) {
                fail(where() + ": instance " + to_string(i) + "'s object names light " + to_string(named) +
                     ", but volume_lights names light " + to_string(light));
            }
        }
        if (!draw.shadowed) return;
        // A shadowed light is a batch of its own, and the shaders read it as the draw's light.
        if (draw.instance_count != 1) {
            fail(where() + ": a shadowed light volume batch of " + to_string(draw.instance_count) +
                 " instances (a shadowed light is a batch of one)");
        }
        const std::uint32_t light = plan_.volume_lights[draw.first_volume_light];
        if (draw.light != light) {
            fail(where() + ": a shadowed light volume of light " + to_string(light) + " names light " +
                 (draw.light == kNoLight ? std::string("none") : to_string(draw.light)) + " as the draw's");
        }
        if (plan_.lights[light].shadow == kNoShadow) {
            fail(where() + ": a shadowed light volume of light " + to_string(light) + ", which has no shadow");
        }
    }

    void check_decal(const DrawCommand& draw) const {
        if (draw.mesh != kUnitCube)
            fail(where() + ": a decal is drawn as the unit cube, not " + std::string(mesh_label(draw.mesh)));
        if (draw.decal == kNoDecal || draw.decal >= plan_.decals.size()) {
            fail(where() + ": a decal box names decal " +
                 (draw.decal == kNoDecal ? std::string("none") : to_string(draw.decal)) + " of " +
                 to_string(plan_.decals.size()) + " (DrawCommand::decal)");
        }
        if (draw.instance_count == 0) fail(where() + ": a decal box draws no instance");
    }

    void check_probe_box(const DrawCommand& draw) const {
        const std::size_t probes = plan_.probes.size();
        if (draw.probe == kNoProbe) {
            fail(where() + ": a reflection probe box names no probe (DrawCommand::probe; " + to_string(probes) +
                 " probes)");
        }
        if (draw.probe >= probes) {
            fail(where() + ": a reflection probe box names probe " + to_string(draw.probe) + " of " +
                 to_string(probes));
        }
        if (draw.instance_count == 0) fail(where() + ": a reflection probe box draws no instance");
        for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
            const std::uint32_t named = object_of(draw, i).material;
            if (named >= probes) {
                fail(where() + ": instance " + to_string(i) + "'s object names probe " + to_string(named) + " of " +
                     to_string(probes));
            }
            if (named != draw.probe) {
                fail(where() + ": instance " + to_string(i) + "'s object names probe " + to_string(named) +
                     ", but the draw names probe " + to_string(draw.probe));
            }
        }
    }

    const FramePlan& plan_;
    const PlanLimits& limits_;
    const PassPlan* pass_ = nullptr;
    std::size_t pass_index_ = 0;
    std::size_t draw_index_ = 0;
};

} // namespace

void validate_plan(const FramePlan& plan, const PlanLimits& limits) {
    check_views(plan, limits);
    // The shaders index objects with every instance.
    const std::size_t objects = plan.objects.size();
    for (std::size_t i = 0; i < plan.instances.size(); ++i) {
        if (plan.instances[i] >= objects) {
            fail("instance " + to_string(i) + " names object " + to_string(plan.instances[i]) + " of " +
                 to_string(objects));
        }
    }
    check_lights(plan);
    check_probes_and_shown_map(plan, limits);
    DrawChecker draws(plan, limits);
    for (std::size_t p = 0; p < plan.passes.size(); ++p) {
        const PassPlan& pass = plan.passes[p];
        for (std::size_t d = 0; d < pass.draws.size(); ++d) draws.check(pass, p, pass.draws[d], d);
    }
}

} // namespace engine::render
