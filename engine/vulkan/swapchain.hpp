#pragma once
// The window's swapchain: a presentation sink. The scene is rendered offscreen and blitted here,
// so the renderer never depends on the swapchain's format, size or image count.
#include <cstdint>
#include <vector>

#include "engine/vulkan/context.hpp"

namespace engine::vulkan {

class Swapchain {
public:
    Swapchain(Context& context, VkExtent2D wanted, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // Waits for the device, then rebuilds for the new size (resize, out-of-date, suboptimal).
    void recreate(VkExtent2D wanted);

    VkSwapchainKHR handle() const { return swapchain_; }
    VkExtent2D extent() const { return extent_; }
    VkImage image(std::uint32_t index) const { return images_[index]; }
    // One "render finished" semaphore per image: present may still hold the previous one.
    VkSemaphore present_semaphore(std::uint32_t index) const { return present_semaphores_[index]; }
    std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }

private:
    void create(VkExtent2D wanted, VkSwapchainKHR old);
    void destroy_images();

    Context& context_;
    bool vsync_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<VkSemaphore> present_semaphores_;
};

} // namespace engine::vulkan
