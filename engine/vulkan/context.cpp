#include "engine/vulkan/context.hpp"

#include "engine/vulkan/memory_allocator.hpp"

#include "engine/core/log.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace engine::vulkan {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool has_instance_extension(const char* name) {
    std::uint32_t count = 0;
    if (vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr) != VK_SUCCESS) return false;
    std::vector<VkExtensionProperties> extensions(count);
    if (vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data()) != VK_SUCCESS) return false;
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
    std::uint32_t count = 0;
    if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr) != VK_SUCCESS) return false;
    std::vector<VkExtensionProperties> extensions(count);
    if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()) != VK_SUCCESS) return false;
    return std::any_of(extensions.begin(), extensions.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool has_layer(const char* name) {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

int device_rank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 3; // lavapipe
        default:
            return 4;
    }
}

// What the backend relies on; a device that lacks one is skipped, and if none is left the error
// says which feature was missing on which device.
std::string missing_requirement(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion < VK_API_VERSION_1_3) return "Vulkan 1.3";
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!features13.dynamicRendering) return "dynamicRendering";
    if (!features13.synchronization2) return "synchronization2";
    // Compute shaders built for SPIR-V 1.6 state their workgroup size as LocalSizeId (the tiled
    // lighting); Vulkan 1.3 devices all support it.
    if (!features13.maintenance4) return "maintenance4";
    // The environment maps are one cube map array, a probe's map a cube of it (environment.glsl).
    if (!features.features.imageCubeArray) return "imageCubeArray";
    return {};
}

} // namespace

VkBool32 Context::on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                        VkDebugUtilsMessageTypeFlagsEXT,
                                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Context*>(user);
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        self->validation_errors_->fetch_add(1);
        log::error(std::string("vulkan validation: ") + data->pMessage);
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        log::warn(std::string("vulkan validation: ") + data->pMessage);
        const std::lock_guard lock(self->warnings_mutex_);
        ++self->validation_warnings_[data->pMessageIdName ? data->pMessageIdName : "(no id)"];
    }
    return VK_FALSE;
}

Context::Context(const ContextOptions& options)
    : validation_errors_(options.validation_error_count ? options.validation_error_count
                                                        : std::make_shared<std::atomic<std::uint32_t>>(0)) {
    const bool validation = options.validation;
    if (validation && !has_layer(kValidationLayer)) {
        throw Error(std::string("vulkan: validation was requested but ") + kValidationLayer +
                    " is not installed (Debian package vulkan-validationlayers)");
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "deferred-engine";
    app.pEngineName = "deferred-engine";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions = options.instance_extensions;
    // Debug utils for the messenger, and for pass labels and object names wherever it exists
    // (RenderDoc shows them), validation or not.
    const bool debug_utils = validation || has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

    // The messenger is chained into instance creation too, so errors in vkCreateInstance count.
    VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger_info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger_info.pfnUserCallback = &Context::on_validation_message;
    messenger_info.pUserData = this;

    VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instance_info.pApplicationInfo = &app;
    instance_info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    instance_info.ppEnabledExtensionNames = extensions.data();
    if (validation) {
        instance_info.enabledLayerCount = 1;
        instance_info.ppEnabledLayerNames = &kValidationLayer;
        instance_info.pNext = &messenger_info;
    }
    const VkResult created = vkCreateInstance(&instance_info, nullptr, &instance);
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER) {
        throw Error("vulkan: no Vulkan 1.3 driver found (install mesa-vulkan-drivers for lavapipe)");
    }
    VK_CHECK(created);

    if (validation) {
        auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create_messenger) throw Error("vulkan: vkCreateDebugUtilsMessengerEXT is not available");
        VK_CHECK(create_messenger(instance, &messenger_info, nullptr, &messenger_));
    }

    if (debug_utils) {
        begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance, "vkCmdBeginDebugUtilsLabelEXT"));
        end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance, "vkCmdEndDebugUtilsLabelEXT"));
        set_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
        if (!begin_label_ || !end_label_ || !set_name_)
            begin_label_ = nullptr, end_label_ = nullptr, set_name_ = nullptr;
    }

    if (options.create_surface) surface = options.create_surface(instance);

    // Pick a device: the preferred name if given (or $ENGINE_DEVICE: the render tests and the demo
    // on a machine with a GPU beside lavapipe), else discrete > integrated > virtual > CPU.
    std::string preference = options.device_preference;
    if (const char* env = std::getenv("ENGINE_DEVICE"); preference.empty() && env) preference = env;
    std::uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    std::string rejected;
    int best_rank = 1 << 30;
    for (VkPhysicalDevice candidate : devices) {
        VkPhysicalDeviceProperties props{};
        vkGetPhysicalDeviceProperties(candidate, &props);
        const std::string name = props.deviceName;
        if (const std::string missing = missing_requirement(candidate); !missing.empty()) {
            rejected += " '" + name + "' lacks " + missing + ";";
            continue;
        }
        if (!preference.empty() && name.find(preference) == std::string::npos) {
            rejected += " '" + name + "' does not match '" + preference + "';";
            continue;
        }
        std::uint32_t family_count = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, nullptr);
        std::vector<VkQueueFamilyProperties> families(family_count);
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, families.data());
        for (std::uint32_t f = 0; f < family_count; ++f) {
            if (!(families[f].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
            if (surface) {
                VkBool32 present = VK_FALSE;
                VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(candidate, f, surface, &present));
                if (!present) continue;
            }
            const int rank = device_rank(props.deviceType);
            if (rank < best_rank) {
                best_rank = rank;
                physical_device = candidate;
                queue_family = f;
            }
            break;
        }
    }
    if (!physical_device) {
        throw Error("vulkan: no usable device among " + std::to_string(count) + ":" +
                    (rejected.empty() ? std::string(" none has a graphics queue") : rejected));
    }
    {
        VkPhysicalDeviceVulkan12Properties properties12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
        VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &properties12};
        vkGetPhysicalDeviceProperties2(physical_device, &properties2);
        properties = properties2.properties;
        driver = std::string(properties12.driverName) + " " + properties12.driverInfo;
    }
    vkGetPhysicalDeviceMemoryProperties(physical_device, &memory_properties);
    // Test builds: a device unlike this one, laid over it (device_profile.hpp).
    profile_ = device_profile_from_environment();
    if (profile_) apply_limits(*profile_, properties.limits);
    {
        std::uint32_t family_count = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &family_count, nullptr);
        std::vector<VkQueueFamilyProperties> families(family_count);
        vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &family_count, families.data());
        timestamp_valid_bits = queue_family < family_count ? families[queue_family].timestampValidBits : 0;
        if (profile_ && profile_->timestamp_valid_bits)
            timestamp_valid_bits = std::min(timestamp_valid_bits, *profile_->timestamp_valid_bits);
    }

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    // Optional: depth clamp keeps light volumes whose back faces pass the far plane from being clipped.
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_device, &supported);
    depth_clamp = supported.depthClamp == VK_TRUE;
    features.features.depthClamp = depth_clamp ? VK_TRUE : VK_FALSE;
    independent_blend = supported.independentBlend == VK_TRUE;
    features.features.independentBlend = independent_blend ? VK_TRUE : VK_FALSE;
    features.features.imageCubeArray = VK_TRUE;
    // Optional: textures marked for block compression are uploaded as BCn (textures.cpp).
    texture_compression_bc = supported.textureCompressionBC == VK_TRUE;
    features.features.textureCompressionBC = texture_compression_bc ? VK_TRUE : VK_FALSE;

    std::vector<const char*> device_extensions;
    if (surface) device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    // Optional: memory priorities and the budget, where the device has them (lavapipe has neither).
    VkPhysicalDeviceMemoryPriorityFeaturesEXT priority_features{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PRIORITY_FEATURES_EXT};
    if (has_device_extension(physical_device, VK_EXT_MEMORY_PRIORITY_EXTENSION_NAME)) {
        VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &priority_features};
        vkGetPhysicalDeviceFeatures2(physical_device, &query);
        priority_features.pNext = nullptr;
        memory_priority = priority_features.memoryPriority == VK_TRUE;
        if (memory_priority) {
            device_extensions.push_back(VK_EXT_MEMORY_PRIORITY_EXTENSION_NAME);
            features13.pNext = &priority_features;
        }
    }
    memory_budget = has_device_extension(physical_device, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
    if (memory_budget) device_extensions.push_back(VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);

    VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    device_info.enabledExtensionCount = static_cast<std::uint32_t>(device_extensions.size());
    device_info.ppEnabledExtensionNames = device_extensions.data();
    VK_CHECK(vkCreateDevice(physical_device, &device_info, nullptr, &device));
    vkGetDeviceQueue(device, queue_family, 0, &queue);
    memory = std::make_unique<MemoryAllocator>(device, apply_memory(profile_ ? &*profile_ : nullptr, memory_properties),
                                               properties.limits.maxMemoryAllocationCount, live, memory_priority);

    // Depth with stencil: the deferred light volumes need the stencil bits, and the light passes
    // sample the depth, so a format that can also be sampled wins over one that cannot.
    for (const VkFormatFeatureFlags wanted :
         {VkFormatFeatureFlags(VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
          VkFormatFeatureFlags(VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)}) {
        for (VkFormat candidate : {VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT}) {
            if (format_supports(candidate, wanted)) {
                depth_stencil_format = candidate;
                break;
            }
        }
        if (depth_stencil_format != VK_FORMAT_UNDEFINED) break;
    }
    if (depth_stencil_format == VK_FORMAT_UNDEFINED) {
        throw Error(std::string("vulkan: device '") + properties.deviceName +
                    "' supports neither D24S8 nor D32S8 as a depth/stencil attachment");
    }

    if (format_supports(VK_FORMAT_D32_SFLOAT,
                        VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)) {
        depth_map_format_32bit = VK_FORMAT_D32_SFLOAT;
    }

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool_info.queueFamilyIndex = queue_family;
    VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &upload_pool));
}

Context::~Context() {
    if (device) {
        vkDeviceWaitIdle(device);
        vkDestroyCommandPool(device, upload_pool, nullptr);
        memory.reset();
        vkDestroyDevice(device, nullptr);
    }
    if (surface) vkDestroySurfaceKHR(instance, surface, nullptr);
    if (messenger_) {
        auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy_messenger) destroy_messenger(instance, messenger_, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
}

std::map<std::string, std::uint32_t> Context::validation_warnings() const {
    const std::lock_guard lock(warnings_mutex_);
    return validation_warnings_;
}

MemoryBudget Context::memory_budget_now() const {
    MemoryBudget out;
    VkPhysicalDeviceMemoryBudgetPropertiesEXT budget{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT};
    VkPhysicalDeviceMemoryProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2,
                                                  memory_budget ? &budget : nullptr};
    vkGetPhysicalDeviceMemoryProperties2(physical_device, &properties2);
    const VkPhysicalDeviceMemoryProperties& heaps = properties2.memoryProperties;
    for (std::uint32_t h = 0; h < heaps.memoryHeapCount; ++h) {
        if (!(heaps.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)) continue;
        out.budget_bytes += static_cast<std::int64_t>(memory_budget ? budget.heapBudget[h] : heaps.memoryHeaps[h].size);
        if (memory_budget) out.usage_bytes += static_cast<std::int64_t>(budget.heapUsage[h]);
    }
    if (!memory_budget) out.usage_bytes = live.device_bytes.load();
    out.from_extension = memory_budget;
    return out;
}

bool Context::format_supports(VkFormat format, VkFormatFeatureFlags features) const {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(physical_device, format, &props);
    const VkFormatFeatureFlags supported =
        profile_ ? apply_format(*profile_, format, props.optimalTilingFeatures) : props.optimalTilingFeatures;
    return (supported & features) == features;
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = upload_pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));

    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    const VkResult submitted = fault_or(FaultPoint::Submit, [&] { return vkQueueSubmit(queue, 1, &submit, fence); });
    const VkResult waited =
        submitted == VK_SUCCESS
            ? fault_or(FaultPoint::FenceWait, [&] { return vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX); })
            : submitted;
    // A wait that failed may leave the work running: let it end before its buffer is freed.
    if (waited != VK_SUCCESS) vkDeviceWaitIdle(device);
    vkDestroyFence(device, fence, nullptr);
    vkFreeCommandBuffers(device, upload_pool, 1, &cmd);
    if (waited != VK_SUCCESS) {
        throw_vulkan_error(waited,
                           submitted == VK_SUCCESS ? "vkWaitForFences (an upload)" : "vkQueueSubmit (an upload)",
                           __FILE__, __LINE__);
    }
}

void Context::begin_label(VkCommandBuffer cmd, const char* name) const {
    if (!begin_label_) return;
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name;
    begin_label_(cmd, &label);
}

void Context::end_label(VkCommandBuffer cmd) const {
    if (end_label_) end_label_(cmd);
}

void Context::set_name(VkObjectType type, std::uint64_t handle, const char* name) const {
    if (!set_name_ || handle == 0) return;
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name;
    set_name_(device, &info);
}

} // namespace engine::vulkan
