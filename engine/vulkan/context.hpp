#pragma once
// Instance, validation messenger, physical/logical device and the one graphics queue.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "engine/vulkan/device_profile.hpp"
#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

struct ContextOptions {
    bool validation = true;
    std::string device_preference;                // substring of the device name; empty = $ENGINE_DEVICE, else the best
    std::vector<const char*> instance_extensions; // e.g. what GLFW needs for a surface
    // Called once the instance exists, to make the window surface the device must present to.
    std::function<VkSurfaceKHR(VkInstance)> create_surface;
    // Where validation errors are counted; null = a counter of the context's own. A caller's
    // counter outlives the context, so errors reported while it is destroyed (the object tracker's
    // "still alive at vkDestroyDevice") can still be read.
    std::shared_ptr<std::atomic<std::uint32_t>> validation_error_count;
};

// How many buffers, images and pipelines the RAII owners hold right now (Backend::stats()): a
// cache that grows on every settings switch shows here long before it runs out of memory.
struct LiveObjects {
    std::atomic<std::int64_t> buffers{0};
    std::atomic<std::int64_t> images{0};
    std::atomic<std::int64_t> pipelines{0};
    // The VkDeviceMemory objects (memory_allocator.hpp: blocks and dedicated allocations), their
    // bytes, and the bytes of them that buffers and images hold.
    std::atomic<std::int64_t> device_allocations{0};
    std::atomic<std::int64_t> device_bytes{0};
    std::atomic<std::int64_t> device_used_bytes{0};
};

// One object's share of a LiveObjects count: counted while held, moved with its owner.
class LiveTally {
public:
    LiveTally() = default;
    // `amount`: what this object adds (1 an object; its bytes for a memory tally).
    explicit LiveTally(std::atomic<std::int64_t>& count, std::int64_t amount = 1) : count_(&count), amount_(amount) {
        count += amount;
    }
    ~LiveTally() { release(); }
    LiveTally(LiveTally&& other) noexcept
        : count_(std::exchange(other.count_, nullptr)), amount_(std::exchange(other.amount_, 0)) {}
    LiveTally& operator=(LiveTally&& other) noexcept {
        if (this != &other) {
            release();
            count_ = std::exchange(other.count_, nullptr);
            amount_ = std::exchange(other.amount_, 0);
        }
        return *this;
    }
    void release() {
        if (count_) *count_ -= amount_;
        count_ = nullptr;
        amount_ = 0;
    }

private:
    std::atomic<std::int64_t>* count_ = nullptr;
    std::int64_t amount_ = 0;
};

class MemoryAllocator;

// The device's memory budget (VK_EXT_memory_budget), summed over its device-local heaps: what this
// process may use and uses. Without the extension, the heaps' sizes and LiveObjects' bytes.
struct MemoryBudget {
    std::int64_t budget_bytes = 0;
    std::int64_t usage_bytes = 0;
    bool from_extension = false;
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
    VkPhysicalDeviceProperties properties{}; // limits as a device profile shows them, if one is laid over
    VkPhysicalDeviceMemoryProperties memory_properties{};
    std::uint32_t timestamp_valid_bits = 0; // the queue family's (0: no timestamps)
    std::string driver;                     // VkPhysicalDeviceVulkan12Properties: driverName and driverInfo
    VkFormat depth_stencil_format = VK_FORMAT_UNDEFINED;
    // Depth maps of depth views (shadow casters): D16, which every device renders and samples, and
    // D32 where this device does (else D16 again): a frame takes one by its plan's
    // shadow_maps_32bit.
    VkFormat depth_map_format_32bit = VK_FORMAT_D16_UNORM;
    VkFormat depth_map_format_for(bool prefer_32bit) const {
        return prefer_32bit ? depth_map_format_32bit : VK_FORMAT_D16_UNORM;
    }
    bool depth_clamp = false; // the depthClamp feature is enabled
    // The independentBlend feature is enabled: attachments of one pipeline may blend differently
    // (PipelineDesc::attachment_blends; without it they must all be alike).
    bool independent_blend = false;
    // The textureCompressionBC feature is enabled: BC1, BC3 and BC5 textures can be sampled.
    bool texture_compression_bc = false;
    // VK_EXT_memory_priority's feature is enabled: blocks are given priorities (memory_allocator.hpp).
    bool memory_priority = false;
    bool memory_budget = false; // VK_EXT_memory_budget is enabled (memory_budget())
    VkCommandPool upload_pool = VK_NULL_HANDLE;
    LiveObjects live;
    std::unique_ptr<MemoryAllocator> memory; // every Buffer's and Image's memory

    MemoryBudget memory_budget_now() const;
    // The device profile laid over this device (test builds, ENGINE_DEVICE_PROFILE); null: none.
    const DeviceProfile* profile() const { return profile_ ? &*profile_ : nullptr; }

    std::uint32_t validation_errors() const { return validation_errors_->load(); }
    // The layer's warnings so far by message id (best practices' "UNASSIGNED-BestPractices-..."
    // among them, where VK_LAYER_ENABLES turns them on): what tests/game/best_practices.cmake
    // checks against engine/vulkan/README.md's allow-list.
    std::map<std::string, std::uint32_t> validation_warnings() const;
    bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

    bool format_supports(VkFormat format, VkFormatFeatureFlags features) const;

    // Records with `record` into a one-time command buffer, submits it and waits: for uploads.
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

    // VK_EXT_debug_utils labels and names, for RenderDoc and the validation layer's messages; they
    // do nothing where the instance has no such extension.
    bool debug_utils() const { return begin_label_ != nullptr; }
    void begin_label(VkCommandBuffer cmd, const char* name) const;
    void end_label(VkCommandBuffer cmd) const;
    void set_name(VkObjectType type, std::uint64_t handle, const char* name) const;
    template <class Handle>
    void name(VkObjectType type, Handle handle, const char* name) const {
        set_name(type, (std::uint64_t)handle, name); // a pointer or a 64-bit integer, by platform
    }

private:
    std::optional<DeviceProfile> profile_;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    PFN_vkCmdBeginDebugUtilsLabelEXT begin_label_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT end_label_ = nullptr;
    PFN_vkSetDebugUtilsObjectNameEXT set_name_ = nullptr;
    std::shared_ptr<std::atomic<std::uint32_t>> validation_errors_;
    mutable std::mutex warnings_mutex_; // the layer may call back from any thread
    std::map<std::string, std::uint32_t> validation_warnings_;

    static VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                                VkDebugUtilsMessageTypeFlagsEXT types,
                                                                const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                                void* user);
};

} // namespace engine::vulkan
