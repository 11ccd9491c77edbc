// The device quirks table: what the shaders must match on a driver is looked up by the driver's
// id (or, where a driver gives none, by its device name), never sniffed in pass code.
#include <gtest/gtest.h>

#include "engine/vulkan/device_caps.hpp"

namespace engine::vulkan {
namespace {

TEST(DeviceQuirks, LlvmpipeRoundsBlendsUpByItsDriverIdOrItsName) {
    EXPECT_TRUE(quirks_for(VK_DRIVER_ID_MESA_LLVMPIPE, "whatever it calls itself").blend_rounds_up);
    EXPECT_TRUE(quirks_for(VkDriverId(0), "llvmpipe (LLVM 15.0.6, 256 bits)").blend_rounds_up);
}

TEST(DeviceQuirks, OtherDriversRoundToNearestAsTheSpecificationRecommends) {
    EXPECT_FALSE(quirks_for(VK_DRIVER_ID_NVIDIA_PROPRIETARY, "NVIDIA H100 80GB HBM3").blend_rounds_up);
    EXPECT_FALSE(quirks_for(VK_DRIVER_ID_MESA_RADV, "AMD Radeon RX 7900 XTX (RADV NAVI31)").blend_rounds_up);
    // A driver that names itself decides: a name that mentions llvmpipe on another driver does not.
    EXPECT_FALSE(quirks_for(VK_DRIVER_ID_INTEL_OPEN_SOURCE_MESA, "not llvmpipe").blend_rounds_up);
}

TEST(DeviceCaps, TheNearestSampleCountIsTheLargestSupportedAtOrBelowTheRequest) {
    DeviceCaps caps;
    caps.msaa_counts = VK_SAMPLE_COUNT_1_BIT | VK_SAMPLE_COUNT_4_BIT; // lavapipe's
    EXPECT_EQ(caps.nearest_samples(8), VK_SAMPLE_COUNT_4_BIT);
    EXPECT_EQ(caps.nearest_samples(4), VK_SAMPLE_COUNT_4_BIT);
    EXPECT_EQ(caps.nearest_samples(2), VK_SAMPLE_COUNT_1_BIT) << "tier 2's 2x renders without MSAA there";
    EXPECT_EQ(caps.nearest_samples(0), VK_SAMPLE_COUNT_1_BIT);
}

} // namespace
} // namespace engine::vulkan
