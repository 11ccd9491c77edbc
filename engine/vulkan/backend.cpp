#include "engine/vulkan/backend.hpp"

#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <unordered_map>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "engine/platform/window.hpp"
#include "engine/vulkan/context.hpp"
#include "engine/vulkan/pipelines.hpp"
#include "engine/vulkan/resources.hpp"
#include "engine/vulkan/swapchain.hpp"
#include "engine/vulkan/testing.hpp"
#include "engine/vulkan/textures.hpp"

#ifndef ENGINE_DEFAULT_SHADER_DIR
#define ENGINE_DEFAULT_SHADER_DIR "shaders"
#endif

namespace engine::vulkan {
namespace {

constexpr std::uint32_t kFramesInFlight = 2;
// The output is sRGB so shaders write linear colour and the hardware encodes it, as Unity's
// linear colour space does; the HDR scene colour is RGBA16F (Unity's ARGBHalf).
constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kHdrColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    std::uint32_t index_count = 0;
};

// Scene pipelines are created on first use, keyed by shader, blend and colour format.
enum class SceneShader : std::uint8_t { ForwardBase, ForwardAdd, Skybox };
enum class SceneBlend : std::uint8_t { Opaque, Fade, Premultiplied };

std::uint32_t pipeline_key(SceneShader shader, SceneBlend blend, bool hdr) {
    return static_cast<std::uint32_t>(shader) << 8 | static_cast<std::uint32_t>(blend) << 1 | (hdr ? 1u : 0u);
}

SceneBlend blend_for_mode(std::uint32_t material_mode) {
    switch (material_mode) {
        case 2: return SceneBlend::Fade;          // scene::RenderingMode::Fade
        case 3: return SceneBlend::Premultiplied; // scene::RenderingMode::Transparent
        default: return SceneBlend::Opaque;
    }
}

struct FrameSlot {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkSemaphore image_acquired = VK_NULL_HANDLE;
    bool in_flight = false;
    Buffer constants; // FrameConstants, host visible
    Buffer objects;   // ObjectGpu[], host visible, grows
    Buffer materials; // MaterialGpu[], host visible, grows
    Buffer lights;    // LightGpu[], host visible, grows
    Buffer batch_vertices; // dynamic batches' world-space vertices
    Buffer batch_indices;
    Buffer readback;  // output pixels for a capture
    VkDescriptorSet scene_set = VK_NULL_HANDLE;
    VkDescriptorSet post_set = VK_NULL_HANDLE;
    RetireQueue retired;
};

struct Targets {
    VkExtent2D extent{};
    Image output;    // kOutputFormat: what is presented, captured and written to PNG
    Image hdr_color; // kHdrColorFormat: the scene colour when the camera is HDR
    Image depth;     // depth + stencil
};

std::string default_shader_dir() {
    if (const char* env = std::getenv("ENGINE_SHADER_DIR"); env && *env) return env;
    return ENGINE_DEFAULT_SHADER_DIR;
}

// Grows a host-visible buffer to at least `bytes`; the old one is safe to drop because the slot's
// fence has been waited on before this is called.
void ensure_capacity(Context& context, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage) {
    const VkDeviceSize wanted = bytes < 256 ? 256 : bytes;
    if (buffer && buffer.size() >= wanted) return;
    VkDeviceSize size = buffer ? buffer.size() : 256;
    while (size < wanted) size *= 2;
    buffer = Buffer(context, size, usage, true);
}

} // namespace

struct Backend::Impl {
    BackendOptions options;
    std::string shader_dir;
    std::unique_ptr<Context> context;
    std::unique_ptr<Swapchain> swapchain;
    VkExtent2D headless_extent{};

    VkDescriptorSetLayout scene_set_layout = VK_NULL_HANDLE;
    VkDescriptorSetLayout post_set_layout = VK_NULL_HANDLE;
    VkPipelineLayout scene_layout = VK_NULL_HANDLE;
    VkPipelineLayout post_layout = VK_NULL_HANDLE;
    VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
    VkSampler linear_sampler = VK_NULL_HANDLE;

    std::unordered_map<std::uint32_t, Pipeline> scene_pipelines; // see pipeline_key()
    Pipeline post;

    std::vector<GpuMesh> meshes;
    std::unique_ptr<TextureTable> textures; // set 1 of the scene pipelines
    Targets targets;
    std::array<FrameSlot, kFramesInFlight> frames;
    std::uint32_t frame_index = 0;
    RgbaImage captured;

    explicit Impl(const BackendOptions& opts);
    ~Impl() { destroy(); }
    void destroy(); // safe on a half-built Impl: a failed constructor calls it too

    void create_layouts();
    void create_pipelines();
    VkPipeline scene_pipeline(SceneShader shader, SceneBlend blend, bool hdr);
    void create_frame_slots();
    void ensure_targets(VkExtent2D extent);
    void write_descriptors(FrameSlot& frame);
    void upload_plan_data(FrameSlot& frame, const render::FramePlan& plan);
    void record(FrameSlot& frame, const render::FramePlan& plan, bool capture, std::optional<std::uint32_t> image);
    void record_scene_passes(VkCommandBuffer cmd, const FrameSlot& frame, const render::FramePlan& plan);
    FrameResult render(const render::FramePlan& plan, const FrameRequest& request);
};

Backend::Impl::Impl(const BackendOptions& opts) : options(opts) {
    shader_dir = opts.shader_dir.empty() ? default_shader_dir() : opts.shader_dir;
    headless_extent = {opts.width, opts.height};
    if (!opts.window && (opts.width == 0 || opts.height == 0)) {
        throw Error("backend: headless output size " + std::to_string(opts.width) + "x" + std::to_string(opts.height) +
                    " must be at least 1x1");
    }

    ContextOptions context_options;
    context_options.validation = opts.validation;
    context_options.device_preference = opts.device_preference;
    if (opts.window) {
        std::uint32_t count = 0;
        const char** names = glfwGetRequiredInstanceExtensions(&count);
        if (!names) throw Error("backend: GLFW reports no Vulkan surface extensions for this display");
        context_options.instance_extensions.assign(names, names + count);
        GLFWwindow* native = opts.window->native();
        context_options.create_surface = [native](VkInstance instance) {
            VkSurfaceKHR surface = VK_NULL_HANDLE;
            VK_CHECK(glfwCreateWindowSurface(instance, native, nullptr, &surface));
            return surface;
        };
    }
    context = std::make_unique<Context>(context_options);

    if (!context->format_supports(kOutputFormat,
                                  VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_BLIT_SRC_BIT) ||
        !context->format_supports(kHdrColorFormat,
                                  VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)) {
        throw Error(std::string("backend: device '") + context->properties.deviceName +
                    "' lacks RGBA8 sRGB or RGBA16F colour attachments");
    }

    try {
        create_layouts();
        create_pipelines();
        create_frame_slots();
        if (opts.window) {
            const platform::Extent size = opts.window->framebuffer_size();
            swapchain = std::make_unique<Swapchain>(*context, VkExtent2D{size.width, size.height}, opts.vsync);
        }
    } catch (...) {
        destroy();
        throw;
    }
}

void Backend::Impl::destroy() {
    if (!context) return;
    vkDeviceWaitIdle(context->device);
    VkDevice device = context->device;
    for (FrameSlot& frame : frames) {
        frame.retired.release_all();
        vkDestroyFence(device, frame.fence, nullptr);
        vkDestroySemaphore(device, frame.image_acquired, nullptr);
        vkDestroyCommandPool(device, frame.pool, nullptr);
        frame.constants.reset();
        frame.objects.reset();
        frame.materials.reset();
        frame.lights.reset();
        frame.batch_vertices.reset();
        frame.batch_indices.reset();
        frame.readback.reset();
    }
    swapchain.reset();
    targets = Targets{};
    meshes.clear();
    textures.reset();
    scene_pipelines.clear();
    post.reset();
    vkDestroySampler(device, linear_sampler, nullptr);
    vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
    vkDestroyPipelineLayout(device, scene_layout, nullptr);
    vkDestroyPipelineLayout(device, post_layout, nullptr);
    vkDestroyDescriptorSetLayout(device, scene_set_layout, nullptr);
    vkDestroyDescriptorSetLayout(device, post_set_layout, nullptr);
    context.reset();
}

void Backend::Impl::create_layouts() {
    VkDevice device = context->device;
    textures = std::make_unique<TextureTable>(*context);
    // Scene set: 0 = FrameConstants (uniform), 1 = objects, 2 = materials, 3 = lights (storage).
    const std::array<VkDescriptorSetLayoutBinding, 4> scene_bindings = {{
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    }};
    VkDescriptorSetLayoutCreateInfo scene_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    scene_info.bindingCount = static_cast<std::uint32_t>(scene_bindings.size());
    scene_info.pBindings = scene_bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(device, &scene_info, nullptr, &scene_set_layout));

    // Post set: 0 = the HDR scene colour.
    const VkDescriptorSetLayoutBinding post_binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                    VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo post_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    post_info.bindingCount = 1;
    post_info.pBindings = &post_binding;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &post_info, nullptr, &post_set_layout));

    // One push constant per draw: the light an additive pass adds (DrawCommand::light).
    const VkPushConstantRange draw_constants{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                             sizeof(std::uint32_t)};
    const std::array<VkDescriptorSetLayout, 2> scene_sets = {scene_set_layout, textures->layout()};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = static_cast<std::uint32_t>(scene_sets.size());
    layout_info.pSetLayouts = scene_sets.data();
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &draw_constants;
    VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &scene_layout));
    layout_info.pushConstantRangeCount = 0;
    layout_info.pPushConstantRanges = nullptr;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &post_set_layout;
    VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &post_layout));

    const std::array<VkDescriptorPoolSize, 3> sizes = {{
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3 * kFramesInFlight},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFramesInFlight},
    }};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 2 * kFramesInFlight;
    pool_info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &descriptor_pool));

    VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler_info.magFilter = VK_FILTER_LINEAR;
    sampler_info.minFilter = VK_FILTER_LINEAR;
    sampler_info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_info.maxLod = 0.0f;
    VK_CHECK(vkCreateSampler(device, &sampler_info, nullptr, &linear_sampler));
}

void Backend::Impl::create_pipelines() {
    // The scene pipelines every frame needs are made up front, so the first frame's time is not
    // spent compiling them; the rest appear on first use.
    for (const bool hdr : {false, true}) {
        scene_pipeline(SceneShader::ForwardBase, SceneBlend::Opaque, hdr);
        scene_pipeline(SceneShader::Skybox, SceneBlend::Opaque, hdr);
    }
    PipelineDesc resolve;
    resolve.vertex_shader = "fullscreen.vert";
    resolve.fragment_shader = "post.frag";
    resolve.layout = post_layout;
    resolve.color_formats = {kOutputFormat};
    resolve.mesh_vertices = false;
    resolve.cull = VK_CULL_MODE_NONE;
    resolve.depth_test = false;
    resolve.depth_write = false;
    post = Pipeline(context->device, shader_dir, resolve);
}

VkPipeline Backend::Impl::scene_pipeline(SceneShader shader, SceneBlend blend, bool hdr) {
    const std::uint32_t key = pipeline_key(shader, blend, hdr);
    if (auto found = scene_pipelines.find(key); found != scene_pipelines.end()) return found->second.handle();

    PipelineDesc desc;
    desc.layout = scene_layout;
    desc.color_formats = {hdr ? kHdrColorFormat : kOutputFormat};
    desc.depth_format = context->depth_stencil_format;
    desc.stencil_format = context->depth_stencil_format;
    switch (shader) {
        case SceneShader::ForwardBase:
        case SceneShader::ForwardAdd:
            desc.vertex_shader = "forward.vert";
            desc.fragment_shader = shader == SceneShader::ForwardBase ? "forward_base.frag" : "forward_add.frag";
            break;
        case SceneShader::Skybox:
            // The sky is drawn after opaque geometry, only where the depth buffer is still clear.
            desc.vertex_shader = "fullscreen.vert";
            desc.fragment_shader = "skybox.frag";
            desc.mesh_vertices = false;
            desc.cull = VK_CULL_MODE_NONE;
            desc.depth_write = false;
            desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
            break;
    }
    const bool additive = shader == SceneShader::ForwardAdd;
    if (additive || blend != SceneBlend::Opaque) {
        // Additive passes and blended materials test against the depth the base pass (or the
        // opaque geometry) wrote and leave it alone.
        desc.depth_write = false;
        desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
        desc.blend = true;
        desc.src_color = blend == SceneBlend::Fade ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        desc.dst_color = additive ? VK_BLEND_FACTOR_ONE
                         : blend == SceneBlend::Opaque ? VK_BLEND_FACTOR_ZERO
                                                       : VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    }
    return scene_pipelines.emplace(key, Pipeline(context->device, shader_dir, desc)).first->second.handle();
}

void Backend::Impl::create_frame_slots() {
    VkDevice device = context->device;
    for (FrameSlot& frame : frames) {
        VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool_info.queueFamilyIndex = context->queue_family;
        VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &frame.pool));
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = frame.pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &frame.cmd));
        VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &frame.fence));
        VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(device, &semaphore_info, nullptr, &frame.image_acquired));

        const std::array<VkDescriptorSetLayout, 2> layouts = {scene_set_layout, post_set_layout};
        std::array<VkDescriptorSet, 2> sets{};
        VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        set_alloc.descriptorPool = descriptor_pool;
        set_alloc.descriptorSetCount = static_cast<std::uint32_t>(layouts.size());
        set_alloc.pSetLayouts = layouts.data();
        VK_CHECK(vkAllocateDescriptorSets(device, &set_alloc, sets.data()));
        frame.scene_set = sets[0];
        frame.post_set = sets[1];
        frame.constants = Buffer(*context, sizeof(render::FrameConstants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    }
}

void Backend::Impl::ensure_targets(VkExtent2D extent) {
    if (targets.output && targets.extent.width == extent.width && targets.extent.height == extent.height) return;
    // The previous frame may still be drawing into the old targets: retire them with this frame.
    FrameSlot& frame = frames[frame_index];
    if (targets.output) {
        frame.retired.retire(std::move(targets.output));
        frame.retired.retire(std::move(targets.hdr_color));
        frame.retired.retire(std::move(targets.depth));
    }
    targets.extent = extent;
    targets.output =
        Image(*context, {kOutputFormat, extent, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT});
    targets.hdr_color =
        Image(*context, {kHdrColorFormat, extent, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT});
    targets.depth = Image(*context, {context->depth_stencil_format, extent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                     VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT});
}

void Backend::Impl::upload_plan_data(FrameSlot& frame, const render::FramePlan& plan) {
    std::memcpy(frame.constants.mapped(), &plan.constants, sizeof(render::FrameConstants));
    const VkDeviceSize object_bytes = plan.objects.size() * sizeof(render::ObjectGpu);
    const VkDeviceSize material_bytes = plan.materials.size() * sizeof(render::MaterialGpu);
    const VkDeviceSize light_bytes = plan.lights.size() * sizeof(render::LightGpu);
    const VkDeviceSize vertex_bytes = plan.batched_vertices.size() * sizeof(assets::Vertex);
    const VkDeviceSize index_bytes = plan.batched_indices.size() * sizeof(std::uint32_t);
    ensure_capacity(*context, frame.objects, object_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.materials, material_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.lights, light_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.batch_vertices, vertex_bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    ensure_capacity(*context, frame.batch_indices, index_bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (object_bytes) std::memcpy(frame.objects.mapped(), plan.objects.data(), object_bytes);
    if (material_bytes) std::memcpy(frame.materials.mapped(), plan.materials.data(), material_bytes);
    if (light_bytes) std::memcpy(frame.lights.mapped(), plan.lights.data(), light_bytes);
    if (vertex_bytes) std::memcpy(frame.batch_vertices.mapped(), plan.batched_vertices.data(), vertex_bytes);
    if (index_bytes) std::memcpy(frame.batch_indices.mapped(), plan.batched_indices.data(), index_bytes);
}

void Backend::Impl::write_descriptors(FrameSlot& frame) {
    // Every binding of every bound set is written each frame: lavapipe reads NULL from unwritten
    // bindings even when no shader uses them (../shared/reference/lavapipe-notes.md).
    const VkDescriptorBufferInfo constants{frame.constants.handle(), 0, sizeof(render::FrameConstants)};
    const VkDescriptorBufferInfo objects{frame.objects.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo materials{frame.materials.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo lights{frame.lights.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorImageInfo hdr{linear_sampler, targets.hdr_color.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    std::array<VkWriteDescriptorSet, 5> writes{};
    for (VkWriteDescriptorSet& w : writes) {
        w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        w.descriptorCount = 1;
    }
    writes[0].dstSet = frame.scene_set;
    writes[0].dstBinding = 0;
    writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    writes[0].pBufferInfo = &constants;
    writes[1].dstSet = frame.scene_set;
    writes[1].dstBinding = 1;
    writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[1].pBufferInfo = &objects;
    writes[2].dstSet = frame.scene_set;
    writes[2].dstBinding = 2;
    writes[2].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[2].pBufferInfo = &materials;
    writes[3].dstSet = frame.scene_set;
    writes[3].dstBinding = 3;
    writes[3].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[3].pBufferInfo = &lights;
    writes[4].dstSet = frame.post_set;
    writes[4].dstBinding = 0;
    writes[4].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[4].pImageInfo = &hdr;
    vkUpdateDescriptorSets(context->device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void Backend::Impl::record_scene_passes(VkCommandBuffer cmd, const FrameSlot& frame, const render::FramePlan& plan) {
    assets::MeshHandle bound_mesh = assets::kInvalidMesh;
    VkPipeline bound_pipeline = VK_NULL_HANDLE;
    auto bind_pipeline = [&](VkPipeline pipeline) {
        if (pipeline == bound_pipeline) return; // skip binds already bound
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        bound_pipeline = pipeline;
    };
    // Every pipeline takes its front face from dynamic state: set it once per command buffer, then
    // only when a mirrored object changes it.
    bool front_face_clockwise = false;
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    // Set 1 (the material's textures) changes with the material; draws are sorted by material.
    VkDescriptorSet bound_textures = VK_NULL_HANDLE;
    auto bind_textures = [&](std::uint32_t material) {
        const render::MaterialGpu& m = plan.materials[material];
        const VkDescriptorSet set =
            textures->set_for(m.albedo_texture, m.normal_texture, m.occlusion_texture, m.emission_texture);
        if (set == bound_textures) return;
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, scene_layout, 1, 1, &set, 0, nullptr);
        bound_textures = set;
    };
    auto draw_geometry = [&](const render::PassPlan& pass, const render::DrawCommand& draw) {
        if (draw.mirrored != front_face_clockwise) {
            vkCmdSetFrontFace(cmd, draw.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            front_face_clockwise = draw.mirrored;
        }
        if (draw.first_object + draw.instance_count > plan.objects.size()) {
            throw Error("backend: a draw in pass " + std::string(render::pass_name(pass.id)) +
                        " reads objects past the plan's " + std::to_string(plan.objects.size()));
        }
        if (draw.light != render::kNoLight) {
            if (draw.light >= plan.lights.size()) {
                throw Error("backend: a draw uses light " + std::to_string(draw.light) + " of " +
                            std::to_string(plan.lights.size()));
            }
            vkCmdPushConstants(cmd, scene_layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(std::uint32_t), &draw.light);
        }
        if (draw.mesh == render::kDynamicBatch) {
            if (std::size_t(draw.first_index) + draw.index_count > plan.batched_indices.size()) {
                throw Error("backend: a dynamic batch reads indices past the plan's " +
                            std::to_string(plan.batched_indices.size()));
            }
            if (bound_mesh != render::kDynamicBatch) {
                const VkDeviceSize offset = 0;
                const VkBuffer vertex_buffer = frame.batch_vertices.handle();
                vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &offset);
                vkCmdBindIndexBuffer(cmd, frame.batch_indices.handle(), 0, VK_INDEX_TYPE_UINT32);
                bound_mesh = render::kDynamicBatch;
            }
            vkCmdDrawIndexed(cmd, draw.index_count, draw.instance_count, draw.first_index,
                             static_cast<std::int32_t>(draw.vertex_offset), draw.first_object);
            return;
        }
        if (draw.mesh >= meshes.size()) {
            throw Error("backend: draw in pass " + std::string(render::pass_name(pass.id)) + " uses mesh " +
                        std::to_string(draw.mesh) + " but only " + std::to_string(meshes.size()) + " are uploaded");
        }
        // Skip binds already bound: neighbouring draws of one mesh are common after sorting.
        if (draw.mesh != bound_mesh) {
            const GpuMesh& mesh = meshes[draw.mesh];
            const VkDeviceSize offset = 0;
            const VkBuffer vertex_buffer = mesh.vertices.handle();
            vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &offset);
            vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
            bound_mesh = draw.mesh;
        }
        vkCmdDrawIndexed(cmd, meshes[draw.mesh].index_count, draw.instance_count, 0, 0, draw.first_object);
    };

    for (const render::PassPlan& pass : plan.passes) {
        switch (pass.id) {
            case render::PassId::ForwardBase:
            case render::PassId::ForwardAdd:
            case render::PassId::ForwardOpaque:
            case render::PassId::Transparent:
                for (const render::DrawCommand& draw : pass.draws) {
                    if (draw.material >= plan.materials.size()) {
                        throw Error("backend: a draw uses material " + std::to_string(draw.material) + " of " +
                                    std::to_string(plan.materials.size()));
                    }
                    // Opaque passes ignore the material's blend mode; the transparent pass uses it.
                    const SceneBlend blend = pass.id == render::PassId::Transparent
                                                 ? blend_for_mode(plan.materials[draw.material].mode)
                                                 : SceneBlend::Opaque;
                    const SceneShader shader =
                        draw.light == render::kNoLight ? SceneShader::ForwardBase : SceneShader::ForwardAdd;
                    bind_pipeline(scene_pipeline(shader, blend, plan.hdr));
                    bind_textures(draw.material);
                    draw_geometry(pass, draw);
                }
                break;
            case render::PassId::Skybox:
                bind_pipeline(scene_pipeline(SceneShader::Skybox, SceneBlend::Opaque, plan.hdr));
                for (std::size_t i = 0; i < pass.draws.size(); ++i) vkCmdDraw(cmd, 3, 1, 0, 0);
                break;
            case render::PassId::Post:
                break; // resolved into the output after the scene pass ends
            default:
                throw Error("backend: the frame plan has a '" + std::string(render::pass_name(pass.id)) +
                            "' pass, which this backend does not execute yet");
        }
    }
}

void Backend::Impl::record(FrameSlot& frame, const render::FramePlan& plan, bool capture,
                           std::optional<std::uint32_t> swapchain_image) {
    VkCommandBuffer cmd = frame.cmd;
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

    const bool has_post = plan.find_pass(render::PassId::Post) != nullptr;
    if (plan.hdr && !has_post) throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    const Image& scene_color = plan.hdr ? targets.hdr_color : targets.output;
    const VkExtent2D extent = targets.extent;
    const VkImageAspectFlags depth_aspect = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;

    // Contents are cleared, so the old layout is UNDEFINED; the source scope covers the previous
    // frame's use of the same (shared) targets.
    transition_image(cmd, scene_color.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    transition_image(cmd, targets.depth.handle(), depth_aspect, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                     VK_ACCESS_2_MEMORY_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = scene_color.view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = targets.depth.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    rendering.pStencilAttachment = &depth;

    const VkViewport viewport{0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height),
                              0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};

    vkCmdBeginRendering(cmd, &rendering);
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, scene_layout, 0, 1, &frame.scene_set, 0, nullptr);
    record_scene_passes(cmd, frame, plan);
    vkCmdEndRendering(cmd);

    if (has_post) {
        // Resolve the HDR colour into the 8-bit output. No tone mapping: values are clamped, as
        // Unity's built-in path shows an HDR camera without post-processing.
        transition_image(cmd, targets.hdr_color.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                         VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        VkRenderingAttachmentInfo out{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        out.imageView = targets.output.view();
        out.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        out.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        out.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingInfo post_rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        post_rendering.renderArea = {{0, 0}, extent};
        post_rendering.layerCount = 1;
        post_rendering.colorAttachmentCount = 1;
        post_rendering.pColorAttachments = &out;
        vkCmdBeginRendering(cmd, &post_rendering);
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, post.handle());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, post_layout, 0, 1, &frame.post_set, 0, nullptr);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
    }

    transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);

    if (capture) {
        ensure_capacity(*context, frame.readback, VkDeviceSize(extent.width) * extent.height * 4,
                        VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, targets.output.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               frame.readback.handle(), 1, &region);
        VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        to_host.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = 1;
        dependency.pMemoryBarriers = &to_host;
        vkCmdPipelineBarrier2(cmd, &dependency);
    }

    if (swapchain_image) {
        const VkImage target = swapchain->image(*swapchain_image);
        // The acquire semaphore is waited at the blit stage, so the transition's source scope is that stage.
        transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, 0,
                         VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkExtent2D dst = swapchain->extent();
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.srcOffsets[1] = {static_cast<std::int32_t>(extent.width), static_cast<std::int32_t>(extent.height), 1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.dstOffsets[1] = {static_cast<std::int32_t>(dst.width), static_cast<std::int32_t>(dst.height), 1};
        vkCmdBlitImage(cmd, targets.output.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
        transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_NONE, 0);
    }
    VK_CHECK(vkEndCommandBuffer(cmd));
}

FrameResult Backend::Impl::render(const render::FramePlan& plan, const FrameRequest& request) {
    FrameSlot& frame = frames[frame_index];
    VkDevice device = context->device;
    if (frame.in_flight) {
        VK_CHECK(vkWaitForFences(device, 1, &frame.fence, VK_TRUE, UINT64_MAX));
        frame.in_flight = false;
    }
    frame.retired.release_all(); // everything retired into this slot is now unused by the GPU

    const auto started = std::chrono::steady_clock::now();
    VkExtent2D extent = headless_extent;
    std::optional<std::uint32_t> image_index;
    if (swapchain) {
        const platform::Extent size = options.window->framebuffer_size();
        if (size.width == 0 || size.height == 0) return {}; // minimised: nothing to draw into
        const bool resized = options.window->take_resized();
        if (resized || size.width != swapchain->extent().width || size.height != swapchain->extent().height) {
            swapchain->recreate({size.width, size.height});
        }
        std::uint32_t index = 0;
        const VkResult acquired = vkAcquireNextImageKHR(device, swapchain->handle(), UINT64_MAX, frame.image_acquired,
                                                        VK_NULL_HANDLE, &index);
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
            swapchain->recreate({size.width, size.height});
            return {}; // the semaphore was not signalled; try again next frame
        }
        if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
        image_index = index;
        extent = swapchain->extent();
    }

    ensure_targets(extent);
    upload_plan_data(frame, plan);
    write_descriptors(frame);
    record(frame, plan, request.capture, image_index);

    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = frame.cmd;
    VkSemaphoreSubmitInfo wait_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait_info.semaphore = frame.image_acquired;
    wait_info.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
    VkSemaphoreSubmitInfo signal_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    if (image_index) {
        signal_info.semaphore = swapchain->present_semaphore(*image_index);
        signal_info.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        submit.waitSemaphoreInfoCount = 1;
        submit.pWaitSemaphoreInfos = &wait_info;
        submit.signalSemaphoreInfoCount = 1;
        submit.pSignalSemaphoreInfos = &signal_info;
    }
    VK_CHECK(vkResetFences(device, 1, &frame.fence));
    VK_CHECK(vkQueueSubmit2(context->queue, 1, &submit, frame.fence));
    frame.in_flight = true;
    FrameResult result;
    result.rendered = true;
    result.cpu_record_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();

    if (image_index) {
        const VkSemaphore wait = swapchain->present_semaphore(*image_index);
        const VkSwapchainKHR handle = swapchain->handle();
        VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        present.waitSemaphoreCount = 1;
        present.pWaitSemaphores = &wait;
        present.swapchainCount = 1;
        present.pSwapchains = &handle;
        present.pImageIndices = &*image_index;
        const VkResult presented = vkQueuePresentKHR(context->queue, &present);
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
            const platform::Extent size = options.window->framebuffer_size();
            if (size.width && size.height) swapchain->recreate({size.width, size.height});
        } else {
            VK_CHECK(presented);
        }
    }

    if (request.capture) {
        VK_CHECK(vkWaitForFences(device, 1, &frame.fence, VK_TRUE, UINT64_MAX));
        frame.in_flight = false;
        captured.width = extent.width;
        captured.height = extent.height;
        const std::size_t bytes = std::size_t(extent.width) * extent.height * 4;
        const auto* source = static_cast<const std::uint8_t*>(frame.readback.mapped());
        captured.pixels.assign(source, source + bytes);
    }
    frame_index = (frame_index + 1) % kFramesInFlight;
    return result;
}

Backend::Backend(const BackendOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Backend::~Backend() = default;

void Backend::upload_meshes(const assets::MeshLibrary& library) {
    Impl& s = *impl_;
    for (std::size_t i = s.meshes.size(); i < library.size(); ++i) {
        const assets::MeshData& data = library.get(static_cast<assets::MeshHandle>(i));
        if (data.vertices.empty() || data.indices.empty()) {
            throw Error("backend: mesh " + std::to_string(i) + " ('" + data.name + "') has no vertices or indices");
        }
        const VkDeviceSize vertex_bytes = data.vertices.size() * sizeof(assets::Vertex);
        const VkDeviceSize index_bytes = data.indices.size() * sizeof(std::uint32_t);
        Buffer staging(*s.context, vertex_bytes + index_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        std::memcpy(staging.mapped(), data.vertices.data(), vertex_bytes);
        std::memcpy(static_cast<std::uint8_t*>(staging.mapped()) + vertex_bytes, data.indices.data(), index_bytes);
        GpuMesh mesh;
        mesh.vertices = Buffer(*s.context, vertex_bytes,
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
        mesh.indices =
            Buffer(*s.context, index_bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
        mesh.index_count = static_cast<std::uint32_t>(data.indices.size());
        s.context->submit_and_wait([&](VkCommandBuffer cmd) {
            const VkBufferCopy vertex_copy{0, 0, vertex_bytes};
            vkCmdCopyBuffer(cmd, staging.handle(), mesh.vertices.handle(), 1, &vertex_copy);
            const VkBufferCopy index_copy{vertex_bytes, 0, index_bytes};
            vkCmdCopyBuffer(cmd, staging.handle(), mesh.indices.handle(), 1, &index_copy);
        });
        s.meshes.push_back(std::move(mesh));
    }
}

void Backend::upload_textures(std::span<const assets::TextureAsset> list) { impl_->textures->upload(list); }

FrameResult Backend::render(const render::FramePlan& plan, const FrameRequest& request) {
    return impl_->render(plan, request);
}

const RgbaImage& Backend::captured() const { return impl_->captured; }

void Backend::set_output_size(std::uint32_t width, std::uint32_t height) {
    if (width == 0 || height == 0) throw Error("backend: output size must be at least 1x1");
    impl_->headless_extent = {width, height};
}

std::uint32_t Backend::output_width() const {
    return impl_->swapchain ? impl_->swapchain->extent().width : impl_->headless_extent.width;
}
std::uint32_t Backend::output_height() const {
    return impl_->swapchain ? impl_->swapchain->extent().height : impl_->headless_extent.height;
}

std::string Backend::device_name() const { return impl_->context->properties.deviceName; }

render::DeviceCaps Backend::device_caps() const {
    const VkPhysicalDeviceProperties& props = impl_->context->properties;
    render::DeviceCaps caps;
    switch (props.deviceType) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: caps.device_class = render::DeviceCaps::Class::Discrete; break;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: caps.device_class = render::DeviceCaps::Class::Integrated; break;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: caps.device_class = render::DeviceCaps::Class::Cpu; break;
        default: caps.device_class = render::DeviceCaps::Class::Other; break;
    }
    caps.max_color_attachments = props.limits.maxColorAttachments;
    const VkSampleCountFlags samples =
        props.limits.framebufferColorSampleCounts & props.limits.framebufferDepthSampleCounts;
    caps.max_msaa_samples = 1;
    for (std::uint32_t s = 64; s > 1; s /= 2) {
        if (samples & s) {
            caps.max_msaa_samples = s;
            break;
        }
    }
    // The G-buffer and light-volume passes are the shading issue's; until then deferred plans fall
    // back to forward, and the report says so.
    caps.backend_executes_deferred = false;
    return caps;
}
std::uint32_t Backend::validation_errors() const { return impl_->context->validation_errors(); }
bool Backend::validation_enabled() const { return impl_->context->validation_enabled(); }
void Backend::wait_idle() { VK_CHECK(vkDeviceWaitIdle(impl_->context->device)); }

void provoke_validation_error_for_test(Backend& backend) {
    // samplerAnisotropy is never enabled at device creation, so asking for it is a valid-usage
    // error (VUID-VkSamplerCreateInfo-anisotropyEnable-01070) that every driver still survives.
    Context& context = *backend.impl().context;
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.anisotropyEnable = VK_TRUE;
    info.maxAnisotropy = 4.0f;
    VkSampler sampler = VK_NULL_HANDLE;
    if (vkCreateSampler(context.device, &info, nullptr, &sampler) == VK_SUCCESS) {
        vkDestroySampler(context.device, sampler, nullptr);
    }
}

} // namespace engine::vulkan
