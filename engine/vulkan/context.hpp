#pragma once
// Instance, validation messenger, physical/logical device and the one graphics queue.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

struct ContextOptions {
    bool validation = true;
    std::string device_preference;                // substring of the device name; empty = best
    std::vector<const char*> instance_extensions; // e.g. what GLFW needs for a surface
    // Called once the instance exists, to make the window surface the device must present to.
    std::function<VkSurfaceKHR(VkInstance)> create_surface;
};

class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE; // null when headless
    VkPhysicalDevice physical_device = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    std::uint32_t queue_family = 0;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory_properties{};
    VkFormat depth_stencil_format = VK_FORMAT_UNDEFINED;
    bool depth_clamp = false; // the depthClamp feature is enabled
    VkCommandPool upload_pool = VK_NULL_HANDLE;

    std::uint32_t validation_errors() const { return validation_errors_.load(); }
    bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

    std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags wanted) const;
    bool format_supports(VkFormat format, VkFormatFeatureFlags features) const;

    // Records with `record` into a one-time command buffer, submits it and waits: for uploads.
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

private:
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    std::atomic<std::uint32_t> validation_errors_{0};

    static VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                                VkDebugUtilsMessageTypeFlagsEXT types,
                                                                const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                                void* user);
};

} // namespace engine::vulkan
