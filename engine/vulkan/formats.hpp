#pragma once
// Internal to engine/vulkan: the formats of the frame's images, which the pipelines that draw into
// them are made for (pipeline_library.hpp) and the features create them in (features/*.cpp).
#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

// The output is sRGB so shaders write linear colour and the hardware encodes it, as Unity's
// linear colour space does; the HDR scene colour is RGBA16F (Unity's ARGBHalf).
inline constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;
inline constexpr VkFormat kHdrColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
// The tier's other HDR format (render::HdrFormat::Rg11B10F): 32 bits, no alpha.
inline constexpr VkFormat kCompactHdrColorFormat = VK_FORMAT_B10G11R11_UFLOAT_PACK32;
// The G-buffer, as Unity's built-in deferred path lays it out (engine/vulkan/README.md,
// "Unity's deferred path: the facts we follow"). RT3 is the light buffer: kLdrLightFormat in LDR, the HDR scene colour
// (kHdrColorFormat) in HDR, so HDR frames need no copy before the post pass.
inline constexpr VkFormat kAlbedoFormat = VK_FORMAT_R8G8B8A8_SRGB;              // RT0: diffuse, occlusion
inline constexpr VkFormat kSpecularFormat = VK_FORMAT_R8G8B8A8_SRGB;            // RT1: specular, smoothness
inline constexpr VkFormat kNormalFormat = VK_FORMAT_A2B10G10R10_UNORM_PACK32;   // RT2: normal * 0.5 + 0.5
inline constexpr VkFormat kLdrLightFormat = VK_FORMAT_A2B10G10R10_UNORM_PACK32; // RT3 LDR: exp2(-light)
inline constexpr VkFormat kOverdrawFormat = VK_FORMAT_R16_SFLOAT;               // light-overdraw view: lights per pixel
// The screen-space shadow texture: one shadow term per pixel and shadowed directional light.
inline constexpr VkFormat kScreenShadowFormat = VK_FORMAT_R8_UNORM;
// The environment maps' cubes (probe_maps.cpp): HDR, what the sky and the captures hold.
inline constexpr VkFormat kEnvironmentFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

} // namespace engine::vulkan
