// The device-fault hook of engine/vulkan/testing.hpp: one armed fault for the whole process (a test
// arms it, then drives one backend), consumed by the first call at its point that is due.
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "engine/vulkan/vk_common.hpp"

namespace engine::vulkan {

namespace {

struct ArmedFault {
    FaultPoint point = FaultPoint::Submit;
    VkResult result = VK_SUCCESS;
    unsigned calls_first = 0;
};

std::mutex armed_mutex;
std::optional<ArmedFault> armed;
std::atomic<bool> any_armed{false}; // the per-call check without the lock

constexpr bool kHookBuilt = ENGINE_FAULT_INJECTION != 0;

} // namespace

bool inject_device_fault_for_test(FaultPoint point, DeviceFault fault, unsigned calls_first) {
    if (!kHookBuilt) return false;
    const std::lock_guard lock(armed_mutex);
    const VkResult result = fault == DeviceFault::DeviceLost           ? VK_ERROR_DEVICE_LOST
                            : fault == DeviceFault::OutOfDeviceMemory  ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                            : fault == DeviceFault::SwapchainOutOfDate ? VK_ERROR_OUT_OF_DATE_KHR
                                                                       : VK_SUBOPTIMAL_KHR;
    armed = ArmedFault{point, result, calls_first};
    any_armed.store(true, std::memory_order_release);
    return true;
}

VkResult take_injected_fault(FaultPoint point) {
    if (!kHookBuilt || !any_armed.load(std::memory_order_acquire)) return VK_SUCCESS;
    const std::lock_guard lock(armed_mutex);
    if (!armed || armed->point != point) return VK_SUCCESS;
    if (armed->calls_first > 0) {
        --armed->calls_first;
        return VK_SUCCESS;
    }
    const VkResult result = armed->result;
    armed.reset();
    any_armed.store(false, std::memory_order_release);
    return result;
}

void arm_device_fault_from_environment() {
    const char* value = std::getenv("ENGINE_INJECT_FAULT");
    if (value == nullptr || *value == '\0') return;
    const std::string where = std::string("ENGINE_INJECT_FAULT=") + value;
    if (!kHookBuilt) throw Error(where, "this build has no fault injection (it is a Release build)");
    const std::string_view text(value);
    const std::size_t first = text.find(':');
    const std::size_t second = first == std::string_view::npos ? first : text.find(':', first + 1);
    if (first == std::string_view::npos) throw Error(where, "expected POINT:FAULT[:CALLS_FIRST]");
    const std::string_view point_name = text.substr(0, first);
    const std::string_view fault_name =
        text.substr(first + 1, second == std::string_view::npos ? std::string_view::npos : second - first - 1);
    std::optional<FaultPoint> point;
    if (point_name == "submit") point = FaultPoint::Submit;
    if (point_name == "present") point = FaultPoint::Present;
    if (point_name == "fence-wait") point = FaultPoint::FenceWait;
    if (point_name == "allocation") point = FaultPoint::Allocation;
    if (point_name == "acquire") point = FaultPoint::Acquire;
    if (!point) throw Error(where, "the point must be submit, present, fence-wait, allocation or acquire");
    std::optional<DeviceFault> fault;
    if (fault_name == "device-lost") fault = DeviceFault::DeviceLost;
    if (fault_name == "out-of-device-memory") fault = DeviceFault::OutOfDeviceMemory;
    if (fault_name == "out-of-date") fault = DeviceFault::SwapchainOutOfDate;
    if (fault_name == "suboptimal") fault = DeviceFault::SwapchainSuboptimal;
    if (!fault) throw Error(where, "the fault must be device-lost, out-of-device-memory, out-of-date or suboptimal");
    unsigned calls_first = 0;
    if (second != std::string_view::npos) {
        const std::string digits(text.substr(second + 1));
        char* end = nullptr;
        const unsigned long parsed = std::strtoul(digits.c_str(), &end, 10);
        if (digits.empty() || *end != '\0' || parsed > 1'000'000'000ul) {
            throw Error(where, "CALLS_FIRST must be a number of calls (0 and up)");
        }
        calls_first = static_cast<unsigned>(parsed);
    }
    inject_device_fault_for_test(*point, *fault, calls_first);
}

} // namespace engine::vulkan
