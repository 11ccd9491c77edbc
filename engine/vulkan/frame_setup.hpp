#pragma once
// Internal to engine/vulkan: what declaring a frame (frame_features.hpp) reads and writes besides
// the plan, as plain data, so a frame's graph can be declared and checked without a device
// (tests/vulkan/frame_declaration_test.cpp).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/render/frame_plan.hpp"
#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

// The device's formats and limits, where the frame goes and the images outside the graph it
// touches.
struct FrameSetup {
    VkExtent2D output{1, 1};
    VkFormat depth_stencil_format = VK_FORMAT_D24_UNORM_S8_UINT;
    VkFormat depth_map_format = VK_FORMAT_D16_UNORM;            // the shadow maps' (FramePlan::shadow_maps_32bit)
    VkFormat hdr_format = VK_FORMAT_R16G16B16A16_SFLOAT;        // the plan's HDR colour on this device
    std::uint32_t max_image_size = 16384;                       // maxImageDimension2D
    VkSampleCountFlagBits msaa_samples = VK_SAMPLE_COUNT_1_BIT; // the device's nearest to the plan's
    bool tiled_lighting = true;                                 // it can store into the light buffer formats
    bool ui = false;                                            // the UI overlay draws this frame
    struct Swapchain {
        VkImage image = VK_NULL_HANDLE;
        VkExtent2D extent{};
    };
    std::optional<Swapchain> swapchain; // the frame is presented into this image
    // Where in the swapchain image the output goes (FrameRequest::view_rect), `output` large; the
    // UI then draws over the whole window. Empty: the output is the window.
    std::optional<VkRect2D> view_rect;
    struct ProbeFace {
        std::uint32_t slot = 0, face = 0;
        VkImage cube = VK_NULL_HANDLE; // the probe's captured cube (at rest: kEnvironmentRest)
        std::uint32_t resolution = 0;
        std::uint32_t mips = 1; // the cube's (the capture writes mip 0; the prefilter the rest)
    };
    std::optional<ProbeFace> probe_face;           // a probe capture: the frame ends in this face
    VkImageView environment_maps = VK_NULL_HANDLE; // the cube array the frames sample
};

// What declaring keeps from frame to frame: the cached shadow maps (spot, point: persistent graph
// images), the size and layer count of last frame's image, and which of its layers hold a map.
// An image of another shape is a new one, and so is one that a frame went without (the pool may
// have let it go): they hold none.
struct FrameHistory {
    struct HeldMap {
        std::uint32_t size = 0, layer_count = 0;
        std::uint64_t last_frame = 0;
        std::vector<bool> layers;
    };
    std::uint64_t frames_declared = 0; // the frame being declared is this one
    std::array<HeldMap, render::kShadowMapKinds> held_maps;
};

// What declaring found out, for the frame's result.
struct FrameDeclared {
    std::vector<std::uint32_t> drawn_depth_views;        // FrameResult::drawn_depth_views
    VkExtent2D depth_capture_extent{};                   // of the depth map layer read back (0: none)
    VkFormat depth_capture_format = VK_FORMAT_D16_UNORM; // its format (the frame's depth_map_format)
};

} // namespace engine::vulkan
