#pragma once
// The frame plan: the whole frame as plain data, built by the CPU frontend and executed by a backend.
// Nothing in it points back into the ECS; meshes are MeshLibrary indices, materials and objects are
// indices into the plan's own arrays. Tests and the frame report read it exactly as the backend does.
//
// A frame has one or more views of the same world (`views`): the camera is view 0; depth views
// (shadow cascades, spot maps, point cube faces, asked for in PlanRequest::depth_views) follow it.
// Each pass names the view it draws (`PassPlan::view`). The GPU-side records it holds (objects,
// materials, lights, shadows, probes, the view and frame constants) are in gpu_layouts.hpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/geometry/mesh_data.hpp"
#include "engine/render/debug_view.hpp"
#include "engine/render/feature_settings.hpp"
#include "engine/render/gpu_layouts.hpp"

namespace engine::render {

// In execution order inside a view. The names are the ones the frame report uses.
enum class PassId : std::uint8_t {
    Shadows,
    GBuffer,
    // Deferred decals: one box draw per visible decal, blended into the G-buffer's albedo and
    // normals (after the surfaces that receive decals, before any lighting).
    Decals,
    // The G-buffer's objects that receive no decals (MeshRef::receive_decals false), drawn after
    // the decals so they cover what the decals painted behind them. Only in a frame with decals.
    GBufferNoDecals,
    // The camera's depth for screen-space shadows: forward objects (after the G-buffer in
    // deferred). Like ScreenShadows, only in plans with screen_space_shadows.
    Depth,
    ScreenShadows, // one full-screen draw per shadowed directional light: its shadow term per pixel
    Reflections,
    LightTiles, // tiled lighting: one compute dispatch bins the lights into screen tiles and shades
    LightStencil,
    Lights,
    Final,
    Skybox,
    ForwardBase,
    ForwardAdd,
    ForwardOpaque,
    Transparent,
    Post,
    Count
};
inline constexpr std::size_t kPassCount = static_cast<std::size_t>(PassId::Count);
std::string_view pass_name(PassId pass);

enum class RenderingPath : std::uint8_t { Forward, Deferred };
std::string_view path_name(RenderingPath path);

// How the deferred path shades its point, spot and directional lights: Unity's light volumes (a
// mesh per light, stencil-marked), or beyond Unity, tiled: one compute pass (PassId::LightTiles)
// bins the lights into screen tiles by the tile's depth bounds and shades each pixel once with
// its tile's lights. Shadowed lights stay volumes in both (each samples maps of its own).
enum class LightingMode : std::uint8_t { Volumes, Tiled };

// How the deferred path lays out its full-screen work. Unity: Unity's passes as they are (the
// sky's reflection into the reflection buffer, that buffer into RT3, each directional light into
// RT3, the LDR decode into the output: four full-screen draws besides the G-buffer's). Fused
// (beyond Unity, issue 26): one composite draw where geometry was drawn reads the G-buffer once
// and adds the sky's reflection (under the probe boxes' buffer), the first directional light
// and, in LDR, the decoded light buffer; the probe boxes alone fill the reflection buffer.
// The draw-call counts of Unity's table are measured in Unity's layout.
enum class DeferredPasses : std::uint8_t { Unity, Fused };
std::string_view deferred_passes_name(DeferredPasses passes);                   // "unity", "fused"
std::optional<DeferredPasses> deferred_passes_from_name(std::string_view name); // nullopt for others

// An HDR camera's scene colour (and the deferred light buffer, RT3): Unity's tier setting "HDR
// Mode", FP16 (RGBA16F, 64 bits) or R11G11B10 (unsigned floats, 32 bits, no alpha).
enum class HdrFormat : std::uint8_t { Rgba16F, Rg11B10F };
std::string_view hdr_format_name(HdrFormat format); // "rgba16f", "r11g11b10f"
std::optional<HdrFormat> hdr_format_from_name(std::string_view name);
std::string_view lighting_mode_name(LightingMode mode); // "volumes", "tiled"

// Why a draw could not be merged with the one before it (frame-debugger style).
enum class BreakReason : std::uint8_t {
    FirstInPass,               // nothing before it to merge with
    DifferentMaterial,         // objects have different materials
    DifferentMesh,             // instancing needs the same mesh
    DifferentLight,            // forward add: lit by a different light
    MultipleLights,            // forward: objects lit by more than one light are not dynamically batched
    TooManyVertices,           // mesh over the dynamic batching limits (300 vertices, 900 vertex attributes)
    BatchFull,                 // the dynamic batch reached its vertex limit
    MirroredScale,             // different winding: a mirrored (negative determinant) transform
    BatchingDisabled,          // dynamic batching and instancing are both off
    DifferentVolume,           // light volumes: a different kind or stencil use
    DifferentReceiveShadows,   // dynamic batching: one object receives shadows, the other does not
    DifferentReflectionProbes, // forward: the objects sample different reflection probes (or weights, batching)
};
std::string_view break_reason_name(BreakReason reason);

// Draws a backend understands without a mesh from the library.
// How the plan names a mesh: a MeshLibrary index (MeshHandle::id), or one of the meshes below.
using MeshId = std::uint32_t;
inline constexpr MeshId kNoMesh = geometry::MeshHandle::invalid_id;
inline constexpr MeshId kFullscreenTriangle = 0xFFFFFFF0u;
// Geometry from FramePlan::batched_vertices/indices (a dynamic batch, transformed on the CPU).
inline constexpr MeshId kDynamicBatch = 0xFFFFFFF1u;
// The light volume meshes, owned by the backend: exactly make_icosphere(kLightSphereRadius,
// kLightSphereSubdivisions) and make_spot_pyramid(), whose scales light_volumes.hpp derives.
inline constexpr MeshId kLightSphere = 0xFFFFFFF2u;
inline constexpr MeshId kLightPyramid = 0xFFFFFFF3u;
// The unit cube (-0.5..0.5) scaled by its instance's object: a deferred reflection probe's grown
// box, or a decal's box.
inline constexpr MeshId kUnitCube = 0xFFFFFFF4u;
inline constexpr std::uint32_t kNoLight = 0xFFFFFFFFu;
// The most directional lights the fused composite adds (DeferredPasses::Fused): a full-screen batch
// of up to this many unshadowed lights, or one shadowed light.
inline constexpr std::uint32_t kCompositeLights = 4;
inline constexpr std::uint32_t kNoProbe = 0xFFFFFFFFu; // no FramePlan::probes entry
inline constexpr std::uint32_t kNoDecal = 0xFFFFFFFFu; // no FramePlan::decals entry
// Tiled lighting (PassId::LightTiles): the screen is cut into square tiles of this many pixels a
// side; each tile's lights are found from its depth bounds, 256 lights at a time.
inline constexpr std::uint32_t kLightTileSize = 16;

// "mesh" for library meshes, or the name of a built-in draw (full-screen, light sphere, ...).
std::string_view mesh_label(MeshId mesh);

// A light's kind as the CPU knows it (LightGpu::color_type.w holds the same number for the shaders).
enum class LightKind : std::uint8_t { Directional, Point, Spot };
std::string_view light_kind_name(LightKind kind); // "directional", "point", "spot"

// What the planner decided about FramePlan::lights[i], kept beside its GPU record as light_info[i],
// so a backend picks its pipelines from plain fields instead of decoding the shaders' floats.
struct LightInfo {
    LightKind kind = LightKind::Directional;
    // The shadow filter's width in texels: 0 unshadowed (LightGpu::shadow is kNoShadow), 1 hard,
    // 3 or 5 soft (the tent; ShadowGpu::filter.y holds the same for the shaders).
    std::uint32_t shadow_kernel = 0;
};

// What the planner decided about a decal the Decals pass draws (FramePlan::decals), beside its
// box (the draw's instance: the decal's world matrix) and its material (the draw's: colour times
// opacity, the albedo and normal maps' slots).
struct DecalInfo {
    // scene::Decal::angle_fade (degrees): full strength up to x, none from y.
    float angle_fade_start = 180.0f;
    float angle_fade_end = 180.0f;
    bool normal_map = false; // it changes the normals (else only the albedo)
};

// Which shadow map array a shadowed light's maps are layers of (shaders/shadows.glsl binds the
// three as one descriptor array; each has its own resolution).
enum class ShadowMapKind : std::uint8_t { Cascades, Spot, Point };
inline constexpr std::size_t kShadowMapKinds = 3;
// The depth map id (ViewPlan::map) of kind k's views is kShadowMapIds + k, clear of the ids that
// PlanRequest::depth_views name themselves.
inline constexpr std::uint32_t kShadowMapIds = 0x100;
inline constexpr std::size_t kMaxCascades = 4;

// What the frontend saw and did this frame, for stats panels and tests.
struct FrameStats {
    std::uint32_t renderables = 0;     // before culling
    std::uint32_t visible_objects = 0; // after culling
    std::uint32_t gbuffer_objects = 0;
    std::uint32_t forward_objects = 0;        // forward path: opaque and cutout objects
    std::uint32_t forward_opaque_objects = 0; // deferred path: opaque objects without a deferred pass
    std::uint32_t transparent_objects = 0;
    std::uint32_t visible_lights = 0;
    std::uint32_t directional_lights = 0;
    std::uint32_t point_lights = 0;
    std::uint32_t spot_lights = 0;
    std::uint32_t light_volume_batches = 0;
    std::uint32_t tiled_lights = 0; // tiled lighting: the lights the LightTiles dispatch bins and shades
    std::uint32_t visible_probes = 0;
    std::uint32_t batches = 0;         // draws that cover more than one object
    std::uint32_t batched_objects = 0; // objects those draws cover
    std::uint32_t views = 0;           // FramePlan::views: the camera and the depth views
    // The depth views' draw items: one per shadow caster (opaque or cutout) and depth view that sees it.
    std::uint32_t depth_view_items = 0;
    std::uint32_t shadowed_lights = 0; // FramePlan::shadows
    // Visible lights whose shadows were asked for but did not fit the frame's views (kMaxViews).
    std::uint32_t shadows_dropped = 0;
    std::uint32_t decals = 0;         // the scene's decals (scene::Decal)
    std::uint32_t visible_decals = 0; // drawn this frame (PassId::Decals)
};

// What a view is for. The camera draws the shaded image; a depth view draws only depth (the
// shadow casters' pass of a shadow cascade, a spot light's map or a point light's cube face).
enum class ViewKind : std::uint8_t { Camera, Depth };
std::string_view view_kind_name(ViewKind kind);

// The most views a frame has: the view is the sort key's top field and a bit of the renderables'
// view masks.
inline constexpr std::size_t kMaxViews = 32;

// Whether a shadow view's map layer is drawn this frame, and why (the report's shadow updates).
// Spot and point maps are cached: drawn again only when their light or a caster in their view
// changed. Cascades follow the camera and are drawn every frame.
enum class MapUpdate : std::uint8_t {
    EveryFrame,     // the camera, cascades and PlanRequest::depth_views
    First,          // no earlier frame drew this light's map on this layer
    LightChanged,   // the light moved, turned or changed its shadow settings
    CastersChanged, // a caster in the view moved, appeared, left or changed
    Unchanged,      // the layer holds this frame's map already: not drawn
};
std::string_view map_update_name(MapUpdate update);

// One view of the world this frame: where it looks from and where it draws. The camera is view 0
// and draws into the output's targets (output size); a depth view draws into layer `layer` of a
// square depth map of `size` x `size` texels (a cube map's face f is layer f).
struct ViewPlan {
    ViewKind kind = ViewKind::Camera;
    ViewConstants constants{};
    float near_plane = 0.1f;
    float far_plane = 1000.0f;
    bool orthographic = false;
    std::uint32_t size = 0;       // depth views: the map's width and height in texels; 0 for the camera
    std::uint32_t layer = 0;      // depth views: the array layer (or cube face) it draws into
    std::uint32_t map = 0;        // depth views: which depth map; views of one map share its image, a layer each
    bool stores_distance = false; // depth views: writes distance / range (point light faces), not depth
    // Shadow views: the light (FramePlan::lights index) whose cascade, map or cube face this is;
    // kNoLight for the camera and for PlanRequest::depth_views.
    std::uint32_t light = 0xFFFFFFFFu;
    // Unchanged: the backend keeps the layer as an earlier frame drew it (its draws are in the plan
    // and drawn only when the backend no longer holds it, e.g. on its first frame).
    MapUpdate update = MapUpdate::EveryFrame;
    bool cached() const { return update == MapUpdate::Unchanged; }
};

struct DrawCommand {
    MeshId mesh = kNoMesh;
    std::uint32_t material = 0; // index into FramePlan::materials
    // Instance i of the draw is FramePlan::objects[FramePlan::instances[first_instance + i]];
    // first_instance is the draw's firstInstance.
    std::uint32_t first_instance = 0;
    std::uint32_t instance_count = 1;
    std::uint32_t batched_objects = 1; // objects this one draw covers (instances or a dynamic batch)
    BreakReason break_reason = BreakReason::FirstInPass;
    // Forward add, screen-space shadows and shadowed light volumes: index into FramePlan::lights.
    std::uint32_t light = kNoLight;
    bool mirrored = false; // negative-determinant objects: their triangles wind clockwise
    // Light volumes: the LightStencil pass marked this batch's pixels (the same draw there), so
    // the Lights pass shades only where marked; false: shaded through back faces (or full screen).
    bool stencil_marked = false;
    // Light volumes: the batch's one light casts shadows (shadowed lights are drawn one a batch).
    bool shadowed = false;
    // kDynamicBatch only: the range in batched_indices, whose values are relative to vertex_offset.
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    std::uint32_t vertex_offset = 0;
    // Light volume and tiled-lighting draws (PassId::LightStencil, Lights, LightTiles): instance i
    // shades FramePlan::lights[FramePlan::volume_lights[first_volume_light + i]]. The shaders read
    // the same index from the instance's ObjectGpu::material. A marked batch's LightStencil and
    // Lights draws are one draw, so they name the same range.
    std::uint32_t first_volume_light = 0;
    // A deferred reflection probe box (kUnitCube): its probe, a FramePlan::probes index
    // (the shaders read the same from its instance's ObjectGpu::material); kNoProbe for other draws.
    std::uint32_t probe = kNoProbe;
    // A decal's box (PassId::Decals, kUnitCube): its FramePlan::decals entry; kNoDecal for other draws.
    std::uint32_t decal = kNoDecal;
};

// A pass of one view. A depth view has one: PassId::Shadows, its opaque and cutout objects' depth
// (cutout draws name their material: the alpha test needs it).
struct PassPlan {
    PassId id = PassId::ForwardBase;
    std::vector<DrawCommand> draws;
    std::uint32_t view = 0; // index into FramePlan::views: whose constants it binds, whose target it draws into
};

// A map the frame shows in place of the image (the frame debugger's cut inside a shadow pass, as
// Unity's shows the render target being drawn): a depth view's map layer or a screen-space shadow
// layer, as grey; or an environment map's mip as a cross of its six faces (ViewSettings::shown_probe).
struct ShownMap {
    enum class Kind : std::uint8_t { None, DepthView, ScreenShadows, EnvironmentMap };
    Kind kind = Kind::None;
    std::uint32_t index = 0; // the depth view (FramePlan::views), the screen-space shadow layer, or the map slot
    std::uint32_t mip = 0;   // an environment map's
};

struct FramePlan {
    RenderingPath path = RenderingPath::Forward;
    bool hdr = false;
    std::string path_fallback_reason; // empty unless the requested path could not be used
    // Empty unless the view's HDR format or tiled lighting could not be used (ViewSettings').
    std::string hdr_format_fallback_reason;
    std::string lighting_fallback_reason;
    LightingMode lighting = LightingMode::Volumes; // the deferred path's (ViewSettings::lighting)
    // The deferred path's layout this frame: the view's, except that debug views use Unity's
    // (they show its intermediate buffers). In Fused, an LDR frame's Final draw is the composite
    // and carries the lights it adds (its first as `light`, kNoLight: none; the batch as its
    // instances); an HDR frame's first full-screen Lights draw of at most kCompositeLights lights
    // is the composite.
    DeferredPasses deferred_passes = DeferredPasses::Unity;
    HdrFormat hdr_format = HdrFormat::Rgba16F; // with `hdr`
    int brdf = 1; // the Standard shader's BRDF, 1 (high) to 3 (low): the tier's (ViewSettings::brdf)
    int tier = 3;
    int msaa_samples = 1;
    // The tier's "screen space shadows" (ShadowSettings::screen_space): directional lights'
    // shadows come from the ScreenShadows pass (one texel read), else the lighting passes sample
    // the cascades at the fragment's world position themselves (no Depth or ScreenShadows pass).
    bool screen_space_shadows = true;
    // The depth maps' bits (ShadowSettings::prefer_32bit_maps): 32 where the device has a 32-bit
    // depth format it renders and samples, else 16.
    bool shadow_maps_32bit = false;
    // The main light's shadow filter width (LightInfo::shadow_kernel; 0 unshadowed): the forward
    // base pass's pipeline samples its cascades with it when there is no screen-space pass.
    std::uint32_t main_light_shadow_kernel = 0;
    // The view's settings the backend honours: the deferred debug view and FXAA (the deferred
    // path's anti-aliasing, in HDR one pass with the resolve). Forward frames show the shaded image
    // and have MSAA instead.
    DebugView debug_view = DebugView::Shaded;
    bool fxaa = false;
    // Deferred reflections "no support": the G-buffer pass adds each object's reflection itself
    // instead of a reflections pass (FrameConstants::reflections.y holds the same for the
    // shaders). Always false in the forward path, whose base pass adds it.
    bool reflections_in_gbuffer = false;
    // Every feature's declared settings, resolved for this view (ViewSettings::settings): a
    // feature reads its own, e.g. plan.settings.get_float("ssao.radius").
    SettingValues settings;
    ShownMap shown_map; // set by plan_until_event
    FrameStats stats;
    FrameConstants constants{};  // shared by every view
    std::vector<ViewPlan> views; // views[0] is the camera
    // The renderables' objects first (index = the view's renderable index, culled ones included),
    // then one per dynamic batch, light volume and probe box.
    std::vector<ObjectGpu> objects;
    std::vector<std::uint32_t> instances; // indices into objects, in draw order (see DrawCommand)
    std::vector<MaterialGpu> materials;
    std::vector<LightGpu> lights;      // the view's visible lights
    std::vector<LightInfo> light_info; // one per light, same index: its kind and shadow filter
    // The lights the light volume and tiled-lighting draws shade, in instance order
    // (DrawCommand::first_volume_light).
    std::vector<std::uint32_t> volume_lights;
    std::vector<ProbeGpu> probes;  // every reflection probe, in extraction order (none in a capture)
    std::vector<DecalInfo> decals; // the drawn decals, in draw order (DrawCommand::decal)
    // Why the scene's decals are not drawn this frame ("the forward path draws no decals", ...),
    // empty when they are or when the scene has none.
    std::string decals_not_drawn;
    std::vector<ShadowGpu> shadows; // the shadowed lights' (LightGpu::shadow)
    // Each ShadowMapKind's map size (texels, square) and layer count this frame (0: none).
    std::array<std::uint32_t, kShadowMapKinds> shadow_map_size{};
    std::array<std::uint32_t, kShadowMapKinds> shadow_map_layers{};
    std::vector<geometry::Vertex> batched_vertices; // dynamic batches, already in world space
    std::vector<std::uint32_t> batched_indices;
    // Only the passes that run this frame, in execution order: the depth views' (view 1, 2, ...),
    // whose maps camera passes may sample, then the camera's. The backend's render graph orders
    // what it runs by what each pass reads and writes, which keeps this order; the frame debugger
    // numbers events in it.
    std::vector<PassPlan> passes;
    // Per renderable (the objects' first part, same index): bit v set when view v's frustum holds
    // its box (bit 0 = the camera), culled renderables included (0 or depth-view bits only).
    // Filled only when the frame has depth views; empty otherwise (the camera-only frame skips it).
    std::vector<std::uint32_t> view_masks;

    // The draws recorded this frame: a cached shadow view's are not.
    std::size_t draw_call_count() const;
    // views[0]; a plan without views is an error (engine::Error), not a crash.
    const ViewPlan& camera() const;
    const PassPlan* find_pass(PassId id) const;
};

} // namespace engine::render
