#include "engine/core/assert.hpp"

#include <cstdio>
#include <cstdlib>

namespace engine::detail {

void assert_failed(const char* condition, const char* message, const char* file, int line) noexcept {
    std::fprintf(stderr, "%s:%d: assertion failed: %s (%s)\n", file, line, message, condition);
    std::fflush(stderr);
    std::abort();
}

} // namespace engine::detail
