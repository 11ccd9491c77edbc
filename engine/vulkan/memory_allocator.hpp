#pragma once
// Device memory for the buffers and images (resources.hpp), sub-allocated from a few large blocks
// (one VkDeviceMemory each) instead of one allocation a resource: drivers allow few allocations
// (Windows: maxMemoryAllocationCount 4096 in all) and each costs a kernel call and its alignment.
//
// A block serves one memory type, one priority and one kind of resource: buffers (linear) and
// optimal-tiling images never share a block, so bufferImageGranularity can never put the two on
// one page. Blocks start small and grow (4, 8, 16 ... 64 MiB a class) so a small scene does not
// reserve what it never uses; a block that empties is given back unless it is its class's last.
// A resource gets memory of its own (a dedicated allocation, VK_KHR_dedicated_allocation, core
// since 1.1) where the driver prefers or requires it, and when it is half the largest block or
// more (large render targets). Where the device has VK_EXT_memory_priority, GPU-written blocks
// (attachments, storage) have the highest priority, so the OS demotes the others first.
// Host-visible blocks are mapped once, for their lifetime: a buffer's pointer is the block's plus
// its offset. LiveObjects counts the VkDeviceMemory objects and their bytes (the report's
// memory.deviceAllocations, memory.deviceBytes) and the bytes resources use of them.
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/vulkan/context.hpp"
#include "engine/vulkan/memory_ranges.hpp"

namespace engine::vulkan {

struct MemoryRequest {
    VkMemoryRequirements requirements{};
    VkMemoryPropertyFlags properties = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    bool optimal_image = false;       // an optimal-tiling image: in blocks apart from buffers
    bool gpu_written = false;         // an attachment or a storage resource: the highest priority
    bool dedicated = false;           // the driver prefers memory of its own (VkMemoryDedicatedRequirements)
    VkBuffer buffer = VK_NULL_HANDLE; // the resource, for a dedicated allocation (one of the two)
    VkImage image = VK_NULL_HANDLE;
};

struct MemoryAllocation {
    static constexpr std::uint32_t kDedicated = 0xFFFFFFFFu;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    void* mapped = nullptr;           // host-visible: the bytes at `offset`
    std::uint32_t block = kDedicated; // the allocator's block, or memory of its own
    explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

class MemoryAllocator {
public:
    // The largest block; a resource of half this or more gets memory of its own.
    static constexpr VkDeviceSize kLargestBlock = VkDeviceSize(64) << 20;
    static constexpr VkDeviceSize kFirstBlock = VkDeviceSize(4) << 20;

    // `types`: the memory types as the engine sees them (a device profile may split one, each
    // shown type naming the device's type it allocates from).
    MemoryAllocator(VkDevice device, ProfiledMemoryTypes types, std::uint32_t max_allocations, LiveObjects& live,
                    bool memory_priority);
    ~MemoryAllocator();
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    // Memory for the request, of the first memory type its requirements allow that has its
    // properties. A DeviceFailure when the device refuses it (a full heap, or a fault injected at
    // FaultPoint::Allocation, which every request passes), an Error when no memory type fits or
    // the device's maxMemoryAllocationCount would be passed.
    MemoryAllocation allocate(const MemoryRequest& request);
    void free(MemoryAllocation& allocation); // the empty allocation is ignored

    std::size_t block_count() const;
    // A memory type (as shown) is both device-local and host-visible.
    bool host_visible_device_local() const;

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        FreeRanges ranges{0};
        std::uint32_t type = 0;
        bool optimal_image = false;
        bool high_priority = false;
        void* mapped = nullptr;
    };
    std::uint32_t memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags wanted) const;
    VkDeviceMemory allocate_memory(VkDeviceSize size, std::uint32_t type, bool high_priority,
                                   const MemoryRequest* dedicated);
    void* map_if_host_visible(VkDeviceMemory memory, std::uint32_t type);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_{}; // as shown
    std::vector<std::uint32_t> device_type_;        // per shown type
    std::uint32_t max_allocations_ = 0;
    LiveObjects& live_;
    bool memory_priority_;
    mutable std::mutex mutex_;
    std::vector<std::unique_ptr<Block>> blocks_; // null: a slot given back (indices stay valid)
};

} // namespace engine::vulkan
