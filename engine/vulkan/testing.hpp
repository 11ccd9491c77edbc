#pragma once
// Test-only hooks into the backend. Production code never calls these.
namespace engine::vulkan {
class Backend;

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
