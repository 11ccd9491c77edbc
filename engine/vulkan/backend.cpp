#include "engine/vulkan/backend.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "engine/core/data_paths.hpp"
#include "engine/platform/window.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/render/validate_plan.hpp"
#include "engine/vulkan/backend_impl.hpp"
#include "engine/vulkan/frame_features.hpp"
#include "engine/vulkan/testing.hpp"
#include "engine/vulkan/ui_overlay.hpp"

namespace engine::vulkan {
namespace {

std::string default_shader_dir() {
    if (const char* env = std::getenv("ENGINE_SHADER_DIR"); env && *env) return env;
    return engine::data_path("shaders").string();
}

// Names and sizes of the formats the G-buffer report lists.
const char* format_name(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_SRGB:
            return "R8G8B8A8_SRGB";
        case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
            return "A2B10G10R10_UNORM_PACK32";
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return "R16G16B16A16_SFLOAT";
        case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
            return "B10G11R11_UFLOAT_PACK32";
        case VK_FORMAT_D24_UNORM_S8_UINT:
            return "D24_UNORM_S8_UINT";
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
            return "D32_SFLOAT_S8_UINT";
        default:
            return "unknown";
    }
}

int format_bits(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return 64;
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
            return 40; // 32 depth + 8 stencil bits of data
        default:
            return 32;
    }
}

// `compare`: a shadow sampler, lit (1) where the receiver's depth is at or before the map's.
VkSampler make_sampler(VkDevice device, VkFilter filter, bool compare = false) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.compareEnable = compare ? VK_TRUE : VK_FALSE;
    info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    info.magFilter = filter;
    info.minFilter = filter;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    // The images these read have one mip: no clamp is needed (and a clamp costs some GPUs, Arm's
    // best practices say).
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return sampler;
}

// A 1x1 one-layer array image cleared to `value`, left in the layout frames sample it in.
Image make_dummy_array(Context& context, VkFormat format, VkImageAspectFlags aspect, float value) {
    Image image(context, {.format = format,
                          .extent = {1, 1},
                          .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                          .aspect = aspect,
                          .array = true});
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        transition_image(cmd, image.handle(), aspect, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkImageSubresourceRange range{aspect, 0, 1, 0, 1};
        if (aspect == VK_IMAGE_ASPECT_DEPTH_BIT) {
            const VkClearDepthStencilValue clear{value, 0};
            vkCmdClearDepthStencilImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
        } else {
            const VkClearColorValue clear{{value, value, value, value}};
            vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
        }
        transition_image(cmd, image.handle(), aspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_READ_BIT);
    });
    return image;
}

} // namespace

Backend::Impl::Impl(const BackendOptions& opts) : options(opts) {
    arm_device_fault_from_environment(); // test builds: ENGINE_INJECT_FAULT (testing.hpp)
    shader_dir = opts.shader_dir.empty() ? default_shader_dir() : opts.shader_dir;
    shaders = ShaderStore(shader_dir);
    headless_extent = {opts.width, opts.height};
    if (!opts.window && (opts.width == 0 || opts.height == 0)) {
        throw Error("backend: headless output size " + std::to_string(opts.width) + "x" + std::to_string(opts.height) +
                    " must be at least 1x1");
    }

    ContextOptions context_options;
    context_options.validation = opts.validation;
    context_options.device_preference = opts.device_preference;
    context_options.validation_error_count = opts.validation_error_count;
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
        caps = probe_device_caps(*context, context->depth_stencil_format);
        create_layouts();
        create_pipelines();
        create_frame_slots();
        create_environment_resources();
        if (opts.window) {
            const platform::Extent size = opts.window->framebuffer_size();
            swapchain = std::make_unique<Swapchain>(*context, VkExtent2D{size.width, size.height}, opts.vsync);
        }
    } catch (...) {
        destroy();
        throw;
    }
}

Backend::Impl::~Impl() { destroy(); }

void Backend::Impl::destroy() {
    if (!context) return;
    // Nothing may be in use when the members free themselves: they do so in reverse order of
    // declaration (Backend::Impl), after this, with the context (the device) last of all.
    vkDeviceWaitIdle(context->device);
    ui.reset(); // ImGui's Vulkan backend keeps objects of its own: shut it down first
}

void Backend::Impl::create_layouts() {
    VkDevice device = context->device;
    gpu_scene = std::make_unique<GpuScene>(*context);
    // Scene set: 0 = FrameConstants (uniform), 1 = objects, 2 = materials, 3 = lights, 4 = instances
    // (storage; a draw's instance i is objects[instances[firstInstance + i]]), 5 = ViewConstants (a
    // dynamic uniform: each view binds the set at its own offset), 6 = shadows (storage), 7 = the
    // environment maps (one cube array: the sky's, the probes'; outside the render graph), 8 = the
    // probes (the deferred probe boxes' vertex shader reads its box's). The tiled lighting's
    // compute shader reads 0..5. The images the graph makes (the shadow maps among them) are bound
    // by the graph in the passes' own sets, never here.
    constexpr VkShaderStageFlags kSceneStages =
        VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    const std::array<VkDescriptorSetLayoutBinding, 9> scene_bindings = {{
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kSceneStages, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kSceneStages, nullptr},
        {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kSceneStages, nullptr},
        {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kSceneStages, nullptr},
        {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kSceneStages, nullptr},
        {5, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, kSceneStages, nullptr},
        {6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    }};
    const VkDeviceSize alignment =
        std::max<VkDeviceSize>(1, context->properties.limits.minUniformBufferOffsetAlignment);
    view_stride = (sizeof(render::ViewConstants) + alignment - 1) / alignment * alignment;
    layouts = std::make_unique<DescriptorLayouts>(device);
    std::vector<SetBinding> scene;
    for (const VkDescriptorSetLayoutBinding& b : scene_bindings) {
        scene.push_back({b.binding, b.descriptorType, b.descriptorCount, b.stageFlags});
    }
    scene_set_layout = layouts->set_layout(scene);
    // The forward pipelines' layout: set 0 the scene, set 1 a material's textures, set 2 the
    // shadows (exactly the set layout the graph derives from add_shadow_reads), and the draw's one
    // push constant (the light an additive pass adds). Every pass's layout has the same set 0 and
    // range (frame_features.cpp), so one bind of set 0 serves them all.
    const std::array<SetBinding, 2> shadow_bindings = {{
        {kShadowMapsBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, render::kShadowMapKinds,
         VK_SHADER_STAGE_FRAGMENT_BIT},
        {kScreenShadowsBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
    }};
    shadow_set_layout = layouts->set_layout(shadow_bindings);
    const std::array<VkDescriptorSetLayout, 3> sets = {scene_set_layout, gpu_scene->material_layout(),
                                                       shadow_set_layout};
    scene_layout = layouts->pipeline_layout(sets, kDrawPushConstants);

    linear_sampler = {device, make_sampler(device, VK_FILTER_LINEAR)};
    // The deferred passes read their inputs texel for texel; nearest also suits the depth format,
    // which need not support linear filtering.
    nearest_sampler = {device, make_sampler(device, VK_FILTER_NEAREST)};
    // Hard shadows' one tap is a 2x2 bilinear comparison where the depth map format filters.
    // One sampler serves both map formats, so both must filter.
    const bool filters =
        context->format_supports(VK_FORMAT_D16_UNORM, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) &&
        context->format_supports(context->depth_map_format_32bit, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
    shadow_sampler = {device, make_sampler(device, filters ? VK_FILTER_LINEAR : VK_FILTER_NEAREST, true)};
    VkSamplerCreateInfo trilinear{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    trilinear.magFilter = VK_FILTER_LINEAR;
    trilinear.minFilter = VK_FILTER_LINEAR;
    trilinear.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    trilinear.addressModeU = trilinear.addressModeV = trilinear.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    trilinear.maxLod = VK_LOD_CLAMP_NONE;
    VK_CHECK(vkCreateSampler(device, &trilinear, nullptr, environment_sampler.replace(device)));
    dummy_shadow_map = make_dummy_array(*context, VK_FORMAT_D16_UNORM, VK_IMAGE_ASPECT_DEPTH_BIT, 1.0f);
    dummy_screen_shadows = make_dummy_array(*context, kScreenShadowFormat, VK_IMAGE_ASPECT_COLOR_BIT, 1.0f);

    dummy_texture = Image(*context, {VK_FORMAT_R8G8B8A8_UNORM,
                                     {1, 1},
                                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                     VK_IMAGE_ASPECT_COLOR_BIT});
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        transition_image(cmd, dummy_texture.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 0.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cmd, dummy_texture.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
        transition_image(cmd, dummy_texture.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_READ_BIT);
    });
}

void Backend::Impl::create_pipelines() {
    pipelines.attach(*context, shaders,
                     {.depth_stencil_format = context->depth_stencil_format,
                      .depth_clamp = context->depth_clamp,
                      .blend_rounds_up = caps.quirks.blend_rounds_up,
                      .scene_layout = scene_layout});
    // The scene pipelines every frame needs are made up front, so the first frame's time is not
    // spent compiling them; the rest (the deferred ones included) appear on first use.
    for (const bool hdr : {false, true}) {
        pipelines.scene({.shader = SceneShader::ForwardBase, .hdr = hdr});
        pipelines.scene({.shader = SceneShader::Skybox, .hdr = hdr});
    }
    // The HDR resolve, for the layout its pass declares (features/post.cpp: set 0 binding 0).
    const SetBinding source{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT};
    const VkDescriptorSetLayout post_set = layouts->set_layout({&source, 1});
    pipelines.output(
        {.shader = OutputShader::Post, .layout = layouts->pipeline_layout({&post_set, 1}, kDrawPushConstants)});
}

BindingDefaults Backend::Impl::binding_defaults() const {
    BindingDefaults defaults;
    defaults.samplers[static_cast<std::size_t>(Filter::Nearest)] = nearest_sampler;
    defaults.samplers[static_cast<std::size_t>(Filter::Linear)] = linear_sampler;
    defaults.samplers[static_cast<std::size_t>(Filter::ShadowCompare)] = shadow_sampler;
    defaults.samplers[static_cast<std::size_t>(Filter::Trilinear)] = environment_sampler;
    defaults.dummies[static_cast<std::size_t>(Dummy::Texture2D)] = dummy_texture.view();
    defaults.dummies[static_cast<std::size_t>(Dummy::Array2D)] = dummy_screen_shadows.view();
    defaults.dummies[static_cast<std::size_t>(Dummy::DepthArray)] = dummy_shadow_map.view();
    return defaults;
}

void Backend::Impl::upload_plan_data(FrameSlot& frame, const render::FramePlan& plan) {
    // The shaders and the recording follow the plan's indices: one bad index is an Error here
    // (render/validate_plan.hpp), not a read past a buffer.
    const VkPhysicalDeviceLimits& limits = context->properties.limits;
    render::validate_plan(plan, {.meshes = gpu_scene->mesh_count(),
                                 .max_image_size = limits.maxImageDimension2D,
                                 .max_image_layers = limits.maxImageArrayLayers});
    std::memcpy(frame.constants.mapped(), &plan.constants, sizeof(render::FrameConstants));
    ensure_capacity(*context, frame.views, plan.views.size() * view_stride, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    for (std::size_t v = 0; v < plan.views.size(); ++v) {
        std::memcpy(static_cast<std::byte*>(frame.views.mapped()) + v * view_stride, &plan.views[v].constants,
                    sizeof(render::ViewConstants));
    }
    const VkDeviceSize object_bytes = plan.objects.size() * sizeof(render::ObjectGpu);
    const VkDeviceSize instance_bytes = plan.instances.size() * sizeof(std::uint32_t);
    const VkDeviceSize material_bytes = plan.materials.size() * sizeof(render::MaterialGpu);
    const VkDeviceSize light_bytes = plan.lights.size() * sizeof(render::LightGpu);
    const VkDeviceSize shadow_bytes = plan.shadows.size() * sizeof(render::ShadowGpu);
    const VkDeviceSize probe_bytes = plan.probes.size() * sizeof(render::ProbeGpu);
    const VkDeviceSize vertex_bytes = plan.batched_vertices.size() * sizeof(geometry::Vertex);
    const VkDeviceSize index_bytes = plan.batched_indices.size() * sizeof(std::uint32_t);
    ensure_capacity(*context, frame.objects, object_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.instances, instance_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.materials, material_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.lights, light_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    // Never empty: the binding is written every frame.
    ensure_capacity(*context, frame.shadows, std::max<VkDeviceSize>(shadow_bytes, sizeof(render::ShadowGpu)),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.probes, std::max<VkDeviceSize>(probe_bytes, sizeof(render::ProbeGpu)),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensure_capacity(*context, frame.batch_vertices, vertex_bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    ensure_capacity(*context, frame.batch_indices, index_bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (object_bytes) std::memcpy(frame.objects.mapped(), plan.objects.data(), object_bytes);
    if (instance_bytes) std::memcpy(frame.instances.mapped(), plan.instances.data(), instance_bytes);
    if (material_bytes) std::memcpy(frame.materials.mapped(), plan.materials.data(), material_bytes);
    if (light_bytes) std::memcpy(frame.lights.mapped(), plan.lights.data(), light_bytes);
    if (shadow_bytes) std::memcpy(frame.shadows.mapped(), plan.shadows.data(), shadow_bytes);
    if (probe_bytes) {
        // A probe whose map was never prefiltered shows the sky's.
        auto* probes = static_cast<render::ProbeGpu*>(frame.probes.mapped());
        for (std::size_t p = 0; p < plan.probes.size(); ++p) {
            probes[p] = plan.probes[p];
            const float slot = plan.probes[p].position_map.w;
            probes[p].position_map.w = slot < 0.0f ? -1.0f : float(shown_environment_slot(std::uint32_t(slot)));
        }
    }
    if (vertex_bytes) std::memcpy(frame.batch_vertices.mapped(), plan.batched_vertices.data(), vertex_bytes);
    if (index_bytes) std::memcpy(frame.batch_indices.mapped(), plan.batched_indices.data(), index_bytes);
}

void Backend::Impl::write_scene_set(FrameSlot& frame) {
    // Every binding is written each frame: lavapipe reads NULL from unwritten bindings even when
    // no shader uses them (engine/vulkan/README.md, "lavapipe").
    frame.scene_set = frame.descriptors.allocate(scene_set_layout);
    const VkDescriptorBufferInfo constants{frame.constants.handle(), 0, sizeof(render::FrameConstants)};
    const VkDescriptorBufferInfo views{frame.views.handle(), 0, sizeof(render::ViewConstants)};
    const VkDescriptorBufferInfo objects{frame.objects.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo materials{frame.materials.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo lights{frame.lights.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo instances{frame.instances.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo shadows{frame.shadows.handle(), 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo probes{frame.probes.handle(), 0, VK_WHOLE_SIZE};
    const auto write = [&](std::uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* buffer,
                           const VkDescriptorImageInfo* image) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = frame.scene_set;
        w.dstBinding = binding;
        w.descriptorCount = 1;
        w.descriptorType = type;
        w.pBufferInfo = buffer;
        w.pImageInfo = image;
        return w;
    };
    const VkDescriptorImageInfo environment{environment_sampler, environment_array.image.view(),
                                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const std::array<VkWriteDescriptorSet, 9> writes = {
        write(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &constants, nullptr),
        write(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &objects, nullptr),
        write(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &materials, nullptr),
        write(3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &lights, nullptr),
        write(4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &instances, nullptr),
        write(5, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, &views, nullptr),
        write(6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &shadows, nullptr),
        write(7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &environment),
        write(8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &probes, nullptr),
    };
    vkUpdateDescriptorSets(context->device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

bool Backend::Impl::reload_changed_shaders() {
    const std::optional<ShaderWatcher::Update> update = shader_watcher->poll();
    if (!update) return false;
    if (!update->error.empty()) {
        reload_status.error = update->error; // the last good code and pipelines stay
        return false;
    }
    // Every pipeline that uses a changed shader is built from the new code before anything is
    // swapped, so a failure leaves the old set whole.
    ShaderStore next = shaders;
    next.replace(update->shaders);
    std::vector<std::pair<Pipeline*, Pipeline>> rebuilt;
    try {
        for_each_pipeline([&](Pipeline& pipeline) {
            for (const auto& [name, code] : update->shaders) {
                if (!pipeline.uses_shader(name)) continue;
                rebuilt.emplace_back(&pipeline, Pipeline(*context, next, pipeline.desc()));
                break;
            }
        });
    } catch (const Error& error) {
        reload_status.error =
            std::string("shader reload: a pipeline could not be rebuilt, the old ones stay: ") + error.what();
        return false;
    }
    // The old pipelines go with the most recently submitted frame: its fence covers every frame in
    // flight that may still use them, and frames recorded from now on use the new ones.
    FrameSlot& latest = frames[(frame_index + kFramesInFlight - 1) % kFramesInFlight];
    for (auto& [slot, fresh] : rebuilt) {
        latest.retired.retire(std::move(*slot));
        *slot = std::move(fresh);
    }
    shaders = std::move(next);
    shader_watcher->accept();
    reload_status.generation += 1;
    reload_status.error.clear();
    reload_status.reloaded.clear();
    for (const auto& [name, code] : update->shaders) reload_status.reloaded.push_back(name);
    return true;
}

Backend::Backend(const BackendOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Backend::~Backend() = default;

void Backend::upload_meshes(const geometry::MeshLibrary& library) { impl_->gpu_scene->upload_meshes(library); }

void Backend::upload_textures(std::span<const assets::TextureAsset> list,
                              const std::function<void(std::size_t)>& on_uploaded) {
    impl_->gpu_scene->upload_textures(list, on_uploaded);
}

FrameResult Backend::render(const render::FramePlan& plan, const FrameRequest& request) {
    return impl_->render(plan, request);
}

const RgbaImage& Backend::captured() const { return impl_->captured; }
const DepthMap& Backend::captured_depth() const { return impl_->captured_depth; }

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

DeviceIdentity Backend::device_identity() const {
    const Context& context = *impl_->context;
    const VkPhysicalDeviceProperties& properties = context.properties;
    const auto type = [&]() -> const char* {
        switch (properties.deviceType) {
            case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
                return "discrete";
            case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
                return "integrated";
            case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
                return "virtual";
            case VK_PHYSICAL_DEVICE_TYPE_CPU:
                return "cpu";
            default:
                return "other";
        }
    };
    const std::uint32_t api = properties.apiVersion;
    return {properties.deviceName, type(), context.driver,
            std::to_string(VK_API_VERSION_MAJOR(api)) + "." + std::to_string(VK_API_VERSION_MINOR(api)) + "." +
                std::to_string(VK_API_VERSION_PATCH(api))};
}
DeviceLimits Backend::device_limits() const {
    const Context& context = *impl_->context;
    const VkPhysicalDeviceLimits& limits = context.properties.limits;
    DeviceLimits out;
    out.min_uniform_buffer_offset_alignment = limits.minUniformBufferOffsetAlignment;
    out.max_memory_allocation_count = limits.maxMemoryAllocationCount;
    out.max_push_constants_size = limits.maxPushConstantsSize;
    out.max_image_dimension_2d = limits.maxImageDimension2D;
    out.timestamp_valid_bits = context.timestamp_valid_bits;
    for (std::uint32_t s = 1; s <= 64; s *= 2) {
        if (impl_->caps.msaa_counts & s) out.msaa_samples.push_back(static_cast<int>(s));
    }
    out.host_visible_device_local = context.memory->host_visible_device_local();
    out.depth_stencil_format = format_name(context.depth_stencil_format);
    return out;
}

std::string Backend::device_profile() const {
    const DeviceProfile* profile = impl_->context->profile();
    return profile ? profile->name : std::string();
}

render::DeviceCaps Backend::device_caps() const {
    const VkPhysicalDeviceProperties& props = impl_->context->properties;
    render::DeviceCaps caps;
    switch (props.deviceType) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            caps.device_class = render::DeviceCaps::Class::Discrete;
            break;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            caps.device_class = render::DeviceCaps::Class::Integrated;
            break;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            caps.device_class = render::DeviceCaps::Class::Cpu;
            break;
        default:
            caps.device_class = render::DeviceCaps::Class::Other;
            break;
    }
    caps.max_color_attachments = props.limits.maxColorAttachments;
    caps.depth_clamp = impl_->context->depth_clamp;
    caps.tiled_lighting = impl_->caps.tiled_lighting && impl_->caps.deferred_unsupported.empty();
    caps.hdr_r11g11b10 = impl_->caps.compact_hdr;
    const VkSampleCountFlags samples =
        props.limits.framebufferColorSampleCounts & props.limits.framebufferDepthSampleCounts;
    caps.max_msaa_samples = 1;
    for (std::uint32_t s = 64; s > 1; s /= 2) {
        if (samples & s) {
            caps.max_msaa_samples = s;
            break;
        }
    }
    // Deferred needs the G-buffer formats as blendable/sampled attachments and a sampled depth;
    // without them deferred plans fall back to forward, and the report says so.
    caps.backend_executes_deferred = impl_->caps.deferred_unsupported.empty();
    return caps;
}

std::uint64_t Backend::Impl::render_target_bytes() const { return graph.pooled_bytes(); }

GBufferInfo Backend::gbuffer_info(bool hdr, render::HdrFormat hdr_format) const {
    const VkFormat depth = impl_->context->depth_stencil_format;
    const VkFormat light_buffer = !hdr                                        ? kLdrLightFormat
                                  : hdr_format == render::HdrFormat::Rg11B10F ? kCompactHdrColorFormat
                                                                              : kHdrColorFormat;
    const std::array<VkFormat, 5> formats = {kAlbedoFormat, kSpecularFormat, kNormalFormat, light_buffer, depth};
    GBufferInfo info;
    for (const VkFormat format : formats) {
        info.targets.emplace_back(format_name(format));
        info.bits_per_pixel += format_bits(format);
    }
    return info;
}

void Backend::release_scene() {
    wait_idle();
    impl_->gpu_scene->release_scene();
}

bool Backend::gpu_timestamps() const { return impl_->timestamp_bits > 0; }

void Backend::enable_ui() {
    if (impl_->ui) return;
    if (!impl_->options.window) throw Error("backend: the UI overlay needs a window; this backend is headless");
    impl_->ui = std::make_unique<UiOverlay>(*impl_->context, impl_->options.window->native(), kFramesInFlight);
}

bool Backend::ui_enabled() const { return impl_->ui != nullptr; }

void Backend::begin_ui_frame() {
    if (!impl_->ui) throw Error("backend: begin_ui_frame() before enable_ui()");
    impl_->ui->new_frame();
}

std::uint32_t Backend::validation_errors() const { return impl_->context->validation_errors(); }
std::map<std::string, std::uint32_t> Backend::validation_warnings() const {
    return impl_->context->validation_warnings();
}
bool Backend::validation_enabled() const { return impl_->context->validation_enabled(); }
void Backend::wait_idle() { VK_CHECK(vkDeviceWaitIdle(impl_->context->device)); }

std::string default_shader_source_dir() { return engine::data_path("glsl").string(); }
std::string default_shader_include_dir() { return engine::data_path("glsl_generated").string(); }

void Backend::watch_shaders(const std::string& source_dir) {
    impl_->shader_watcher =
        std::make_unique<ShaderWatcher>(source_dir, std::vector<std::filesystem::path>{default_shader_include_dir()});
    impl_->next_shader_poll = std::chrono::steady_clock::now() + kShaderPollInterval;
    impl_->reload_status.error.clear();
}

bool Backend::poll_shader_changes() { return impl_->shader_watcher && impl_->reload_changed_shaders(); }

const ShaderReloadStatus& Backend::shader_reload_status() const { return impl_->reload_status; }

BackendStats Backend::stats() const {
    const Impl& s = *impl_;
    BackendStats stats;
    stats.buffers = s.context->live.buffers.load();
    stats.images = s.context->live.images.load();
    stats.pipelines = s.context->live.pipelines.load();
    stats.device_allocations = s.context->live.device_allocations.load();
    stats.device_bytes = s.context->live.device_bytes.load();
    stats.device_used_bytes = s.context->live.device_used_bytes.load();
    const MemoryBudget budget = s.context->memory_budget_now();
    stats.budget_bytes = budget.budget_bytes;
    stats.budget_usage_bytes = budget.usage_bytes;
    stats.budget_from_extension = budget.from_extension;
    // The frames' sets are a frame's own (reset with its slot): their pools are what lasts.
    std::uint32_t pools = 0;
    for (const FrameSlot& frame : s.frames) pools += static_cast<std::uint32_t>(frame.descriptors.pool_count());
    stats.descriptor_sets = pools + static_cast<std::uint32_t>(s.gpu_scene->textures().set_count());
    for (const FrameSlot& frame : s.frames) stats.retired += static_cast<std::uint32_t>(frame.retired.size());
    return stats;
}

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

void provoke_sync_hazard_for_test(Backend& backend) {
    Context& context = *backend.impl().context;
    Buffer buffer(context, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, buffer.handle(), 0, 256, 1u);
        vkCmdFillBuffer(cmd, buffer.handle(), 0, 256, 2u); // no barrier: WRITE_AFTER_WRITE
    });
}

void leak_a_sampler_for_test(Backend& backend) {
    const VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(backend.impl().context->device, &info, nullptr, &sampler));
}

} // namespace engine::vulkan
