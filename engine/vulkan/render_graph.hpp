#pragma once
// The render graph: every pass of a frame declares the images it touches (the attachments it draws
// into with their load and store ops, the images it samples, copies from or into) and records its
// commands through one callback. From those declarations the graph
//   1. orders the passes: a pass that reads an image runs after the pass that wrote it, even when it
//      was declared first (a camera pass can be declared before the shadow pass it samples); passes
//      with nothing between them keep their declaration order;
//   2. derives every layout transition and barrier (synchronization2): per subresource (each mip
//      of each layer) it follows the layout and the last write and reads, and puts before each pass
//      exactly the barriers its declarations need (a layout change, a read after a write, a write
//      after a read or write), neighbouring subresources that agree merged into one barrier;
//   3. makes the images and reuses them frame after frame from its pool. It does not hand one
//      image to two resources of a frame whose lifetimes are apart: measured on lavapipe, the LDR
//      deferred output sharing RT0's image made the next frame's G-buffer pass 20% slower (demo
//      scene, 1280x720: 28.6 ms against 23.5 ms), for 4 bytes a pixel saved.
//   4. culls the passes whose outputs nobody reads: a pass runs only when something that must
//      outlive the frame depends on it (a resource marked `keep`, a persistent or imported image it
//      writes, a read back to the host);
//   5. binds the shaders' inputs: an access that names a set and binding is written into that
//      pass's descriptor set, whose layout is derived from the pass's declarations (`bind`, after
//      `realize`; render_graph_bindings.cpp). Nothing counts descriptors by hand.
// Steps 1, 2, 4 and the layouts of 5 (`compile`) are plain data, tested without a device
// (tests/vulkan/render_graph_test.cpp); realizing, binding and recording (`execute`) need one.
// Nothing else in a frame writes a barrier or a descriptor of a pass's inputs; the environment
// maps' sky draws, prefilter and read-back are small graphs of their own (probe_maps.cpp).
//
// Resources live for one frame (contents dropped: their first use must write them) unless marked
// `persistent`, whose contents and layout the graph keeps from frame to frame. Imported images (the
// swapchain's, the environment cubes) come with the layout and stage they arrive in and must be
// left in, every mip and layer.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/vulkan/resources.hpp"

namespace engine::vulkan {

using ResourceId = std::uint32_t;
inline constexpr ResourceId kNoResource = 0xFFFFFFFFu;
inline constexpr std::uint32_t kAllLayers = 0xFFFFFFFFu;
inline constexpr std::uint32_t kAllMips = 0xFFFFFFFFu;
// Every stage a frame touches images in: what a frame's first use of an image waits for (the
// previous frame may still be using it). Named, not ALL_COMMANDS, which would also wait for
// stages no frame uses (and which the vendors' best practices flag).
inline constexpr VkPipelineStageFlags2 kEveryFrameStage =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
    VK_PIPELINE_STAGE_2_TRANSFER_BIT;

enum class ImageShape : std::uint8_t { Image2D, Array2D, Cube };

struct ResourceDesc {
    std::string name; // also the image's debug-utils name
    VkFormat format = VK_FORMAT_UNDEFINED;
    ImageShape shape = ImageShape::Image2D;
    // Absolute extent, or (extent 0 x 0) the output's extent times `scale`.
    VkExtent2D extent{};
    float scale = 1.0f;
    std::uint32_t layers = 1; // Array2D; a cube has 6
    // A mip chain (at most down to 1x1): passes make its levels (blits, draws into one mip).
    std::uint32_t mip_levels = 1;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool persistent = false; // kept across frames (contents and layout); otherwise one frame's
};

// How a pass uses an image.
enum class Use : std::uint8_t {
    ColorAttachment,       // drawn into (read too: loads and blending)
    ResolveTarget,         // receives a multisampled colour attachment's resolve
    DepthStencilWrite,     // depth (and stencil) attachment, writable
    DepthReadStencilWrite, // depth attachment read-only (and may be sampled), stencil writable
    DepthRead,             // depth/stencil attachment, read-only
    Sampled,               // read by fragment shaders
    ComputeSampled,        // read by compute shaders
    Storage,               // loaded from and stored to by compute shaders (a storage image, GENERAL layout)
    StorageWrite,          // stored to by compute shaders, every texel: what was there is not read
    TransferSrc,           // copied or blitted from
    TransferDst,           // copied or blitted into
};

// How a bound image is sampled: the backend's samplers (BindingDefaults).
enum class Filter : std::uint8_t { Nearest, Linear, ShadowCompare, Trilinear };
inline constexpr std::size_t kFilters = 4;
// An image bound where there is no resource this frame: a 1x1 of the right kind (BindingDefaults).
enum class Dummy : std::uint8_t { Texture2D, Array2D, DepthArray };
inline constexpr std::size_t kDummies = 3;
inline constexpr std::uint32_t kNoSet = 0xFFFFFFFFu;
// The most descriptor sets one pass's pipelines use (set 0 .. kMaxPassSets - 1).
inline constexpr std::uint32_t kMaxPassSets = 4;

struct Access {
    ResourceId resource = kNoResource; // kNoResource: a bound dummy or external image (below)
    Use use = Use::Sampled;
    std::uint32_t first_layer = 0;
    std::uint32_t layer_count = kAllLayers;
    // The mips it touches. An attachment is one mip (drawn through a view of first_mip,
    // first_layer); a binding sees every mip (its view is the whole image's).
    std::uint32_t first_mip = 0;
    std::uint32_t mip_count = kAllMips;
    // Attachments: colour, or depth, then stencil.
    VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
    VkAttachmentLoadOp stencil_load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    VkAttachmentStoreOp stencil_store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    VkClearValue clear{};             // for CLEAR loads
    ResourceId resolve = kNoResource; // ColorAttachment: the ResolveTarget it resolves into
    // Shader reads and writes (Sampled, ComputeSampled, Storage, StorageWrite) may name where the
    // shader finds the image: the graph writes it there (at(); see bind()).
    std::uint32_t set = kNoSet;
    std::uint32_t binding = 0;
    std::uint32_t array_element = 0; // a descriptor array's element (the shadow maps' three kinds)
    Filter filter = Filter::Nearest;
    bool layer_view = false;               // bind first_layer as a 2D image, not the whole array
    Dummy dummy = Dummy::Texture2D;        // what is bound when `resource` is kNoResource and no external view
    VkImageView external = VK_NULL_HANDLE; // an image the graph does not track (rests sampled)

    // Where the shader reads it (set, binding), and how.
    Access& at(std::uint32_t set_index, std::uint32_t binding_index, Filter sampler = Filter::Nearest) {
        set = set_index;
        binding = binding_index;
        filter = sampler;
        return *this;
    }
    Access& element(std::uint32_t index) {
        array_element = index;
        return *this;
    }
    Access& layer(std::uint32_t index) { // one layer, bound as a 2D image
        first_layer = index;
        layer_count = 1;
        layer_view = true;
        return *this;
    }
    // The layers it touches (an attachment is drawn into `first`), not bound alone.
    Access& layers(std::uint32_t first, std::uint32_t count = 1) {
        first_layer = first;
        layer_count = count;
        return *this;
    }
    Access& mips(std::uint32_t first, std::uint32_t count = 1) {
        first_mip = first;
        mip_count = count;
        return *this;
    }
};

// Declaring accesses, one call each.
Access color(ResourceId resource, VkAttachmentLoadOp load, VkClearColorValue clear = {},
             VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE);
Access depth_stencil(ResourceId resource, Use use, VkAttachmentLoadOp load, VkAttachmentStoreOp store,
                     VkAttachmentLoadOp stencil_load, VkAttachmentStoreOp stencil_store);
Access sampled(ResourceId resource);
Access compute_sampled(ResourceId resource);
Access storage(ResourceId resource);       // read and written: its contents must be there
Access storage_write(ResourceId resource); // written whole
Access transfer_src(ResourceId resource);
Access transfer_dst(ResourceId resource);
// A binding whose image may be absent this frame: `resource`, or the dummy when kNoResource
// (fragment shaders; compute: set `use` to ComputeSampled).
Access sampled_or(ResourceId resource, Dummy dummy);
// A binding to an image outside the graph, at rest in SHADER_READ_ONLY_OPTIMAL (the environment
// maps): no barrier is derived for it.
Access sampled_external(VkImageView view);

// What an image is in while a use runs.
struct UseState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    bool writes = false;
    bool reads_contents = false; // loads, samples, copies from: the contents must have been written
};
UseState use_state(const Access& access, VkFormat format);
// The layout a shader samples an image of this format in: depth/stencil images are sampled (depth
// aspect) in DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL, so a pass can also test against their
// depth and write their stencil; everything else in SHADER_READ_ONLY_OPTIMAL.
VkImageLayout sampled_layout(VkFormat format);
bool has_stencil(VkFormat format);
bool is_depth(VkFormat format);

// One derived barrier, as plain data (the image is named by its resource).
struct ImageBarrier {
    ResourceId resource = kNoResource;
    std::uint32_t first_layer = 0;
    std::uint32_t layer_count = 1;
    VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 src_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dst_stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
    std::uint32_t first_mip = 0;
    std::uint32_t mip_count = 1;
    bool operator==(const ImageBarrier&) const = default;
};

// The state an imported image arrives in (e.g. the swapchain image: undefined, at the stage the
// acquire semaphore is waited at) and must be left in (present).
struct ImportedState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

// One binding of a derived descriptor set layout (plain data: tests compare them).
struct SetBinding {
    std::uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    std::uint32_t count = 1;
    VkShaderStageFlags stages = 0;
    bool operator==(const SetBinding&) const = default;
};
// A pass's descriptor set `set`, as its declarations make it.
struct SetLayoutDesc {
    std::uint32_t set = 0;
    std::vector<SetBinding> bindings; // by binding number
    bool operator==(const SetLayoutDesc&) const = default;
};

// What a pass's callback gets.
struct PassContext {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D extent{}; // of its attachments (the rendering area)
    // The sets the graph wrote for this pass's bindings, by set number (VK_NULL_HANDLE: none).
    std::array<VkDescriptorSet, kMaxPassSets> sets{};
    std::array<VkDescriptorSetLayout, kMaxPassSets> set_layouts{};
};
using RecordPass = std::function<void(PassContext&)>;

struct PassDesc {
    std::string name; // its debug-utils label and timing name
    std::vector<Access> accesses;
    // False: the graph begins no dynamic rendering instance; the callback records copies or a
    // render pass of its own (the UI overlay). Barriers are derived all the same.
    bool renders = true;
    // The host reads what this pass's transfers wrote (a capture's readback) after the frame's fence.
    bool host_reads = false;
    // Runs even when nothing reads what it writes (work outside the graph's view). Rarely right.
    bool side_effects = false;
};

// What bind() writes where a binding has no resource: the backend's samplers and 1x1 images.
struct BindingDefaults {
    std::array<VkSampler, kFilters> samplers{};
    std::array<VkImageView, kDummies> dummies{};
};
class DescriptorLayouts;   // descriptors.hpp: set layouts made once per description
class DescriptorAllocator; // descriptors.hpp: a frame's sets, from pools it grows

// Labels, times, or otherwise wraps each executed pass (the backend's begin_pass / end_pass).
class PassObserver {
public:
    virtual void begin(VkCommandBuffer cmd, const std::string& name) = 0;
    virtual void end(VkCommandBuffer cmd) = 0;

protected:
    ~PassObserver() = default;
};

class RenderGraph {
public:
    // A new frame: forgets last frame's passes and resources, keeps the image pool and the
    // persistent resources' contents.
    void begin_frame(VkExtent2D output);

    ResourceId create(const ResourceDesc& desc);
    // What `resource` holds at the end of the frame is wanted after it (the output): the passes
    // that make it are not culled.
    void keep(ResourceId resource);
    // An image the graph does not own, for this frame: a bare handle has no views, so passes may
    // only copy from or into it (the swapchain's).
    ResourceId import(const std::string& name, VkImage image, VkFormat format, VkExtent2D extent, ImportedState arrives,
                      ImportedState leaves, std::uint32_t layers = 1, std::uint32_t mip_levels = 1);
    // An engine image the graph does not own, with its views (it must outlive execute): passes may
    // also bind it and draw into any of its mips and layers (Image::attachment_view).
    ResourceId import(const std::string& name, const Image& image, ImportedState arrives, ImportedState leaves);
    void add_pass(PassDesc desc, RecordPass record);

    // Orders the passes and derives the barriers: plain data, no device. Throws engine::Error for a
    // declaration that cannot be met (a frame resource read before anything wrote it, two layouts
    // for one image in one pass, a dependency cycle, a bad resource, layer or mip).
    void compile();
    // The compiled frame: passes in execution order, each with the barriers recorded before it.
    struct CompiledPass {
        std::uint32_t pass = 0; // index in declaration order
        std::vector<ImageBarrier> barriers;
        std::vector<SetLayoutDesc> sets; // its bindings' descriptor sets, by set number
    };
    const std::vector<CompiledPass>& compiled() const { return compiled_; }
    // Barriers after the last pass: imported images into the state they must leave in.
    const std::vector<ImageBarrier>& final_barriers() const { return final_barriers_; }
    const PassDesc& pass(std::uint32_t index) const { return passes_.at(index).desc; }
    // The declared passes compile() left out: nothing kept reads what they write (names, declaration order).
    const std::vector<std::string>& culled() const { return culled_; }
    const ResourceDesc& resource(ResourceId id) const { return resources_.at(id).desc; }

    // Makes or reuses an image for every created resource (after compile). Pool images whose size
    // no longer fits the output are retired into `retired` (a frame in flight may still use them).
    void realize(Context& context, RetireQueue& retired);
    // After realize: makes (or finds) each compiled pass's set layouts, allocates its sets and writes
    // every binding: the resources' images in the layouts their passes use, dummies where absent.
    void bind(VkDevice device, DescriptorLayouts& layouts, DescriptorAllocator& allocator,
              const BindingDefaults& defaults);
    // Whether the persistent resource `name`'s layer (its mip 0) holds what an earlier frame wrote into it.
    bool holds(const std::string& name, std::uint32_t layer) const;
    // The image behind a created resource (after realize) or an image imported with its views;
    // handle(): also a bare imported handle.
    const Image& image(ResourceId id) const;
    VkImage handle(ResourceId id) const;
    // Records every pass: the observer's begin, the barriers, the rendering instance, the
    // callback, its end.
    void execute(VkCommandBuffer cmd, PassObserver& observer);

    // The device memory of every pooled image (the report's render target bytes).
    std::uint64_t pooled_bytes() const;

private:
    struct Resource {
        ResourceDesc desc;
        bool imported = false;
        VkImage imported_image = VK_NULL_HANDLE;
        const Image* imported_views = nullptr; // import(name, image, ...): the image whose views passes use
        VkExtent2D imported_extent{};
        ImportedState arrives, leaves;
        std::size_t pooled = SIZE_MAX; // index into pool_ after realize
        VkImageUsageFlags usage = 0;   // of this frame's uses
        bool kept = false;             // keep(): wanted after the frame
    };
    struct Pass {
        PassDesc desc;
        RecordPass record;
    };
    // Per subresource (a mip of a layer): where it stands while the frame is compiled.
    struct SubresourceState {
        bool known = false; // false: nothing this frame yet
        VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
        VkPipelineStageFlags2 write_stages = VK_PIPELINE_STAGE_2_NONE; // of the last write
        VkAccessFlags2 write_access = VK_ACCESS_2_NONE;
        VkPipelineStageFlags2 read_stages = VK_PIPELINE_STAGE_2_NONE;    // reads since then
        VkPipelineStageFlags2 visible_stages = VK_PIPELINE_STAGE_2_NONE; // the last write is visible to
        VkAccessFlags2 visible_access = VK_ACCESS_2_NONE;
        bool written = false; // this frame (or, persistent, ever)
        // A barrier since the last write made it available: later barriers wait for the stages
        // alone (a source access would also not match the layout the image is in by then).
        bool write_available = false;
    };
    struct PooledImage {
        Image image;
        std::string persistent_name; // non-empty: this persistent resource's own image
        bool output_relative = false;
        VkExtent2D made_for{}; // the output extent it was made at (output-relative ones)
        bool taken = false;    // by a resource of this frame
        std::string named_as;  // its debug-utils name so far
    };

    // Subresources are numbered mip-major: mip * layers + layer (mip 0's are the layers).
    static std::uint32_t subresource_count(const ResourceDesc& desc) { return desc.layers * desc.mip_levels; }
    VkExtent2D extent_of(const Resource& resource) const;
    ImageDesc image_desc(const Resource& resource) const;
    // After realize: retires the idle pool images whose resource got an image of another shape.
    void retire_replaced(const std::vector<ResourceId>& realized, RetireQueue& retired);
    // One subresource of one resource as a pass uses it (its accesses to that mip and layer merged).
    struct SubresourceUse {
        ResourceId resource;
        std::uint32_t mip;
        std::uint32_t layer;
        UseState state;
        std::uint32_t index(const ResourceDesc& desc) const { return mip * desc.layers + layer; }
    };
    // The rest of the graph, split out: render_graph_barriers.cpp derives the barriers,
    // render_graph_bindings.cpp culls and binds.
    static std::vector<SubresourceUse> subresource_uses(const PassDesc& pass, const std::vector<ResourceDesc>& descs);
    // Each pass's uses, per (resource, mip, layer), its accesses merged: made once per compile.
    std::vector<std::vector<SubresourceUse>> pass_uses() const;
    std::vector<std::uint32_t> order_passes(const std::vector<std::vector<SubresourceUse>>& uses) const;
    // The ordered passes less those nothing kept depends on.
    std::vector<std::uint32_t> cull(const std::vector<std::uint32_t>& order,
                                    const std::vector<std::vector<SubresourceUse>>& uses);
    static std::vector<SetLayoutDesc> set_layouts(const PassDesc& pass);
    void add_barriers(const PassDesc& pass, const std::vector<SubresourceUse>& uses,
                      std::vector<std::vector<SubresourceState>>& states, std::vector<ImageBarrier>& out) const;
    // After the last pass: imported images into the state they leave in, persistent ones remembered.
    void finish_states(std::vector<std::vector<SubresourceState>>& states);
    SubresourceState first_state(const Resource& resource, std::uint32_t subresource) const;
    VkImageView attachment_view(ResourceId id, std::uint32_t mip, std::uint32_t layer) const;

    VkExtent2D output_{};
    std::vector<Resource> resources_;
    std::vector<Pass> passes_;
    std::vector<CompiledPass> compiled_;
    std::vector<std::string> culled_;
    std::vector<std::array<VkDescriptorSet, kMaxPassSets>> pass_sets_; // per compiled pass, after bind
    std::vector<std::array<VkDescriptorSetLayout, kMaxPassSets>> pass_set_layouts_;
    std::vector<ImageBarrier> final_barriers_;
    // Persistent resources' subresource states at the end of the last compiled frame, by name.
    std::vector<std::pair<std::string, std::vector<SubresourceState>>> persistent_states_;
    std::vector<std::uint32_t> first_use_; // per resource: the compiled position it is first used at
    std::vector<bool> stored_;             // per resource: a pass stores into it (Use::Storage, StorageWrite)
    std::vector<PooledImage> pool_;
};

} // namespace engine::vulkan
