#include "engine/vulkan/device_caps.hpp"

#include <array>

#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

constexpr std::array kQuirks = {
    // Mesa 22.3 llvmpipe: UNORM blend results round up (measured: 30+ LDR lights drifted 8/255
    // until the shaders rounded to codes themselves; engine/vulkan/README.md, "lavapipe").
    QuirkEntry{VK_DRIVER_ID_MESA_LLVMPIPE, "llvmpipe", {.blend_rounds_up = true}},
};

} // namespace

DeviceQuirks quirks_for(VkDriverId driver, std::string_view device_name) {
    for (const QuirkEntry& entry : kQuirks) {
        const bool by_driver = driver != VkDriverId(0) && driver == entry.driver;
        const bool by_name = driver == VkDriverId(0) && device_name.find(entry.name_contains) != std::string_view::npos;
        if (by_driver || by_name) return entry.quirks;
    }
    return {};
}

VkSampleCountFlagBits DeviceCaps::nearest_samples(int requested) const {
    for (int s = 64; s > 1; s /= 2) {
        if (s <= requested && (msaa_counts & static_cast<VkSampleCountFlags>(s)))
            return static_cast<VkSampleCountFlagBits>(s);
    }
    return VK_SAMPLE_COUNT_1_BIT;
}

DeviceCaps probe_device_caps(const Context& context, VkFormat depth_stencil_format) {
    DeviceCaps caps;
    // Unity falls back to forward where multiple render targets are missing; so do we, with the
    // reason, for each thing the deferred passes rely on.
    const VkFormatFeatureFlags target = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    const VkFormatFeatureFlags blended = target | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT;
    if (context.properties.limits.maxColorAttachments < 4) {
        caps.deferred_unsupported = "fewer than 4 colour attachments";
    } else if (!context.format_supports(kAlbedoFormat, target)) {
        caps.deferred_unsupported = "no RGBA8 sRGB G-buffer target";
    } else if (!context.format_supports(kNormalFormat, blended)) {
        caps.deferred_unsupported = "no A2B10G10R10 G-buffer target with blending";
    } else if (!context.format_supports(kOverdrawFormat, blended)) {
        caps.deferred_unsupported = "no R16F target with blending";
    } else if (!context.format_supports(depth_stencil_format, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)) {
        caps.deferred_unsupported = "the depth/stencil format cannot be sampled";
    }
    // Tiled lighting loads and stores RT3 (and the overdraw count) in a compute shader.
    caps.tiled_lighting = true;
    for (const VkFormat format : {kLdrLightFormat, kHdrColorFormat, kOverdrawFormat}) {
        caps.tiled_lighting =
            caps.tiled_lighting && context.format_supports(format, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT);
    }
    caps.compact_hdr = context.format_supports(kCompactHdrColorFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT |
                                                                           VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                                                           VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT);
    const VkPhysicalDeviceLimits& limits = context.properties.limits;
    caps.msaa_counts = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts &
                       limits.framebufferStencilSampleCounts;
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &driver;
    vkGetPhysicalDeviceProperties2(context.physical_device, &properties);
    caps.driver = driver.driverID;
    caps.quirks = quirks_for(caps.driver, context.properties.deviceName);
    return caps;
}

} // namespace engine::vulkan
