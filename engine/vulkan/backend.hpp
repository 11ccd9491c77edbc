#pragma once
// The Vulkan backend's public face: it executes a render::FramePlan. No Vulkan types appear here,
// so the frontend, the game and most tests compile without <vulkan/vulkan.h>.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/assets/image_io.hpp"
#include "engine/assets/scene_asset.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/render/feature_settings.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/render/quality_tiers.hpp"

namespace engine::platform {
class Window;
}

namespace engine::vulkan {

using assets::RgbaImage;

// The debug view and FXAA are the frame plan's view settings (engine/render/debug_view.hpp).
using render::DebugView;

// The deferred path's G-buffer as the report shows it: RT0..RT3 then depth/stencil, as Vulkan format
// names without the VK_FORMAT_ prefix, and the bits per pixel of all five together.
// The device's limits and choices as the engine uses them (a device profile's where one is laid
// over it): the report's "deviceLimits", what the profile tests check took effect.
struct DeviceLimits {
    std::uint64_t min_uniform_buffer_offset_alignment = 0;
    std::uint32_t max_memory_allocation_count = 0;
    std::uint32_t max_push_constants_size = 0;
    std::uint32_t max_image_dimension_2d = 0;
    std::uint32_t timestamp_valid_bits = 0;
    std::vector<int> msaa_samples;          // the sample counts colour, depth and stencil all have
    bool host_visible_device_local = false; // a memory type is both (uploads could skip staging)
    std::string depth_stencil_format;       // the camera's depth/stencil format, by Vulkan's name
};

// Which device this is, as the report and tools/dev gpu-check print it.
struct DeviceIdentity {
    std::string name;           // VkPhysicalDeviceProperties::deviceName
    std::string type;           // "discrete", "integrated", "virtual", "cpu" or "other"
    std::string driver;         // the driver's name and version text
    std::string vulkan_version; // the version the device supports, "1.3.230"
};

struct GBufferInfo {
    std::vector<std::string> targets;
    int bits_per_pixel = 0;
};

struct BackendOptions {
    bool validation = true;             // Khronos validation layer + messenger; errors are counted
    std::string device_preference;      // substring of the device name; empty = discrete GPU, else any
    platform::Window* window = nullptr; // null = headless (offscreen only)
    std::uint32_t width = 1280;         // headless output size; a window uses its framebuffer size
    std::uint32_t height = 720;
    bool vsync = true;
    std::string shader_dir; // empty = the build's shader folder (or $ENGINE_SHADER_DIR)
    // Validation errors are also counted here (null: only inside the backend). The counter outlives
    // the Backend, so a test can read the errors reported while it is destroyed: the validation
    // layer's object tracker reports every object still alive at vkDestroyDevice as an error.
    std::shared_ptr<std::atomic<std::uint32_t>> validation_error_count;
};

// Shader hot reload (watch_shaders): what the last attempt did.
struct ShaderReloadStatus {
    std::uint64_t generation = 0;      // bumps on every successful swap
    std::string error;                 // empty, or glslang's message naming the file (last attempt)
    std::vector<std::string> reloaded; // shader names swapped by the last successful reload
};

// What the backend holds right now, for leak checks: the same after the 10th and the 100th round
// of the same settings switches, or a cache grows on every switch.
struct BackendStats {
    std::int64_t buffers = 0;   // live Buffer objects (frame data, meshes, readback, staging)
    std::int64_t images = 0;    // live Image objects (targets, textures, retired ones not yet freed)
    std::int64_t pipelines = 0; // live pipelines, retired ones included
    // The device memory of the backend's buffers and images (memory_allocator.hpp): VkDeviceMemory
    // objects (blocks and dedicated allocations) and their bytes, and the bytes the resources hold
    // of them (Dear ImGui's own font and buffers not counted).
    std::int64_t device_allocations = 0;
    std::int64_t device_bytes = 0;
    std::int64_t device_used_bytes = 0;
    // VK_EXT_memory_budget's budget and usage of the device-local heaps (from_extension false: the
    // heaps' sizes and device_bytes).
    std::int64_t budget_bytes = 0;
    std::int64_t budget_usage_bytes = 0;
    bool budget_from_extension = false;
    std::uint32_t descriptor_sets = 0; // the frames' descriptor pools plus the material texture sets
    std::uint32_t retired = 0;         // objects waiting in the frame slots' retire queues
};

// The GLSL sources of the build's shaders (<repository>/shaders), for watch_shaders().
std::string default_shader_source_dir();
// The headers the build generated for the shaders (<data>/glsl_generated: specialization_constants.h),
// where watch_shaders() finds what the sources include from outside their folder.
std::string default_shader_include_dir();

// Every setting the frame's features declare (engine/vulkan/frame_features.hpp, Feature::settings),
// each once, in the paths' list order: what render::resolve_view_settings resolves per tier into
// FramePlan::settings, and what the demo's --set, panel and report list. Empty until a feature
// declares one.
std::span<const render::SettingDecl> declared_settings();

struct FrameRequest {
    bool capture = false; // read the output back after this frame (waits for it to finish)
    // Draw the current ImGui draw data (ImGui::Render called this frame) over the output; needs
    // enable_ui(). The UI goes to the window only, unless ui_in_capture puts it in the capture too.
    bool draw_ui = false;
    bool ui_in_capture = false;
    // Also read back this depth view's layer of its depth map (the frame debugger's view of a shadow
    // map; waits for the frame like `capture`). The plan must have that view, of kind Depth, drawn.
    std::optional<std::uint32_t> capture_depth_view;
    // A window only: the scene renders at this rectangle's size into it (window pixels, from the
    // top-left); the rest of the window is cleared and left to the UI (the editor's columns). The
    // capture is the rectangle's scene, without the UI. Clamped to the window; empty: the whole.
    struct ViewRect {
        std::uint32_t x = 0, y = 0, width = 0, height = 0;
    };
    std::optional<ViewRect> view_rect;
};

// A depth view's map as read back: depth 0 (near) .. 1 (far) per texel, rows top to bottom.
struct DepthMap {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<float> depth;
};

// An environment map's mip as read back (Backend::read_environment_map): six faces (+X, -X, +Y,
// -Y, +Z, -Z), each size x size RGBA floats, rows top to bottom.
struct CubeMapImage {
    std::uint32_t size = 0;
    std::array<std::vector<float>, 6> faces;
    // The texel's colour (rgb) of face f at column x, row y.
    std::array<float, 3> texel(std::uint32_t f, std::uint32_t x, std::uint32_t y) const {
        const std::size_t i = (std::size_t(y) * size + x) * 4;
        return {faces[f][i], faces[f][i + 1], faces[f][i + 2]};
    }
};

// GPU time of one of a frame's passes (Backend::Impl::begin_pass names them: "gbuffer",
// "lighting", "forward phases", "forward", "post", ...).
struct PassTime {
    std::string name;
    double ms = 0.0;
};

struct FrameResult {
    bool rendered = false; // false when skipped: minimised window or out-of-date swapchain
    double cpu_record_ms = 0.0;
    // GPU time (timestamp queries) of the latest frame known to be finished: an earlier frame, read
    // when its slot is reused so nothing waits; this frame's own when it was captured. Empty until
    // one has finished, or when the queue has no timestamps (timestampValidBits == 0).
    std::optional<double> gpu_ms;
    // What the frame drew, counted while recording it: triangles and vertices of every draw (times
    // its instances), pipeline binds (Unity's SetPass calls), and the device memory of the frame's
    // render targets (G-buffer, depth, colour, MSAA, output).
    std::uint64_t triangles = 0;
    std::uint64_t vertices = 0;
    std::uint32_t pipeline_binds = 0;
    std::uint64_t render_target_bytes = 0;
    // Per pass, in recording order, of the same finished frame as gpu_ms; empty without timestamps.
    std::vector<PassTime> gpu_pass_ms;
    // The depth views whose map layer this frame drew (FramePlan::views indices); a cached view
    // (MapUpdate::Unchanged) is among them only when the backend no longer held its layer.
    std::vector<std::uint32_t> drawn_depth_views;
};

class Backend {
public:
    explicit Backend(const BackendOptions& options);
    ~Backend();
    Backend(const Backend&) = delete;
    Backend& operator=(const Backend&) = delete;

    // Uploads every library mesh not uploaded yet; GPU meshes mirror the library's indices.
    void upload_meshes(const geometry::MeshLibrary& library);
    // Uploads every texture not uploaded yet: texture i of the list is slot kFirstSceneTexture + i
    // (see render/frame_plan.hpp), mipmaps and sampler included. Throws past kMaxTextures, and for
    // a texture whose pixels were released. `on_uploaded(i)` runs once texture i is on the device
    // and its staging buffer freed, before the next one is staged: the caller may free its pixels
    // there (TextureLibrary::release_pixels), so at most one texture is held twice at a time.
    void upload_textures(std::span<const assets::TextureAsset> textures,
                         const std::function<void(std::size_t)>& on_uploaded = {});

    FrameResult render(const render::FramePlan& plan, const FrameRequest& request = {});
    const RgbaImage& captured() const;
    const DepthMap& captured_depth() const; // of FrameRequest::capture_depth_view

    // Reflection probes (engine/render/probe_capture.hpp). A probe's environment map slot
    // (render::probe_map_slot) is made at `resolution` on its first capture; capture_probe_face
    // renders a capture plan (PlanRequest::capture, capture_view_settings) into one face, and
    // prefilter_probe turns the faces captured so far into the GGX mip chain the frames sample.
    // Both wait for the device. A slot never prefiltered shows the sky's map. The sky's map
    // (slot 0) is made by render() from the plan's sky colours. Throws engine::Error for a bad
    // slot, face or resolution, or a plan that is not a forward HDR capture.
    void capture_probe_face(const render::FramePlan& face_plan, std::uint32_t slot, std::uint32_t face,
                            std::uint32_t resolution);
    void prefilter_probe(std::uint32_t slot);
    bool environment_map_ready(std::uint32_t slot) const;
    // One mip of a slot's prefiltered map, read back (the panel, the frame debugger, the tests).
    CubeMapImage read_environment_map(std::uint32_t slot, std::uint32_t mip);
    std::uint32_t environment_map_mips(std::uint32_t slot) const; // 0 when not made

    // Headless only: the size of the offscreen output.
    void set_output_size(std::uint32_t width, std::uint32_t height);
    std::uint32_t output_width() const;
    std::uint32_t output_height() const;

    std::string device_name() const;
    DeviceIdentity device_identity() const;
    // The device profile laid over the device (test builds, ENGINE_DEVICE_PROFILE): its name; empty: none.
    std::string device_profile() const;
    DeviceLimits device_limits() const;
    // What the device and this backend can do, for picking the default tier and path fallbacks.
    render::DeviceCaps device_caps() const;
    // The G-buffer a deferred frame with this HDR setting renders into (on this device).
    GBufferInfo gbuffer_info(bool hdr, render::HdrFormat hdr_format = render::HdrFormat::Rgba16F) const;
    std::uint32_t validation_errors() const;
    // The validation layer's warnings so far, by message id (Context::validation_warnings).
    std::map<std::string, std::uint32_t> validation_warnings() const;
    bool validation_enabled() const;
    void wait_idle();
    // Whether the queue writes timestamps (FrameResult::gpu_ms).
    bool gpu_timestamps() const;

    // Frees every uploaded mesh and scene texture (after waiting for the device), so the next
    // upload_meshes/upload_textures start again at index 0: switching to another scene world.
    void release_scene();

    // The ImGui overlay (window only): initialises ImGui's GLFW and Vulkan backends for the
    // window. An ImGui context must be current and outlive the Backend. Throws when headless.
    void enable_ui();
    bool ui_enabled() const;
    // Before ImGui::NewFrame each frame: the ImGui backends' new-frame work (input, display size).
    void begin_ui_frame();

    // Shader hot reload. From now on render() polls `source_dir` (the GLSL sources, e.g.
    // default_shader_source_dir()) at most 4 times a second, by file times and sizes. Changed
    // stages, and every stage including a changed file, are compiled with the glslang library;
    // if all compile, their pipelines are rebuilt and swapped in before that frame records (the
    // old ones are retired, never destroyed while a frame in flight uses them). If any fails,
    // nothing is swapped: the last good pipelines stay and status().error holds glslang's message.
    // A header not in `source_dir` is taken from default_shader_include_dir(), the one this
    // program was built with. Throws engine::Error when `source_dir` is not a folder.
    void watch_shaders(const std::string& source_dir);
    // Polls now instead of waiting for render()'s next poll; true when shaders were swapped.
    bool poll_shader_changes();
    const ShaderReloadStatus& shader_reload_status() const;

    BackendStats stats() const;

    struct Impl;
    Impl& impl() { return *impl_; } // for engine/vulkan's own test helpers

private:
    std::unique_ptr<Impl> impl_;
};

} // namespace engine::vulkan
