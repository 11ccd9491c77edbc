#include "engine/vulkan/memory_ranges.hpp"

#include <algorithm>

#include "engine/core/assert.hpp"

namespace engine::vulkan {

FreeRanges::FreeRanges(std::uint64_t capacity) : capacity_(capacity) {
    if (capacity > 0) ranges_.push_back({0, capacity});
}

std::optional<std::uint64_t> FreeRanges::allocate(std::uint64_t size, std::uint64_t alignment) {
    ENGINE_ASSERT(alignment > 0 && (alignment & (alignment - 1)) == 0, "alignments are powers of two");
    if (size == 0) return std::nullopt;
    for (std::size_t i = 0; i < ranges_.size(); ++i) {
        const Range range = ranges_[i];
        const std::uint64_t start = (range.offset + alignment - 1) & ~(alignment - 1);
        const std::uint64_t before = start - range.offset; // skipped to align: stays free
        if (before >= range.size || range.size - before < size) continue;
        const std::uint64_t after = range.size - before - size; // past the end: stays free
        const auto at = ranges_.begin() + static_cast<std::ptrdiff_t>(i);
        if (before > 0 && after > 0) {
            at->size = before;
            ranges_.insert(at + 1, {start + size, after});
        } else if (before > 0) {
            at->size = before;
        } else if (after > 0) {
            *at = {start + size, after};
        } else {
            ranges_.erase(at);
        }
        used_ += size;
        return start;
    }
    return std::nullopt;
}

void FreeRanges::free(std::uint64_t offset, std::uint64_t size) {
    ENGINE_ASSERT(size > 0 && offset + size <= capacity_ && size <= used_, "freeing what was allocated");
    auto next = std::lower_bound(ranges_.begin(), ranges_.end(), offset,
                                 [](const Range& r, std::uint64_t o) { return r.offset < o; });
    ENGINE_ASSERT(next == ranges_.end() || offset + size <= next->offset, "freed bytes overlap a free range");
    ENGINE_ASSERT(next == ranges_.begin() || std::prev(next)->offset + std::prev(next)->size <= offset,
                  "freed bytes overlap a free range");
    used_ -= size;
    const bool joins_next = next != ranges_.end() && offset + size == next->offset;
    const bool joins_previous = next != ranges_.begin() && std::prev(next)->offset + std::prev(next)->size == offset;
    if (joins_previous && joins_next) {
        std::prev(next)->size += size + next->size;
        ranges_.erase(next);
    } else if (joins_previous) {
        std::prev(next)->size += size;
    } else if (joins_next) {
        next->offset = offset;
        next->size += size;
    } else {
        ranges_.insert(next, {offset, size});
    }
}

std::uint64_t FreeRanges::largest_free() const {
    std::uint64_t largest = 0;
    for (const Range& range : ranges_) largest = std::max(largest, range.size);
    return largest;
}

} // namespace engine::vulkan
