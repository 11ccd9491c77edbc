// Device profiles (engine/vulkan/device_profile.hpp) without a device: the file's fields, the
// errors that name a bad one, and that a profile only takes away from what a device reports.
#include "engine/vulkan/device_profile.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/error.hpp"
#include "expect_error.hpp"

namespace engine::vulkan {
namespace {

std::string write_profile(const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / ("engine_profile_" + name + ".json")).string();
    std::ofstream(path) << text;
    return path;
}

TEST(DeviceProfile, ReadsEveryField) {
    const DeviceProfile p = load_device_profile(write_profile(
        "all", R"({"name": "all", "limits": {"minUniformBufferOffsetAlignment": 256, "maxMemoryAllocationCount": 4096,
                   "maxPushConstantsSize": 128, "maxImageDimension2D": 8192, "sampleCounts": [1, 4]},
                   "timestampValidBits": 0, "hostVisibleDeviceLocal": false,
                   "formats": {"D24_UNORM_S8_UINT": "unsupported", "B10G11R11_UFLOAT_PACK32": "no-storage"}})"));
    EXPECT_EQ(p.name, "all");
    EXPECT_EQ(p.min_uniform_buffer_offset_alignment, 256u);
    EXPECT_EQ(p.max_memory_allocation_count, 4096u);
    EXPECT_EQ(p.max_push_constants_size, 128u);
    EXPECT_EQ(p.max_image_dimension_2d, 8192u);
    EXPECT_EQ(p.sample_counts, VkSampleCountFlags(VK_SAMPLE_COUNT_1_BIT | VK_SAMPLE_COUNT_4_BIT));
    EXPECT_EQ(p.timestamp_valid_bits, 0u);
    EXPECT_FALSE(p.host_visible_device_local);
    EXPECT_EQ(apply_format(p, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT), 0u);
    EXPECT_EQ(apply_format(p, VK_FORMAT_B10G11R11_UFLOAT_PACK32,
                           VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT),
              VkFormatFeatureFlags(VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT));
    EXPECT_EQ(apply_format(p, VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT),
              VkFormatFeatureFlags(VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT));
}

TEST(DeviceProfile, ABadFieldIsAnErrorNamingTheFileAndField) {
    testing::expect_error_containing([] { load_device_profile(write_profile("unknown", R"({"colour": 1})")); },
                                     "unknown field 'colour'");
    testing::expect_error_containing(
        [] { load_device_profile(write_profile("limit", R"({"limits": {"maxViewports": 1}})")); },
        "unknown limit 'maxViewports'");
    testing::expect_error_containing(
        [] { load_device_profile(write_profile("align", R"({"limits": {"minUniformBufferOffsetAlignment": 100}})")); },
        "limits.minUniformBufferOffsetAlignment must be a power of two");
    testing::expect_error_containing(
        [] { load_device_profile(write_profile("samples", R"({"limits": {"sampleCounts": [2, 4]}})")); },
        "limits.sampleCounts must hold 1");
    testing::expect_error_containing(
        [] { load_device_profile(write_profile("format", R"({"formats": {"R8_UNORM": "unsupported"}})")); },
        "unknown format 'R8_UNORM'");
    testing::expect_error_containing([] { load_device_profile(write_profile("json", "{")); }, "is not JSON");
    testing::expect_error_containing([] { load_device_profile("/nonexistent/profile.json"); },
                                     "device profile /nonexistent/profile.json: cannot be read");
}

TEST(DeviceProfile, OnlyTakesAwayFromWhatTheDeviceReports) {
    DeviceProfile p;
    p.min_uniform_buffer_offset_alignment = 64;
    p.max_memory_allocation_count = 4096;
    p.max_image_dimension_2d = 32768; // more than the device: stays the device's
    p.sample_counts = VK_SAMPLE_COUNT_1_BIT | VK_SAMPLE_COUNT_2_BIT | VK_SAMPLE_COUNT_8_BIT;
    VkPhysicalDeviceLimits limits{};
    limits.minUniformBufferOffsetAlignment = 256; // stricter than the profile: stays
    limits.maxMemoryAllocationCount = 0xFFFFFFFFu;
    limits.maxImageDimension2D = 16384;
    limits.framebufferColorSampleCounts = VK_SAMPLE_COUNT_1_BIT | VK_SAMPLE_COUNT_4_BIT;
    apply_limits(p, limits);
    EXPECT_EQ(limits.minUniformBufferOffsetAlignment, 256u);
    EXPECT_EQ(limits.maxMemoryAllocationCount, 4096u);
    EXPECT_EQ(limits.maxImageDimension2D, 16384u);
    EXPECT_EQ(limits.framebufferColorSampleCounts, VkSampleCountFlags(VK_SAMPLE_COUNT_1_BIT));
}

TEST(DeviceProfile, WithoutHostVisibleDeviceLocalMemoryOneTypeBecomesTwo) {
    VkPhysicalDeviceMemoryProperties device{};
    device.memoryTypeCount = 1;
    device.memoryTypes[0] = {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                 VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                             0};
    const ProfiledMemoryTypes same = apply_memory(nullptr, device);
    EXPECT_EQ(same.properties.memoryTypeCount, 1u);
    DeviceProfile p;
    p.host_visible_device_local = false;
    const ProfiledMemoryTypes split = apply_memory(&p, device);
    ASSERT_EQ(split.properties.memoryTypeCount, 2u);
    EXPECT_EQ(split.properties.memoryTypes[0].propertyFlags,
              VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT));
    EXPECT_EQ(split.properties.memoryTypes[1].propertyFlags,
              VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT));
    EXPECT_EQ(split.device_type, (std::vector<std::uint32_t>{0, 0}));
}

} // namespace
} // namespace engine::vulkan
