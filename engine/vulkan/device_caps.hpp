#pragma once
// Internal to engine/vulkan: what the backend learns of its device once, at start. What it can run
// (and, where it cannot, why: the frontend falls back with that reason), and its quirks: behaviour
// the specification leaves to the driver that the shaders must match, looked up in one table by
// driver (device_caps.cpp). No pass code looks at the device's name.
#include <string>
#include <string_view>

#include "engine/vulkan/context.hpp"

namespace engine::vulkan {

struct DeviceQuirks {
    // The blend unit rounds a float to the UNORM code above it, where the specification
    // recommends the nearest (llvmpipe). The tiled lighting's LDR shader rounds each light's
    // product as the light volumes' blend does, so the two modes match code for code.
    bool blend_rounds_up = false;
};

// The table: a quirk applies to a device whose driver is `driver`, or whose name contains
// `name_contains` where the driver does not say (VK_DRIVER_ID 0).
struct QuirkEntry {
    VkDriverId driver;
    std::string_view name_contains;
    DeviceQuirks quirks;
};
DeviceQuirks quirks_for(VkDriverId driver, std::string_view device_name);

struct DeviceCaps {
    std::string deferred_unsupported; // why this device cannot run the deferred passes; empty: it can
    bool tiled_lighting = false;      // it can store into every light buffer format from compute
    bool compact_hdr = false;         // R11G11B10F: blended, sampled and stored into (HdrFormat::Rg11B10F)
    VkSampleCountFlags msaa_counts = VK_SAMPLE_COUNT_1_BIT; // colour, depth and stencil all have them
    VkDriverId driver = VkDriverId(0);
    DeviceQuirks quirks;

    // The largest sample count the device renders colour and depth with that is <= requested.
    VkSampleCountFlagBits nearest_samples(int requested) const;
};

// Formats and limits the G-buffer, light buffer and MSAA need, from `context`'s device.
DeviceCaps probe_device_caps(const Context& context, VkFormat depth_stencil_format);

} // namespace engine::vulkan
