#include "engine/vulkan/swapchain.hpp"

#include <algorithm>

namespace engine::vulkan {

Swapchain::Swapchain(Context& context, VkExtent2D wanted, bool vsync) : context_(context), vsync_(vsync) {
    create(wanted, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device);
    destroy_images();
    if (swapchain_) vkDestroySwapchainKHR(context_.device, swapchain_, nullptr);
}

void Swapchain::recreate(VkExtent2D wanted) {
    VK_CHECK(vkDeviceWaitIdle(context_.device));
    const VkSwapchainKHR old = swapchain_;
    destroy_images();
    create(wanted, old);
    vkDestroySwapchainKHR(context_.device, old, nullptr);
}

void Swapchain::destroy_images() {
    for (VkSemaphore s : present_semaphores_) vkDestroySemaphore(context_.device, s, nullptr);
    present_semaphores_.clear();
    images_.clear();
}

void Swapchain::create(VkExtent2D wanted, VkSwapchainKHR old) {
    VkPhysicalDevice gpu = context_.physical_device;
    VkSurfaceKHR surface = context_.surface;
    VkSurfaceCapabilitiesKHR caps{};
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
        throw Error("swapchain: the surface does not allow TRANSFER_DST images, which presenting by blit needs");
    }

    std::uint32_t format_count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &format_count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(format_count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &format_count, formats.data()));
    if (formats.empty()) throw Error("swapchain: the surface reports no formats");
    VkSurfaceFormatKHR chosen = formats.front();
    for (const VkSurfaceFormatKHR& f : formats) {
        const bool srgb = f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB;
        if (srgb && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
            chosen = f;
            break;
        }
    }

    std::uint32_t mode_count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &mode_count, nullptr));
    std::vector<VkPresentModeKHR> modes(mode_count);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &mode_count, modes.data()));
    VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR; // always available: vsync
    if (!vsync_) {
        for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
            if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
                present_mode = m;
                break;
            }
        }
    }

    // 0xFFFFFFFF means "the swapchain decides", otherwise the surface's size is the only choice.
    extent_ = caps.currentExtent.width != 0xFFFFFFFFu
                  ? caps.currentExtent
                  : VkExtent2D{std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                               std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height)};

    std::uint32_t image_count = caps.minImageCount + 1;
    if (caps.maxImageCount != 0) image_count = std::min(image_count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = image_count;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = present_mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    VK_CHECK(vkCreateSwapchainKHR(context_.device, &info, nullptr, &swapchain_));

    std::uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device, swapchain_, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device, swapchain_, &count, images_.data()));
    present_semaphores_.resize(count, VK_NULL_HANDLE);
    VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkSemaphore& s : present_semaphores_)
        VK_CHECK(vkCreateSemaphore(context_.device, &semaphore_info, nullptr, &s));
}

} // namespace engine::vulkan
