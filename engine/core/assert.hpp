#pragma once

// ENGINE_ASSERT(condition, message): catches programmer mistakes (a broken precondition, an
// invariant that cannot fail unless the code is wrong). Where asserts are enabled (every build but
// Release: ENGINE_ENABLE_ASSERTS, set by engine/core/CMakeLists.txt) a failure prints the
// condition, the message and file:line to stderr, then aborts so a debugger stops right there.
// Disabled, the condition is not evaluated at all, so it must have no side effects; it still
// sits in an unevaluated sizeof, so it keeps compiling and its variables count as used.
//
// Bad input (a file, a scene, a command-line flag) is not a programmer mistake: throw
// engine::Error for it instead (engine/core/error.hpp).

namespace engine::detail {

[[noreturn]] void assert_failed(const char* condition, const char* message, const char* file, int line) noexcept;

} // namespace engine::detail

#ifndef ENGINE_ENABLE_ASSERTS
#define ENGINE_ENABLE_ASSERTS 1
#endif

#if !ENGINE_ENABLE_ASSERTS
#define ENGINE_ASSERT(condition, message) static_cast<void>(sizeof(static_cast<bool>(condition)))
#else
#define ENGINE_ASSERT(condition, message)                \
    (static_cast<bool>(condition) ? static_cast<void>(0) \
                                  : ::engine::detail::assert_failed(#condition, message, __FILE__, __LINE__))
#endif
