#pragma once
// Internal to engine/vulkan: the backend's state (Backend::Impl) and the draw recorder, shared by
//   backend.cpp              setup, uploads, the scene set, shader reload, the public calls
//   presenter.cpp            a frame on the device: record (its features through the render graph), submit, present
//   draw_recorder.cpp        binds (skipping repeats) and draws of one plan's DrawCommands
//   pipeline_library.hpp     the pipelines, by typed keys (Impl::pipelines)
//   frame_features.hpp       a frame as features, one file each under features/
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "engine/vulkan/backend.hpp"
#include "engine/vulkan/context.hpp"
#include "engine/vulkan/descriptors.hpp"
#include "engine/vulkan/device_caps.hpp"
#include "engine/vulkan/formats.hpp"
#include "engine/vulkan/frame_setup.hpp"
#include "engine/vulkan/gpu_scene.hpp"
#include "engine/vulkan/pipeline_library.hpp"
#include "engine/vulkan/render_graph.hpp"
#include "engine/vulkan/resources.hpp"
#include "engine/vulkan/shader_compiler.hpp"
#include "engine/vulkan/swapchain.hpp"

namespace engine::vulkan {

inline constexpr std::uint32_t kFramesInFlight = 2;

// What a frame's command buffer draws, counted as it is recorded (the Stats panel and the report).
struct DrawCounters {
    std::uint64_t triangles = 0;
    std::uint64_t vertices = 0;
    std::uint32_t pipeline_binds = 0; // Unity's "SetPass calls"
    void add_draw(std::uint64_t triangle_count, std::uint64_t vertex_count, std::uint32_t instances) {
        triangles += triangle_count * instances;
        vertices += vertex_count * instances;
    }
};

// Where the shading passes' shaders find the shadows (shadows.glsl): set 2, bound by the render
// graph from each pass's declarations (add_shadow_reads). The forward pipelines' layout holds it
// (Backend::Impl::scene_layout), so a forward pass's derived layout is that very layout.
inline constexpr std::uint32_t kShadowSet = 2;
inline constexpr std::uint32_t kShadowMapsBinding = 0;    // render::kShadowMapKinds comparison samplers
inline constexpr std::uint32_t kScreenShadowsBinding = 1; // the screen-space shadows' array

struct FrameSlot {
    OwnedCommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE; // freed with the pool
    OwnedFence fence;
    OwnedSemaphore image_acquired;
    bool in_flight = false;
    Buffer constants;      // FrameConstants, host visible
    Buffer views;          // ViewConstants per view, Impl::view_stride apart (a dynamic uniform buffer), grows
    Buffer objects;        // ObjectGpu[], host visible, grows
    Buffer instances;      // uint32 per instance: index into objects (FramePlan::instances)
    Buffer materials;      // MaterialGpu[], host visible, grows
    Buffer lights;         // LightGpu[], host visible, grows
    Buffer shadows;        // ShadowGpu[], host visible, grows
    Buffer probes;         // ProbeGpu[], host visible, grows
    Buffer batch_vertices; // dynamic batches' world-space vertices
    Buffer batch_indices;
    Buffer readback;       // output pixels for a capture
    Buffer depth_readback; // a depth view's map layer (FrameRequest::capture_depth_view)
    // [0] start, [1] end of the frame's commands, then a pair per timed graph pass (begin_pass/end_pass).
    OwnedQueryPool timestamps;
    bool timestamps_written = false;     // the last submit from this slot wrote them
    std::vector<std::string> pass_names; // the timed passes of that submit, in order
    // This frame's descriptor sets (the scene set and every pass's inputs), reset when the slot's
    // fence has passed.
    DescriptorAllocator descriptors;
    VkDescriptorSet scene_set = VK_NULL_HANDLE; // set 0 of every scene pass, written each frame
    RetireQueue retired;
};

// One frame (or probe capture) while it records: its slot, what its pipelines are made for, its
// output's size and what its command buffer drew. An argument of the recording, not backend state.
struct FrameRecording {
    FrameSlot& slot;
    PipelineFormat format;
    VkExtent2D output{};
    std::optional<VkRect2D> view_rect; // FrameSetup::view_rect
    DrawCounters counters;
};

// ScenePipelineKey::maps of a material's draw: the maps it has (forward_drawing.cpp).
std::uint32_t material_maps(const render::MaterialGpu& material);

// The environment maps (render::kEnvironmentMaps: the sky's at slot 0, the probes' after it): per
// slot a captured cube at the probe's resolution (the faces as rendered, with a full mip chain:
// the prefilter's source), prefiltered into its cube of one cube map array that the shaders
// sample, whose faces are as large as the largest capture (probe_maps.cpp); kEnvironmentFormat.
// Where both kinds of cube rest between the graphs that write them (the sky's draws, a probe's
// face, the prefilter: each imports them so and leaves them so, every mip): sampled by fragment
// shaders, the frames' (set 0, binding 7; the shown map) and the prefilter's. No compute shader
// reads them. Their one-time creation commands leave them so too.
inline constexpr ImportedState kEnvironmentRest{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT};
struct EnvironmentMap {
    std::uint32_t resolution = 0; // face size; 0: not made
    Image captured;               // kEnvironmentFormat cube, full mip chain, SHADER_READ_ONLY between uses
    bool ready = false;           // its cube of the array holds its prefiltered map
};
struct EnvironmentArray {
    std::uint32_t resolution = 0; // face size of every cube
    // How many cubes it holds: slots 0 to cubes - 1, grown as higher slots are prefiltered (or
    // shown), so a scene with few probes does not hold render::kEnvironmentMaps of them.
    std::uint32_t cubes = 0;
    // kEnvironmentFormat cube array (a cube array view even of one cube), render::probe_mip_levels;
    // its views of each (mip, layer) are the prefilter's attachments (Image::attachment_view).
    Image image;
};
// What the environment map passes push per draw (shaders/cube_face.glsl's EnvironmentBlock): 12
// words, which with the layout's one set keeps it within AMD's 13 (its best practices); the
// prefilter's sample count is a pipeline constant (SAMPLES).
struct EnvironmentPushConstants {
    float zenith[3];
    std::uint32_t face;
    float horizon[3];
    float roughness; // perceptual
    float ground[3];
    float source_size; // texels of the source cube's face, mip 0
};
static_assert(sizeof(EnvironmentPushConstants) == 48);

class DrawRecorder;
class UiOverlay;

// The tiled lighting's set 1 (tiled_lighting.glsl): bindings 0..3 as gbuffer_inputs.glsl's, then
// the storage image at kTiledTargetBinding.
inline constexpr std::uint32_t kTiledTargetBinding = 7;
// What the tiled lighting dispatch pushes (tiled_lighting.glsl's TileBlock).
struct TiledPushConstants {
    std::uint32_t first_instance; // the dispatch's lights: objects[instances[first_instance + i]].material
    std::uint32_t light_count;
};
// Every graphics pipeline's one push constant: the draw's light (DrawCommand::light) or probe.
// One range for all, so every pass's layout is compatible with the scene's for set 0.
inline constexpr VkPushConstantRange kDrawPushConstants{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                                        sizeof(std::uint32_t)};
inline constexpr VkPushConstantRange kComputePushConstants{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(TiledPushConstants)};
// How often render() looks at the watched shader files: often enough to feel immediate.
inline constexpr std::chrono::milliseconds kShaderPollInterval{250};

// The most passes a frame times (a timestamp pair each); later ones still get their label.
inline constexpr std::uint32_t kMaxTimedPasses = 32;

struct Backend::Impl {
    BackendOptions options;
    std::string shader_dir;
    ShaderStore shaders; // the build's SPIR-V from shader_dir, or hot-reloaded code in its place
    std::unique_ptr<ShaderWatcher> shader_watcher; // null until watch_shaders()
    ShaderReloadStatus reload_status;
    std::chrono::steady_clock::time_point next_shader_poll{};
    std::unique_ptr<Context> context;
    std::unique_ptr<Swapchain> swapchain;
    VkExtent2D headless_extent{};
    DeviceCaps caps; // what the device can run and its quirks (device_caps.hpp)

    // Every set and pipeline layout: the scene set's, the material textures', and the ones the
    // render graph derives from the passes' declarations.
    std::unique_ptr<DescriptorLayouts> layouts;
    VkDescriptorSetLayout scene_set_layout = VK_NULL_HANDLE;
    VkDescriptorSetLayout shadow_set_layout = VK_NULL_HANDLE; // kShadowSet, as add_shadow_reads declares it
    // Set 0 scene, set 1 material textures, set 2 the shadows: the forward pipelines' layout.
    VkPipelineLayout scene_layout = VK_NULL_HANDLE;
    // The distance between two views' constants in FrameSlot::views: sizeof(ViewConstants) rounded
    // up to the device's minUniformBufferOffsetAlignment.
    VkDeviceSize view_stride = 0;
    OwnedSampler linear_sampler;
    OwnedSampler nearest_sampler;
    Image dummy_texture; // 1x1, bound where a pass's binding has no image this frame
    // 1x1 one-layer arrays for the shadow bindings of a frame without them: a depth map at 1.0
    // (lit) and a screen-space shadow texture at 1.
    Image dummy_shadow_map;
    Image dummy_screen_shadows;
    OwnedSampler shadow_sampler; // comparison (less or equal), linear where the depth map format filters

    // Every pipeline, handed out by typed keys per family (pipeline_library.hpp): pipelines.scene({...}),
    // .deferred, .depth, .tiled, .output, .environment, and a feature's own through .feature.
    PipelineLibrary pipelines;
    // What declaring a frame keeps from frame to frame (the cached shadow maps' layers) and
    // found out for the frame being recorded (frame_features.hpp).
    FrameHistory history;
    FrameDeclared declared;

    std::unique_ptr<GpuScene> gpu_scene; // meshes, textures, the materials' texture sets (set 1 of the scene pipelines)
    // Every image a frame draws into: declared per frame, made and kept (pooled) by the graph.
    RenderGraph graph;
    std::vector<PassTime> last_pass_ms; // per timed pass, of the latest finished frame
    std::array<FrameSlot, kFramesInFlight> frames;
    std::uint32_t frame_index = 0;
    RgbaImage captured;
    DepthMap captured_depth;
    // Reflection probes and the sky (probe_maps.cpp): the environment maps, and what captures use:
    // a frame slot and a render graph of their own (a face's size, not the output's), waited on;
    // the sky's draws, the prefilter and read-backs are a graph of their own too (imported images only).
    std::array<EnvironmentMap, 16> environment_maps; // render::kEnvironmentMaps
    EnvironmentArray environment_array;              // what the frames sample (set 0, binding 7)
    OwnedSampler environment_sampler;                // trilinear, every mip
    // Set 0 the prefilter's source cube (bound by environment_graph), and EnvironmentPushConstants.
    VkPipelineLayout environment_layout = VK_NULL_HANDLE;
    glm::vec4 sky_map_colors[3] = {}; // the sky colours the sky's map was made from
    FrameSlot capture_slot;
    RenderGraph capture_graph;
    RenderGraph environment_graph;
    DescriptorAllocator environment_descriptors;         // environment_graph's sets, free again once it was waited for
    std::optional<FrameSetup::ProbeFace> capturing_face; // set while a capture's graph is declared
    std::unique_ptr<UiOverlay> ui;
    std::uint32_t timestamp_bits = 0; // the queue family's timestampValidBits; 0 = no GPU timing
    std::optional<double> last_gpu_ms;

    explicit Impl(const BackendOptions& opts);
    ~Impl();
    void destroy(); // safe on a half-built Impl: a failed constructor calls it too

    // backend.cpp
    void create_layouts();
    void create_pipelines();
    void create_frame_slots();
    void create_frame_slot(FrameSlot& frame);
    std::uint64_t render_target_bytes() const; // the device memory of the graph's images
    // Before recording: the frame's scene set (set 0: its buffers and the environment maps).
    void write_scene_set(FrameSlot& frame);
    BindingDefaults binding_defaults() const; // the samplers and dummies the graph binds
    void upload_plan_data(FrameSlot& frame, const render::FramePlan& plan);
    // What `plan`'s pipelines are made for on this device (an Error for a BRDF or HDR format it cannot have).
    PipelineFormat pipeline_format(const render::FramePlan& plan) const;
    void record(FrameRecording& frame, RenderGraph& frame_graph, const render::FramePlan& plan,
                const FrameRequest& request, std::optional<std::uint32_t> image);
    void read_timestamps(FrameSlot& frame); // after the slot's fence: its frame's GPU time
    FrameResult render(const render::FramePlan& plan, const FrameRequest& request);
    // Shader hot reload: polls the watcher and, when every changed shader compiled, rebuilds the
    // pipelines that use them and swaps them in. True when something was swapped.
    bool reload_changed_shaders();
    // Every pipeline the backend holds, for hot reload to rebuild the ones a new shader affects.
    template <class Visit>
    void for_each_pipeline(Visit&& visit) {
        pipelines.for_each(visit);
    }

    // probe_maps.cpp
    void create_environment_resources();
    // Compiles, binds and runs environment_graph as it was declared, under `label`; waits for it.
    void run_environment_graph(const char* label);
    // Slot `slot`'s images at `resolution` (made anew, the device idle, when the size changes).
    EnvironmentMap& environment_map(std::uint32_t slot, std::uint32_t resolution);
    // The sky's map (slot 0) from the plan's sky colours, made again when they change.
    void update_sky_map(const render::FrameConstants& constants);
    // Renders a capture plan (forward, HDR, a face's size) into face `face` of slot `slot`'s captured cube.
    void capture_probe_face(const render::FramePlan& plan, std::uint32_t slot, std::uint32_t face,
                            std::uint32_t resolution);
    // The captured cube's mips, then its GGX mip chain into the filtered cube (waits for it).
    void prefilter_environment_map(std::uint32_t slot);
    CubeMapImage read_environment_map(std::uint32_t slot, std::uint32_t mip);
    // The cube array at least `resolution` large (made anew, the device idle, when it grows:
    // then every ready map is prefiltered into it again).
    // The array at least `resolution` texels a face and `cubes` cubes: a new one, black, where it is
    // smaller; the ready maps are copied over (a larger face size prefilters them again).
    void ensure_environment_array(std::uint32_t resolution, std::uint32_t cubes);
    void copy_environment_cubes(const EnvironmentArray& from, const EnvironmentArray& to); // every mip of from's cubes
    // The slot the shaders read for `slot`: itself when ready, else the sky's (0).
    std::uint32_t shown_environment_slot(std::uint32_t slot) const;
};

// Records a plan's draws into one command buffer, skipping binds already bound: after sorting,
// neighbouring draws often share a pipeline, a material's textures and a mesh.
class DrawRecorder {
public:
    DrawRecorder(Backend::Impl& backend, VkCommandBuffer cmd, FrameRecording& frame, const render::FramePlan& plan);

    VkCommandBuffer cmd() const { return cmd_; }
    const render::FramePlan& plan() const { return plan_; }
    // A pass begins: its pipeline layout, bind point and the sets the graph wrote for it (bound
    // now, after set 0 the scene's at the current view when `scene_set`). `shadows_at_set2`: its
    // set 2 is the shadows' (kShadowSet, the forward pipelines' too).
    void begin_pass(VkPipelineLayout layout, VkPipelineBindPoint point,
                    const std::array<VkDescriptorSet, kMaxPassSets>& sets, bool scene_set, bool shadows_at_set2);
    void bind_pipeline(VkPipeline pipeline);
    // The view whose constants the next draws read (PassPlan::view): set 0 again at its offset.
    void bind_view(std::uint32_t view);
    void bind_material_textures(std::uint32_t material); // set 1: the material's textures
    void bind_pass_sets();                               // the pass's own set 1 again, after material textures
    // Something else bound pipelines and sets (the UI overlay): nothing is skipped as bound.
    void forget_bindings();
    // One DrawCommand: a library mesh, a dynamic batch, a light volume or the full-screen triangle,
    // instanced from draw.first_instance (its firstInstance); checks the plan's indices first (an
    // Error, not a crash).
    void draw(const render::PassPlan& pass, const render::DrawCommand& draw);
    // The full-screen triangle of a pass that reads no object (final, skybox, debug view).
    // One triangle over the screen; its instance index is `first_instance` (the fused composite
    // reads its lights from there).
    void draw_fullscreen(std::uint32_t first_instance = 0);

private:
    void bind_scene_set();
    Backend::Impl& backend_;
    VkCommandBuffer cmd_;
    FrameRecording& frame_;
    const render::FramePlan& plan_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipelineBindPoint point_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
    std::array<VkDescriptorSet, kMaxPassSets> pass_sets_{};
    bool scene_set_ = true;
    bool shadows_at_set2_ = false;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorSet set1_ = VK_NULL_HANDLE;
    std::uint32_t view_ = 0;
    render::MeshId mesh_ = render::kNoMesh;
    bool clockwise_ = false;
};

} // namespace engine::vulkan
