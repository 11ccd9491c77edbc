#pragma once
// Test-only hooks into the backend. Production code never calls these.
namespace engine::vulkan {
class Backend;

// Device faults on demand (test builds: every configuration but Release). After `calls_first`
// more calls at `point` reach the driver, the next one returns `fault` instead (once), as a lost
// device or a full heap would: queue submits, presents, fence waits, memory allocations (every
// buffer's and image's request to the allocator, memory_allocator.hpp, block or not). Returns
// false, arming nothing, in a build without the hook.
// The environment variable ENGINE_INJECT_FAULT=POINT:FAULT[:CALLS_FIRST] (POINT submit, present,
// fence-wait, allocation or acquire; FAULT device-lost, out-of-device-memory, out-of-date or
// suboptimal) arms the same when a
// Backend is created, so a test can make the demo's own process fail; a malformed value is an
// engine::Error naming it.
// SwapchainOutOfDate and SwapchainSuboptimal are what a window system answers while it resizes:
// not failures, the backend recreates its swapchain and goes on. At Acquire an out-of-date answer
// stands in for the call; otherwise those two are put in place of a call that succeeded.
enum class FaultPoint : unsigned char { Submit, Present, FenceWait, Allocation, Acquire };
enum class DeviceFault : unsigned char { DeviceLost, OutOfDeviceMemory, SwapchainOutOfDate, SwapchainSuboptimal };
bool inject_device_fault_for_test(FaultPoint point, DeviceFault fault, unsigned calls_first = 0);
void arm_device_fault_from_environment(); // Backend's constructor calls it

// Makes one deliberate, harmless API misuse that the validation layer reports as an error
// (a sampler with anisotropy enabled although the feature was not), so a test can prove that
// validation errors are counted and fail the run.
void provoke_validation_error_for_test(Backend& backend);

// Records two transfer writes to one buffer with no barrier between them, a write-after-write
// hazard that only the validation layer's synchronization validation reports (as an error), so a
// test can prove that the render tests run with it on and that hazards fail them.
void provoke_sync_hazard_for_test(Backend& backend);

// Creates a sampler and never destroys it, so the validation layer's object tracker reports it
// when the backend destroys its device: proves that leaks reported at teardown are counted (in
// BackendOptions::validation_error_count, which outlives the backend).
void leak_a_sampler_for_test(Backend& backend);
} // namespace engine::vulkan
