#pragma once
// RAII owners for buffers, images and the deferred release of whatever a frame in flight may use.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "engine/vulkan/context.hpp"
#include "engine/vulkan/memory_allocator.hpp"

namespace engine::vulkan {

// Their memory is the context's allocator's (memory_allocator.hpp): a range of a shared block, or
// an allocation of its own.
class Buffer {
public:
    Buffer() = default;
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible);
    ~Buffer() { reset(); }
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; } // host-visible buffers stay mapped for their lifetime
    explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }
    void reset();

private:
    VkDevice device_ = VK_NULL_HANDLE;
    MemoryAllocator* allocator_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    MemoryAllocation memory_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    LiveTally tally_;
};

struct ImageDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    VkImageUsageFlags usage = 0;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    std::uint32_t mip_levels = 1;
    // Non-zero: a second view of just these aspects, for sampling (a depth/stencil image can only
    // be sampled through a view of one aspect).
    VkImageAspectFlags sampled_aspect = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // > 1: a multisampled attachment (forward MSAA)
    // Array layers; `cube` (layers 6, or a multiple of 6) makes the whole-image view a cube map (array). With more than
    // one layer (or an array of one), each layer also gets a 2D view of its own to render into or sample alone
    // (layer_view()). An attachment with a mip chain (the environment cubes) gets a 2D view of each
    // mip of each layer too (attachment_view()).
    std::uint32_t layers = 1;
    bool cube = false;
    // The whole-image view is an array even of one layer (sampler2DArray reads it), or with `cube`
    // of one cube (samplerCubeArray).
    bool array = false;
};
bool same_image(const ImageDesc& a, const ImageDesc& b); // every field equal

class Image {
public:
    Image() = default;
    Image(Context& context, const ImageDesc& desc);
    ~Image() { reset(); }
    Image(Image&& other) noexcept { *this = std::move(other); }
    Image& operator=(Image&& other) noexcept;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkImageView sampled_view() const { return sampled_view_ ? sampled_view_ : view_; }
    // A 2D view of one layer (an attachment of a pass that draws one cascade or cube face).
    VkImageView layer_view(std::uint32_t layer) const { return layer_views_.empty() ? view_ : layer_views_.at(layer); }
    // A 2D view of one mip of one layer to draw into (mip 0 of a single-layer image without a mip
    // chain: view()). An Error for a subresource the image has no view of.
    VkImageView attachment_view(std::uint32_t mip, std::uint32_t layer) const;
    const ImageDesc& desc() const { return desc_; }
    VkDeviceSize bytes() const { return bytes_; } // the device memory it holds; 0 when empty
    explicit operator bool() const { return image_ != VK_NULL_HANDLE; }
    void reset();

private:
    VkDevice device_ = VK_NULL_HANDLE;
    MemoryAllocator* allocator_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    MemoryAllocation memory_;
    VkImageView view_ = VK_NULL_HANDLE;
    VkImageView sampled_view_ = VK_NULL_HANDLE;
    std::vector<VkImageView> layer_views_;
    std::vector<VkImageView> mip_views_; // attachments with a mip chain: per (mip, layer), mip-major
    ImageDesc desc_{};
    VkDeviceSize bytes_ = 0;
    LiveTally tally_;
};

// Owns one handle a device made and destroys it with `Destroy` when it goes (or is replaced), so
// the backend's teardown is the members' destructors in reverse order of declaration, not a list
// kept by hand. Converts to the raw handle for Vulkan calls.
template <class Handle, auto Destroy>
class DeviceObject {
public:
    DeviceObject() = default;
    DeviceObject(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
    ~DeviceObject() { reset(); }
    DeviceObject(DeviceObject&& other) noexcept { *this = std::move(other); }
    DeviceObject& operator=(DeviceObject&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = other.device_;
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    operator Handle() const { return handle_; } // NOLINT: used where Vulkan wants the handle
    const Handle* address() const { return &handle_; }
    // For a vkCreate* call: frees the current handle and gives where the new one goes.
    Handle* replace(VkDevice device) {
        reset();
        device_ = device;
        return &handle_;
    }
    void reset() {
        if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
        handle_ = VK_NULL_HANDLE;
    }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    Handle handle_ = VK_NULL_HANDLE;
};
using OwnedFence = DeviceObject<VkFence, &vkDestroyFence>;
using OwnedSemaphore = DeviceObject<VkSemaphore, &vkDestroySemaphore>;
using OwnedCommandPool = DeviceObject<VkCommandPool, &vkDestroyCommandPool>;
using OwnedQueryPool = DeviceObject<VkQueryPool, &vkDestroyQueryPool>;
using OwnedSampler = DeviceObject<VkSampler, &vkDestroySampler>;
using OwnedDescriptorPool = DeviceObject<VkDescriptorPool, &vkDestroyDescriptorPool>;
using OwnedDescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, &vkDestroyDescriptorSetLayout>;
using OwnedPipelineLayout = DeviceObject<VkPipelineLayout, &vkDestroyPipelineLayout>;

// Grows a host-visible buffer to at least `bytes` (doubling, at least 256): the old one is dropped,
// so call it only once the frame slot's fence has been waited on.
void ensure_capacity(Context& context, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage);

// Objects a frame in flight may still read are moved here and destroyed once that frame's fence
// has signalled (the fence covers all earlier submissions too, so any frame slot's queue is safe).
class RetireQueue {
public:
    template <class T>
    void retire(T&& object) {
        items_.push_back(std::make_unique<Holder<std::decay_t<T>>>(std::forward<T>(object)));
    }
    void release_all() { items_.clear(); }
    std::size_t size() const { return items_.size(); }

private:
    struct Retired {
        virtual ~Retired() = default;
    };
    template <class T>
    struct Holder final : Retired {
        explicit Holder(T&& o) : object(std::move(o)) {}
        T object;
    };
    std::vector<std::unique_ptr<Retired>> items_;
};

// One image layout transition as a sync2 barrier, whole image (all mips and layers).
VkImageMemoryBarrier2 image_barrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                                    VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

// A full image layout transition (sync2), coarse on purpose: the passes are few and large.
void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                      VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

// What the transfers before it wrote into buffers, made visible to the host (a readback).
void host_read_barrier(VkCommandBuffer cmd);

} // namespace engine::vulkan
