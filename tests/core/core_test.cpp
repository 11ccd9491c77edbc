#include "engine/core/assert.hpp"
#include "engine/core/error.hpp"
#include "engine/core/handle.hpp"
#include "engine/core/log.hpp"

#include <gtest/gtest.h>

#include <string>
#include <unordered_set>

namespace engine {
namespace {

TEST(Error, NamesWhereAndWhat) {
    const Error error("scene.json: node 12", "parent index 40 out of range");
    EXPECT_STREQ(error.what(), "scene.json: node 12: parent index 40 out of range");
    EXPECT_STREQ(Error("plain message").what(), "plain message");
}

TEST(Error, IsARuntimeError) { EXPECT_THROW(throw Error("where", "what"), std::runtime_error); }

TEST(Assert, PassingConditionDoesNothing) {
    int evaluations = 0;
    ENGINE_ASSERT(++evaluations == 1, "evaluated once in debug builds");
#if !ENGINE_ENABLE_ASSERTS
    EXPECT_EQ(evaluations, 0) << "with asserts disabled the condition is not evaluated";
#else
    EXPECT_EQ(evaluations, 1);
#endif
}

#if ENGINE_ENABLE_ASSERTS // death tests exist only where asserts are compiled in
TEST(AssertDeathTest, FailureAbortsWithFileLineAndMessage) {
    EXPECT_DEATH(ENGINE_ASSERT(1 + 1 == 3, "arithmetic is broken"),
                 "core_test\\.cpp:[0-9]+: assertion failed: arithmetic is broken \\(1 \\+ 1 == 3\\)");
}
#endif

TEST(Log, WritesOnePrefixedLinePerCall) {
    ::testing::internal::CaptureStderr();
    log::info("loaded 3 meshes");
    log::warn("texture missing");
    log::error("shader failed");
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              "[engine] info: loaded 3 meshes\n[engine] warn: texture missing\n[engine] error: shader failed\n");
}

using WidgetHandle = Handle<struct WidgetTag>;

TEST(Handle, DefaultIsInvalidAndIdsCompare) {
    EXPECT_FALSE(WidgetHandle{}.valid());
    EXPECT_TRUE(WidgetHandle{0}.valid());
    EXPECT_EQ(WidgetHandle{4}, WidgetHandle{4});
    EXPECT_NE(WidgetHandle{4}, WidgetHandle{5});
    const std::unordered_set<WidgetHandle> set{WidgetHandle{1}, WidgetHandle{2}, WidgetHandle{1}};
    EXPECT_EQ(set.size(), 2u);
}

} // namespace
} // namespace engine
