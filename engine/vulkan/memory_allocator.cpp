#include "engine/vulkan/memory_allocator.hpp"

#include <algorithm>
#include <string>

#include "engine/core/assert.hpp"
#include "engine/core/error.hpp"

namespace engine::vulkan {

MemoryAllocator::MemoryAllocator(VkDevice device, ProfiledMemoryTypes types, std::uint32_t max_allocations,
                                 LiveObjects& live, bool memory_priority)
    : device_(device),
      properties_(types.properties),
      device_type_(std::move(types.device_type)),
      max_allocations_(max_allocations),
      live_(live),
      memory_priority_(memory_priority) {}

MemoryAllocator::~MemoryAllocator() {
    // Every resource is gone by now (they are members declared after the context); what is left
    // are the classes' last, empty blocks.
    for (std::unique_ptr<Block>& block : blocks_) {
        if (!block) continue;
        ENGINE_ASSERT(block->ranges.empty(), "a resource outlived the device memory allocator");
        vkFreeMemory(device_, block->memory, nullptr);
        live_.device_allocations -= 1;
        live_.device_bytes -= static_cast<std::int64_t>(block->ranges.capacity());
    }
}

std::uint32_t MemoryAllocator::memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags wanted) const {
    // The resource's allowed types are the device's: a shown type is allowed where its device type is.
    for (std::uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
        if ((type_bits & (1u << device_type_[i])) && (properties_.memoryTypes[i].propertyFlags & wanted) == wanted)
            return i;
    }
    throw Error("vulkan: no memory type with the required properties (flags " + std::to_string(wanted) +
                ", allowed types " + std::to_string(type_bits) + ")");
}

VkDeviceMemory MemoryAllocator::allocate_memory(VkDeviceSize size, std::uint32_t type, bool high_priority,
                                                const MemoryRequest* dedicated) {
    if (max_allocations_ != 0 && live_.device_allocations.load() >= static_cast<std::int64_t>(max_allocations_)) {
        throw Error("vulkan: the device's maxMemoryAllocationCount (" + std::to_string(max_allocations_) +
                    ") is reached: no more device memory can be allocated");
    }
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = device_type_[type];
    VkMemoryDedicatedAllocateInfo dedicated_info{VK_STRUCTURE_TYPE_MEMORY_DEDICATED_ALLOCATE_INFO};
    VkMemoryPriorityAllocateInfoEXT priority{VK_STRUCTURE_TYPE_MEMORY_PRIORITY_ALLOCATE_INFO_EXT};
    const void** next = &info.pNext;
    if (dedicated) {
        dedicated_info.buffer = dedicated->buffer;
        dedicated_info.image = dedicated->image;
        *next = &dedicated_info;
        next = &dedicated_info.pNext;
    }
    if (memory_priority_) {
        priority.priority = high_priority ? 1.0f : 0.5f;
        *next = &priority;
    }
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(device_, &info, nullptr, &memory));
    live_.device_allocations += 1;
    live_.device_bytes += static_cast<std::int64_t>(size);
    return memory;
}

void* MemoryAllocator::map_if_host_visible(VkDeviceMemory memory, std::uint32_t type) {
    if (!(properties_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) return nullptr;
    void* mapped = nullptr;
    VK_CHECK(vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, &mapped));
    return mapped;
}

MemoryAllocation MemoryAllocator::allocate(const MemoryRequest& request) {
    // The fault hook stands in for the driver at every request, not only at the ones that need a
    // new block: each resource's failure path is tried, as when each had an allocation of its own.
    if (const VkResult refused = fault_or(FaultPoint::Allocation, [] { return VK_SUCCESS; }); refused != VK_SUCCESS)
        throw_vulkan_error(refused, "vkAllocateMemory (a block's range or memory of its own)", __FILE__, __LINE__);
    const VkMemoryRequirements& needs = request.requirements;
    const std::uint32_t type = memory_type(needs.memoryTypeBits, request.properties);
    std::lock_guard lock(mutex_);
    MemoryAllocation out;
    out.size = needs.size;
    if (request.dedicated || needs.size >= kLargestBlock / 2) {
        out.memory = allocate_memory(needs.size, type, request.gpu_written, &request);
        out.mapped = map_if_host_visible(out.memory, type);
        live_.device_used_bytes += static_cast<std::int64_t>(needs.size);
        return out;
    }
    const VkDeviceSize alignment = std::max<VkDeviceSize>(needs.alignment, 1);
    std::size_t in_class = 0;
    std::size_t free_slot = blocks_.size();
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
        Block* block = blocks_[i].get();
        if (!block) {
            free_slot = std::min(free_slot, i);
            continue;
        }
        if (block->type != type || block->optimal_image != request.optimal_image ||
            block->high_priority != request.gpu_written)
            continue;
        ++in_class;
        if (const std::optional<std::uint64_t> offset = block->ranges.allocate(needs.size, alignment)) {
            out.memory = block->memory;
            out.offset = *offset;
            out.block = static_cast<std::uint32_t>(i);
            out.mapped = block->mapped ? static_cast<char*>(block->mapped) + *offset : nullptr;
            live_.device_used_bytes += static_cast<std::int64_t>(needs.size);
            return out;
        }
    }
    // A new block, each of a class twice the one before (up to the largest), at least the request.
    VkDeviceSize size = kFirstBlock << std::min<std::size_t>(in_class, 4);
    size = std::min(size, kLargestBlock);
    while (size < needs.size) size *= 2;
    auto block = std::make_unique<Block>();
    block->memory = allocate_memory(size, type, request.gpu_written, nullptr);
    block->ranges = FreeRanges(size);
    block->type = type;
    block->optimal_image = request.optimal_image;
    block->high_priority = request.gpu_written;
    try {
        block->mapped = map_if_host_visible(block->memory, type);
    } catch (...) {
        vkFreeMemory(device_, block->memory, nullptr);
        live_.device_allocations -= 1;
        live_.device_bytes -= static_cast<std::int64_t>(size);
        throw;
    }
    const std::optional<std::uint64_t> offset = block->ranges.allocate(needs.size, alignment);
    ENGINE_ASSERT(offset && *offset == 0, "a new block holds its first request at its start");
    out.memory = block->memory;
    out.offset = 0;
    out.mapped = block->mapped;
    out.block = static_cast<std::uint32_t>(free_slot);
    if (free_slot == blocks_.size()) {
        blocks_.push_back(std::move(block));
    } else {
        blocks_[free_slot] = std::move(block);
    }
    live_.device_used_bytes += static_cast<std::int64_t>(needs.size);
    return out;
}

void MemoryAllocator::free(MemoryAllocation& allocation) {
    if (!allocation) return;
    std::lock_guard lock(mutex_);
    live_.device_used_bytes -= static_cast<std::int64_t>(allocation.size);
    if (allocation.block == MemoryAllocation::kDedicated) {
        vkFreeMemory(device_, allocation.memory, nullptr); // unmaps implicitly
        live_.device_allocations -= 1;
        live_.device_bytes -= static_cast<std::int64_t>(allocation.size);
    } else {
        ENGINE_ASSERT(allocation.block < blocks_.size() && blocks_[allocation.block], "freeing into a live block");
        Block& block = *blocks_[allocation.block];
        block.ranges.free(allocation.offset, allocation.size);
        if (block.ranges.empty()) {
            // Given back unless it is its class's last block (kept for the next resource).
            const bool others = std::any_of(blocks_.begin(), blocks_.end(), [&](const std::unique_ptr<Block>& b) {
                return b && b.get() != &block && b->type == block.type && b->optimal_image == block.optimal_image &&
                       b->high_priority == block.high_priority;
            });
            if (others) {
                vkFreeMemory(device_, block.memory, nullptr);
                live_.device_allocations -= 1;
                live_.device_bytes -= static_cast<std::int64_t>(block.ranges.capacity());
                blocks_[allocation.block].reset();
            }
        }
    }
    allocation = {};
}

bool MemoryAllocator::host_visible_device_local() const {
    constexpr VkMemoryPropertyFlags kBoth = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
    for (std::uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
        if ((properties_.memoryTypes[i].propertyFlags & kBoth) == kBoth) return true;
    }
    return false;
}

std::size_t MemoryAllocator::block_count() const {
    std::lock_guard lock(mutex_);
    return static_cast<std::size_t>(
        std::count_if(blocks_.begin(), blocks_.end(), [](const auto& b) { return b != nullptr; }));
}

} // namespace engine::vulkan
