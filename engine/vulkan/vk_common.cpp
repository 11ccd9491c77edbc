#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

const char* result_name(VkResult result) {
    switch (result) {
#define ENGINE_RESULT_CASE(name) \
    case name:                   \
        return #name
        ENGINE_RESULT_CASE(VK_SUCCESS);
        ENGINE_RESULT_CASE(VK_NOT_READY);
        ENGINE_RESULT_CASE(VK_TIMEOUT);
        ENGINE_RESULT_CASE(VK_INCOMPLETE);
        ENGINE_RESULT_CASE(VK_SUBOPTIMAL_KHR);
        ENGINE_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY);
        ENGINE_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY);
        ENGINE_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED);
        ENGINE_RESULT_CASE(VK_ERROR_DEVICE_LOST);
        ENGINE_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED);
        ENGINE_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT);
        ENGINE_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT);
        ENGINE_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT);
        ENGINE_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER);
        ENGINE_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS);
        ENGINE_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED);
        ENGINE_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR);
        ENGINE_RESULT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR);
        ENGINE_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR);
#undef ENGINE_RESULT_CASE
        default:
            return "VkResult(unknown)";
    }
}

void throw_vulkan_error(VkResult result, const char* call, const char* file, int line) {
    const std::string message = std::string("vulkan: ") + call + " returned " + result_name(result) + " at " + file +
                                ":" + std::to_string(line);
    if (result == VK_ERROR_DEVICE_LOST || result == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
        result == VK_ERROR_OUT_OF_HOST_MEMORY) {
        throw DeviceFailure(message);
    }
    throw Error(message);
}

} // namespace engine::vulkan
