#include "engine/render/frame_plan.hpp"

#include "engine/core/error.hpp"

namespace engine::render {

std::string_view lighting_mode_name(LightingMode mode) { return mode == LightingMode::Tiled ? "tiled" : "volumes"; }

std::string_view deferred_passes_name(DeferredPasses passes) {
    return passes == DeferredPasses::Fused ? "fused" : "unity";
}

std::optional<DeferredPasses> deferred_passes_from_name(std::string_view name) {
    if (name == "unity") return DeferredPasses::Unity;
    if (name == "fused") return DeferredPasses::Fused;
    return std::nullopt;
}

std::string_view hdr_format_name(HdrFormat format) { return format == HdrFormat::Rg11B10F ? "r11g11b10f" : "rgba16f"; }

std::optional<HdrFormat> hdr_format_from_name(std::string_view name) {
    if (name == "rgba16f") return HdrFormat::Rgba16F;
    if (name == "r11g11b10f") return HdrFormat::Rg11B10F;
    return std::nullopt;
}

std::string_view pass_name(PassId pass) {
    switch (pass) {
        case PassId::Shadows:
            return "shadows";
        case PassId::GBuffer:
            return "gbuffer";
        case PassId::Decals:
            return "decals";
        case PassId::GBufferNoDecals:
            return "gbufferNoDecals";
        case PassId::Depth:
            return "depth";
        case PassId::ScreenShadows:
            return "screenShadows";
        case PassId::Reflections:
            return "reflections";
        case PassId::LightTiles:
            return "lightTiles";
        case PassId::LightStencil:
            return "lightStencil";
        case PassId::Lights:
            return "lights";
        case PassId::Final:
            return "final";
        case PassId::Skybox:
            return "skybox";
        case PassId::ForwardBase:
            return "forwardBase";
        case PassId::ForwardAdd:
            return "forwardAdd";
        case PassId::ForwardOpaque:
            return "forwardOpaque";
        case PassId::Transparent:
            return "transparent";
        case PassId::Post:
            return "post";
        case PassId::Count:
            break;
    }
    return "unknown";
}

std::string_view light_kind_name(LightKind kind) {
    switch (kind) {
        case LightKind::Directional:
            return "directional";
        case LightKind::Point:
            return "point";
        case LightKind::Spot:
            return "spot";
    }
    return "unknown";
}

std::string_view path_name(RenderingPath path) { return path == RenderingPath::Deferred ? "deferred" : "forward"; }

std::string_view break_reason_name(BreakReason reason) {
    switch (reason) {
        case BreakReason::FirstInPass:
            return "first draw in the pass";
        case BreakReason::DifferentMaterial:
            return "objects have different materials";
        case BreakReason::DifferentMesh:
            return "instancing needs the same mesh";
        case BreakReason::DifferentLight:
            return "objects are lit by different lights";
        case BreakReason::MultipleLights:
            return "objects are affected by multiple lights";
        case BreakReason::TooManyVertices:
            return "mesh has too many vertices or vertex attributes for dynamic batching";
        case BreakReason::BatchFull:
            return "the dynamic batch is full";
        case BreakReason::MirroredScale:
            return "objects have different winding (mirrored scale)";
        case BreakReason::BatchingDisabled:
            return "batching is turned off";
        case BreakReason::DifferentVolume:
            return "a different light volume kind or stencil use";
        case BreakReason::DifferentReceiveShadows:
            return "objects have different \"Receive Shadows\" settings";
        case BreakReason::DifferentReflectionProbes:
            return "objects are affected by different reflection probes";
    }
    return "unknown";
}

std::string_view mesh_label(MeshId mesh) {
    switch (mesh) {
        case kFullscreenTriangle:
            return "full-screen triangle";
        case kDynamicBatch:
            return "dynamic batch";
        case kLightSphere:
            return "light sphere";
        case kLightPyramid:
            return "light pyramid";
        case kUnitCube:
            return "unit cube";
        default:
            return "mesh";
    }
}

std::size_t FramePlan::draw_call_count() const {
    std::size_t total = 0;
    for (const PassPlan& pass : passes) {
        if (pass.view < views.size() && views[pass.view].cached()) continue;
        total += pass.draws.size();
    }
    return total;
}

std::string_view map_update_name(MapUpdate update) {
    switch (update) {
        case MapUpdate::EveryFrame:
            return "everyFrame";
        case MapUpdate::First:
            return "first";
        case MapUpdate::LightChanged:
            return "lightChanged";
        case MapUpdate::CastersChanged:
            return "castersChanged";
        case MapUpdate::Unchanged:
            return "unchanged";
    }
    return "unknown";
}

const ViewPlan& FramePlan::camera() const {
    if (views.empty()) throw Error("frame plan", "the plan has no views (views[0] must be the camera)");
    return views.front();
}

std::string_view view_kind_name(ViewKind kind) {
    switch (kind) {
        case ViewKind::Camera:
            return "camera";
        case ViewKind::Depth:
            return "depth";
    }
    return "?";
}

const PassPlan* FramePlan::find_pass(PassId id) const {
    for (const PassPlan& pass : passes) {
        if (pass.id == id) return &pass;
    }
    return nullptr;
}

} // namespace engine::render
