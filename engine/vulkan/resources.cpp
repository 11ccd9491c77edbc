#include "engine/vulkan/resources.hpp"

#include <string>

#include "engine/vulkan/memory_allocator.hpp"

namespace engine::vulkan {

namespace {

// Rethrows the exception in flight; a DeviceFailure gets `what` (the object being made) added.
[[noreturn]] void rethrow_naming(const std::string& what) {
    try {
        throw;
    } catch (const DeviceFailure& failure) {
        throw DeviceFailure(std::string(failure.what()) + " (" + what + ")");
    }
}

// The resource's memory needs (`query` fills them), with whether the driver prefers (or requires)
// memory of its own.
template <class Query>
MemoryRequest memory_request(Query&& query) {
    VkMemoryDedicatedRequirements dedicated{VK_STRUCTURE_TYPE_MEMORY_DEDICATED_REQUIREMENTS};
    VkMemoryRequirements2 requirements{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2, &dedicated};
    query(requirements);
    MemoryRequest request;
    request.requirements = requirements.memoryRequirements;
    request.dedicated = dedicated.prefersDedicatedAllocation || dedicated.requiresDedicatedAllocation;
    return request;
}

MemoryRequest buffer_request(VkDevice device, VkBuffer buffer) {
    MemoryRequest request = memory_request([&](VkMemoryRequirements2& requirements) {
        const VkBufferMemoryRequirementsInfo2 info{VK_STRUCTURE_TYPE_BUFFER_MEMORY_REQUIREMENTS_INFO_2, nullptr,
                                                   buffer};
        vkGetBufferMemoryRequirements2(device, &info, &requirements);
    });
    request.buffer = buffer;
    return request;
}

MemoryRequest image_request(VkDevice device, VkImage image) {
    MemoryRequest request = memory_request([&](VkMemoryRequirements2& requirements) {
        const VkImageMemoryRequirementsInfo2 info{VK_STRUCTURE_TYPE_IMAGE_MEMORY_REQUIREMENTS_INFO_2, nullptr, image};
        vkGetImageMemoryRequirements2(device, &info, &requirements);
    });
    request.image = image;
    request.optimal_image = true;
    return request;
}

} // namespace

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible)
    : device_(context.device), allocator_(context.memory.get()), size_(size) {
    // A failed call part-way (an allocation the device refuses) must not leak what was made.
    try {
        VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        info.size = size;
        info.usage = usage;
        info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer_));

        MemoryRequest request = buffer_request(device_, buffer_);
        request.properties = host_visible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                          : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        // Written by the GPU: storage buffers (the tiled lighting's); the rest the host or a copy writes.
        request.gpu_written = (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) != 0 && !host_visible;
        memory_ = allocator_->allocate(request);
        VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_.memory, memory_.offset));
        mapped_ = memory_.mapped;
        tally_ = LiveTally(context.live.buffers);
    } catch (...) {
        reset();
        rethrow_naming("allocating a buffer of " + std::to_string(size) + " bytes");
    }
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        reset();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        allocator_ = std::exchange(other.allocator_, nullptr);
        memory_ = std::exchange(other.memory_, MemoryAllocation{});
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
        tally_ = std::move(other.tally_);
    }
    return *this;
}

void Buffer::reset() {
    if (!device_) return;
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    if (allocator_) allocator_->free(memory_);
    buffer_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
    size_ = 0;
    device_ = VK_NULL_HANDLE;
    tally_.release();
}

Image::Image(Context& context, const ImageDesc& desc)
    : device_(context.device), allocator_(context.memory.get()), desc_(desc) {
    // A failed call part-way (an allocation the device refuses) must not leak what was made.
    try {
        VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        info.imageType = VK_IMAGE_TYPE_2D;
        info.format = desc.format;
        info.extent = {desc.extent.width, desc.extent.height, 1};
        info.mipLevels = desc.mip_levels;
        info.arrayLayers = desc.layers;
        if (desc.cube) info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
        info.samples = desc.samples;
        info.tiling = VK_IMAGE_TILING_OPTIMAL;
        info.usage = desc.usage;
        info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        VK_CHECK(vkCreateImage(device_, &info, nullptr, &image_));

        MemoryRequest request = image_request(device_, image_);
        constexpr VkImageUsageFlags kGpuWritten = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                                  VK_IMAGE_USAGE_STORAGE_BIT;
        request.gpu_written = (desc.usage & kGpuWritten) != 0;
        memory_ = allocator_->allocate(request);
        bytes_ = memory_.size;
        VK_CHECK(vkBindImageMemory(device_, image_, memory_.memory, memory_.offset));

        VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view_info.image = image_;
        view_info.viewType =
            desc.cube ? (desc.layers > 6 || desc.array ? VK_IMAGE_VIEW_TYPE_CUBE_ARRAY : VK_IMAGE_VIEW_TYPE_CUBE)
            : desc.layers > 1 || desc.array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                            : VK_IMAGE_VIEW_TYPE_2D;
        view_info.format = desc.format;
        view_info.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, desc.layers};
        VK_CHECK(vkCreateImageView(device_, &view_info, nullptr, &view_));
        if (desc.sampled_aspect != 0) {
            view_info.subresourceRange.aspectMask = desc.sampled_aspect;
            VK_CHECK(vkCreateImageView(device_, &view_info, nullptr, &sampled_view_));
        }
        if (desc.layers > 1 || desc.array) {
            view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
            view_info.subresourceRange = {desc.aspect, 0, 1, 0, 1};
            layer_views_.resize(desc.layers, VK_NULL_HANDLE);
            for (std::uint32_t layer = 0; layer < desc.layers; ++layer) {
                view_info.subresourceRange.baseArrayLayer = layer;
                VK_CHECK(vkCreateImageView(device_, &view_info, nullptr, &layer_views_[layer]));
            }
        }
        constexpr VkImageUsageFlags kAttachment =
            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        if (desc.mip_levels > 1 && (desc.usage & kAttachment) != 0) {
            view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
            mip_views_.resize(std::size_t(desc.mip_levels) * desc.layers, VK_NULL_HANDLE);
            for (std::uint32_t mip = 0; mip < desc.mip_levels; ++mip) {
                for (std::uint32_t layer = 0; layer < desc.layers; ++layer) {
                    view_info.subresourceRange = {desc.aspect, mip, 1, layer, 1};
                    VK_CHECK(vkCreateImageView(device_, &view_info, nullptr, &mip_views_[mip * desc.layers + layer]));
                }
            }
        }
        tally_ = LiveTally(context.live.images);
    } catch (...) {
        reset();
        rethrow_naming("allocating a " + std::to_string(desc.extent.width) + "x" + std::to_string(desc.extent.height) +
                       " image of " + std::to_string(desc.layers) + " layer(s), " + std::to_string(desc.mip_levels) +
                       " mip(s), VkFormat " + std::to_string(static_cast<int>(desc.format)));
    }
}

VkImageView Image::attachment_view(std::uint32_t mip, std::uint32_t layer) const {
    if (mip >= desc_.mip_levels || layer >= desc_.layers || (mip > 0 && mip_views_.empty())) {
        throw Error("image: no view of mip " + std::to_string(mip) + ", layer " + std::to_string(layer) + " (it has " +
                    std::to_string(desc_.mip_levels) + " mip(s), " + std::to_string(desc_.layers) + " layer(s)" +
                    (mip_views_.empty() ? ", views of mip 0 only)" : ")"));
    }
    if (!mip_views_.empty()) return mip_views_[mip * desc_.layers + layer];
    return desc_.layers > 1 ? layer_views_[layer] : view_;
}

bool same_image(const ImageDesc& a, const ImageDesc& b) {
    return a.format == b.format && a.extent.width == b.extent.width && a.extent.height == b.extent.height &&
           a.usage == b.usage && a.aspect == b.aspect && a.mip_levels == b.mip_levels &&
           a.sampled_aspect == b.sampled_aspect && a.samples == b.samples && a.layers == b.layers && a.cube == b.cube &&
           a.array == b.array;
}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        reset();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        allocator_ = std::exchange(other.allocator_, nullptr);
        memory_ = std::exchange(other.memory_, MemoryAllocation{});
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        sampled_view_ = std::exchange(other.sampled_view_, VK_NULL_HANDLE);
        layer_views_ = std::move(other.layer_views_);
        other.layer_views_.clear();
        mip_views_ = std::move(other.mip_views_);
        other.mip_views_.clear();
        desc_ = other.desc_;
        bytes_ = std::exchange(other.bytes_, 0);
        tally_ = std::move(other.tally_);
    }
    return *this;
}

void Image::reset() {
    if (!device_) return;
    for (VkImageView layer : layer_views_) vkDestroyImageView(device_, layer, nullptr);
    layer_views_.clear();
    for (VkImageView mip : mip_views_) vkDestroyImageView(device_, mip, nullptr);
    mip_views_.clear();
    if (sampled_view_) vkDestroyImageView(device_, sampled_view_, nullptr);
    if (view_) vkDestroyImageView(device_, view_, nullptr);
    if (image_) vkDestroyImage(device_, image_, nullptr);
    if (allocator_) allocator_->free(memory_);
    view_ = VK_NULL_HANDLE;
    sampled_view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    device_ = VK_NULL_HANDLE;
    bytes_ = 0;
    tally_.release();
}

VkImageMemoryBarrier2 image_barrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                                    VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = src_stage;
    barrier.srcAccessMask = src_access;
    barrier.dstStageMask = dst_stage;
    barrier.dstAccessMask = dst_access;
    barrier.oldLayout = from;
    barrier.newLayout = to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
    return barrier;
}

void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                      VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    const VkImageMemoryBarrier2 barrier =
        image_barrier(image, aspect, from, to, src_stage, src_access, dst_stage, dst_access);
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

void host_read_barrier(VkCommandBuffer cmd) {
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

void ensure_capacity(Context& context, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage) {
    const VkDeviceSize wanted = bytes < 256 ? 256 : bytes;
    if (buffer && buffer.size() >= wanted) return;
    VkDeviceSize size = buffer ? buffer.size() : 256;
    while (size < wanted) size *= 2;
    buffer = Buffer(context, size, usage, true);
}

} // namespace engine::vulkan
