// libFuzzer's entry point for one target: compiled once per target with ENGINE_FUZZ_TARGET set to
// its function's name (tests/fuzz/CMakeLists.txt).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    engine::fuzz::ENGINE_FUZZ_TARGET(engine::fuzz::Input(data, size));
    return 0;
}
