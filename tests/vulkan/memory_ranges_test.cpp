// The device memory allocator's bookkeeping (engine/vulkan/memory_ranges.hpp): first fit at an
// alignment, the skipped bytes kept, neighbours merged on free, and a random churn checked
// against a byte map so no two live ranges ever overlap.
#include "engine/vulkan/memory_ranges.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace engine::vulkan {
namespace {

TEST(FreeRanges, FirstFitAtAnAlignmentKeepsTheSkippedBytes) {
    FreeRanges ranges(1024);
    EXPECT_EQ(ranges.allocate(10, 1), 0u);
    // The next 256-aligned start is 256: bytes 10..255 stay free, and a small request fits there.
    EXPECT_EQ(ranges.allocate(100, 256), 256u);
    EXPECT_EQ(ranges.allocate(16, 16), 16u);
    EXPECT_EQ(ranges.used(), 126u);
    EXPECT_EQ(ranges.free_range_count(), 3u); // 10..15, 32..255, 356..1023
    EXPECT_EQ(ranges.largest_free(), 1024u - 356u);
}

TEST(FreeRanges, RefusesWhatDoesNotFit) {
    FreeRanges ranges(1000);
    EXPECT_FALSE(ranges.allocate(1001, 1));
    EXPECT_FALSE(ranges.allocate(0, 1));
    EXPECT_EQ(ranges.allocate(1000, 8), 0u);
    EXPECT_FALSE(ranges.allocate(1, 1));
    // 900 bytes free from 100, but none at a multiple of 1024.
    ranges.free(100, 900);
    EXPECT_FALSE(ranges.allocate(1, 1024));
    EXPECT_EQ(ranges.allocate(1, 128), 128u);
}

TEST(FreeRanges, FreedNeighboursMergeIntoOneRange) {
    FreeRanges ranges(300);
    const auto a = ranges.allocate(100, 1);
    const auto b = ranges.allocate(100, 1);
    const auto c = ranges.allocate(100, 1);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(ranges.free_range_count(), 0u);
    ranges.free(*a, 100);
    ranges.free(*c, 100);
    EXPECT_EQ(ranges.free_range_count(), 2u);
    ranges.free(*b, 100); // joins both sides
    EXPECT_EQ(ranges.free_range_count(), 1u);
    EXPECT_TRUE(ranges.empty());
    EXPECT_EQ(ranges.largest_free(), 300u);
    EXPECT_EQ(ranges.allocate(300, 4), 0u);
}

TEST(FreeRanges, RandomChurnNeverOverlapsAndEndsWhole) {
    constexpr std::uint64_t kCapacity = 1 << 16;
    FreeRanges ranges(kCapacity);
    std::vector<int> owner(kCapacity, -1);
    struct Live {
        std::uint64_t offset, size;
    };
    std::vector<Live> live;
    std::mt19937 random(7);
    for (int step = 0; step < 4000; ++step) {
        if (live.empty() || random() % 3 != 0) {
            const std::uint64_t size = 1 + random() % 2000;
            const std::uint64_t alignment = std::uint64_t(1) << (random() % 9);
            const auto offset = ranges.allocate(size, alignment);
            if (!offset) continue;
            ASSERT_EQ(*offset % alignment, 0u);
            ASSERT_LE(*offset + size, kCapacity);
            for (std::uint64_t i = *offset; i < *offset + size; ++i) {
                ASSERT_EQ(owner[i], -1) << "byte " << i << " handed out twice";
                owner[i] = step;
            }
            live.push_back({*offset, size});
        } else {
            const std::size_t pick = random() % live.size();
            for (std::uint64_t i = live[pick].offset; i < live[pick].offset + live[pick].size; ++i) owner[i] = -1;
            ranges.free(live[pick].offset, live[pick].size);
            live.erase(live.begin() + static_cast<std::ptrdiff_t>(pick));
        }
    }
    std::uint64_t held = 0;
    for (const Live& l : live) held += l.size;
    EXPECT_EQ(ranges.used(), held);
    for (const Live& l : live) ranges.free(l.offset, l.size);
    EXPECT_TRUE(ranges.empty());
    EXPECT_EQ(ranges.free_range_count(), 1u);
    EXPECT_EQ(ranges.largest_free(), kCapacity);
}

} // namespace
} // namespace engine::vulkan
