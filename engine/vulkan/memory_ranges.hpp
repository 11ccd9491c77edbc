#pragma once
// The free ranges of one block of device memory (memory_allocator.hpp): which bytes are taken,
// first fit at an alignment, neighbours merged when freed. Plain offsets, no Vulkan, so the
// bookkeeping is tested without a device (tests/vulkan/memory_ranges_test.cpp).
#include <cstdint>
#include <optional>
#include <vector>

namespace engine::vulkan {

class FreeRanges {
public:
    explicit FreeRanges(std::uint64_t capacity);

    // The offset of `size` bytes at a multiple of `alignment` (a power of two), the first that
    // fits; nullopt when none does. The bytes skipped to align stay free.
    std::optional<std::uint64_t> allocate(std::uint64_t size, std::uint64_t alignment);
    // Gives back what allocate() returned at `offset` with the same `size`.
    void free(std::uint64_t offset, std::uint64_t size);

    std::uint64_t capacity() const { return capacity_; }
    std::uint64_t used() const { return used_; }
    bool empty() const { return used_ == 0; }
    std::size_t free_range_count() const { return ranges_.size(); }
    std::uint64_t largest_free() const;

private:
    struct Range {
        std::uint64_t offset;
        std::uint64_t size;
    };
    std::vector<Range> ranges_; // free, by offset, never touching (merged)
    std::uint64_t capacity_;
    std::uint64_t used_ = 0;
};

} // namespace engine::vulkan
