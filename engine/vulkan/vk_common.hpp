#pragma once
// Internal to the backend: the only headers in the project that include Vulkan.
#include <vulkan/vulkan.h>

#include <string>

#include "engine/core/error.hpp"
#include "engine/vulkan/testing.hpp"

namespace engine::vulkan {

const char* result_name(VkResult result);

// Throws engine::DeviceFailure for a lost device or exhausted memory, engine::Error otherwise.
[[noreturn]] void throw_vulkan_error(VkResult result, const char* call, const char* file, int line);

// Fault injection (engine/vulkan/testing.hpp arms it; test builds only): the calls that can fail
// under a correct program go through fault_or, which returns the armed result instead of making
// the call when one is due at that point.
VkResult take_injected_fault(FaultPoint point); // VK_SUCCESS when none is due
template <class Call>
VkResult fault_or(FaultPoint point, Call&& call) {
    const VkResult injected = take_injected_fault(point);
    if (injected == VK_SUCCESS) return call();
    // A swapchain's answers (testing.hpp): the call happens, so its semaphores are signalled and
    // waited as the driver would; only an acquire that is out of date acquires nothing.
    const bool call_anyway =
        injected == VK_SUBOPTIMAL_KHR || (injected == VK_ERROR_OUT_OF_DATE_KHR && point != FaultPoint::Acquire);
    if (!call_anyway) return injected;
    const VkResult real = call();
    return real == VK_SUCCESS ? injected : real;
}

} // namespace engine::vulkan

// Every create/submit result is checked in every build: a failure becomes an engine::Error that
// names the call, the result and the place.
#define VK_CHECK(call)                                                                         \
    do {                                                                                       \
        const VkResult vk_check_result_ = (call);                                              \
        if (vk_check_result_ != VK_SUCCESS)                                                    \
            ::engine::vulkan::throw_vulkan_error(vk_check_result_, #call, __FILE__, __LINE__); \
    } while (false)

// VK_CHECK for the calls that can fail under a correct program (a submit, a fence wait, an
// allocation): the test builds' fault injection (testing.hpp) can stand in for the driver's answer.
#define VK_CHECK_FAULTABLE(point, call)                                                            \
    do {                                                                                           \
        const VkResult vk_check_result_ = ::engine::vulkan::fault_or(point, [&] { return call; }); \
        if (vk_check_result_ != VK_SUCCESS)                                                        \
            ::engine::vulkan::throw_vulkan_error(vk_check_result_, #call, __FILE__, __LINE__);     \
    } while (false)
