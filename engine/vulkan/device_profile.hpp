#pragma once
// A device profile: what a device unlike this one reports, laid over what this one does, so the
// engine makes that device's choices here (issue 27: the Khronos profiles layer is not packaged
// in Debian 12). Test builds read one from ENGINE_DEVICE_PROFILE=FILE.json when a Context is made;
// tests/data/device_profiles holds the ones the render tests run under. A profile only takes away:
// smaller limits, fewer sample counts, format features removed, no timestamps, and memory types
// split so that none is both device-local and host-visible (a discrete GPU without resizable BAR).
// The file:
//   {"name": "...",
//    "limits": {"minUniformBufferOffsetAlignment": 256, "maxMemoryAllocationCount": 4096,
//               "maxPushConstantsSize": 128, "maxImageDimension2D": 8192, "sampleCounts": [1, 2, 4]},
//    "timestampValidBits": 0,
//    "hostVisibleDeviceLocal": false,
//    "formats": {"D24_UNORM_S8_UINT": "unsupported", "B10G11R11_UFLOAT_PACK32": "no-storage"}}
// Every field is optional; an unknown one, a wrong type or a value that would add to what the
// device has is an engine::Error naming the file and the field.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

struct DeviceProfile {
    std::string name;
    std::optional<VkDeviceSize> min_uniform_buffer_offset_alignment;
    std::optional<std::uint32_t> max_memory_allocation_count;
    std::optional<std::uint32_t> max_push_constants_size;
    std::optional<std::uint32_t> max_image_dimension_2d;
    std::optional<VkSampleCountFlags> sample_counts; // framebuffer colour, depth and stencil
    std::optional<std::uint32_t> timestamp_valid_bits;
    bool host_visible_device_local = true;
    std::vector<std::pair<VkFormat, VkFormatFeatureFlags>> removed_features; // optimal tiling
};

DeviceProfile load_device_profile(const std::string& path);
// ENGINE_DEVICE_PROFILE's profile in a test build; nullopt when unset (and always in Release).
std::optional<DeviceProfile> device_profile_from_environment();

// The profile over what the device reports.
void apply_limits(const DeviceProfile& profile, VkPhysicalDeviceLimits& limits);
VkFormatFeatureFlags apply_format(const DeviceProfile& profile, VkFormat format, VkFormatFeatureFlags features);
// Memory types as the profile shows them, each with the device's type it allocates from: without
// host-visible device-local memory, a type that is both becomes two, one of each.
struct ProfiledMemoryTypes {
    VkPhysicalDeviceMemoryProperties properties{};
    std::vector<std::uint32_t> device_type; // per shown type
};
ProfiledMemoryTypes apply_memory(const DeviceProfile* profile, const VkPhysicalDeviceMemoryProperties& device);

} // namespace engine::vulkan
