#include "engine/render/sort_key.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

#include "engine/core/assert.hpp"

namespace engine::render {
namespace {

constexpr unsigned kDigitBits = 11;
constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
constexpr std::uint64_t kDigitMask = kBuckets - 1;
constexpr unsigned kDigitCount = (64 + kDigitBits - 1) / kDigitBits; // 6: the last digit has 9 bits
// Below this the 6 x 2048 histogram costs more than the sort: insertion sort (stable too).
constexpr std::size_t kInsertionSortMax = 48;

bool is_sorted_by_key(const DrawItem* items, std::size_t n) {
    for (std::size_t i = 1; i < n; ++i) {
        if (items[i].key < items[i - 1].key) return false;
    }
    return true;
}

void insertion_sort(DrawItem* items, std::size_t n) {
    for (std::size_t i = 1; i < n; ++i) {
        const DrawItem item = items[i];
        std::size_t j = i;
        // Strictly greater: equal keys stay where they were (stable).
        for (; j > 0 && items[j - 1].key > item.key; --j) items[j] = items[j - 1];
        items[j] = item;
    }
}

} // namespace

unsigned radix_sort(std::vector<DrawItem>& items, std::vector<DrawItem>& scratch) {
    const std::size_t n = items.size();
    if (n < 2 || is_sorted_by_key(items.data(), n)) return 0;
    if (n <= kInsertionSortMax) {
        insertion_sort(items.data(), n);
        return 1;
    }

    ENGINE_ASSERT(n <= 0xFFFFFFFFu, "radix_sort counts items in 32 bits");
    // All six histograms in one read of the keys; 48 KiB, so it stays in L1/L2 while it fills.
    std::array<std::array<std::uint32_t, kBuckets>, kDigitCount> counts{};
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t key = items[i].key;
        for (unsigned d = 0; d < kDigitCount; ++d) ++counts[d][(key >> (d * kDigitBits)) & kDigitMask];
    }

    // Only grows: clear() between frames keeps the capacity, so this allocates once.
    if (scratch.size() < n) scratch.resize(n);
    DrawItem* source = items.data();
    DrawItem* target = scratch.data();
    unsigned passes = 0;
    for (unsigned d = 0; d < kDigitCount; ++d) {
        const unsigned shift = d * kDigitBits;
        std::array<std::uint32_t, kBuckets>& bucket = counts[d];
        // Every item has the same digit: the pass would copy the array unchanged.
        if (bucket[(source[0].key >> shift) & kDigitMask] == n) continue;

        std::uint32_t offset = 0;
        for (std::uint32_t& count : bucket) {
            const std::uint32_t c = count;
            count = offset;
            offset += c;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const DrawItem item = source[i];
            target[bucket[(item.key >> shift) & kDigitMask]++] = item;
        }
        std::swap(source, target);
        ++passes;
    }

    // After an odd number of passes the result sits in scratch: trade the buffers instead of copying.
    if (source != items.data()) {
        scratch.resize(n); // only ever shrinks here; the extra capacity stays
        items.swap(scratch);
    }
    return passes;
}

std::span<const DrawItem> pass_range(std::span<const DrawItem> sorted, PassId pass) {
    const auto by_pass = [](const DrawItem& item, PassId p) { return key_pass(item.key) < p; };
    const auto first = std::lower_bound(sorted.begin(), sorted.end(), pass, by_pass);
    const auto last =
        std::partition_point(first, sorted.end(), [pass](const DrawItem& item) { return key_pass(item.key) == pass; });
    return {first, last};
}

} // namespace engine::render
