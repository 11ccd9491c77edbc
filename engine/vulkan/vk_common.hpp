#pragma once
// Internal to the backend: the only headers in the project that include Vulkan.
#include <vulkan/vulkan.h>

#include <string>

#include "engine/core/error.hpp"

namespace engine::vulkan {

const char* result_name(VkResult result);

[[noreturn]] void throw_vulkan_error(VkResult result, const char* call, const char* file, int line);

} // namespace engine::vulkan

// Every create/submit result is checked in every build: a failure becomes an engine::Error that
// names the call, the result and the place.
#define VK_CHECK(call)                                                                         \
    do {                                                                                       \
        const VkResult vk_check_result_ = (call);                                              \
        if (vk_check_result_ != VK_SUCCESS)                                                    \
            ::engine::vulkan::throw_vulkan_error(vk_check_result_, #call, __FILE__, __LINE__); \
    } while (false)
