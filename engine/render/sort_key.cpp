#include "engine/render/sort_key.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>

#include "engine/core/assert.hpp"

namespace engine::render {
namespace {

// Digits are at most this wide: 8192 buckets (32 KiB of counts each) still sit in L1/L2 while
// they fill, and 13 bits take a whole 12-bit depth bucket plus a mesh bit in one pass. Fewer items
// get narrower digits (digit_bits_for): clearing and summing buckets must not cost more than the items.
constexpr unsigned kMaxDigitBits = 13;
constexpr unsigned kMinDigitBits = 8;
constexpr unsigned kMaxDigits = (64 + kMinDigitBits - 1) / kMinDigitBits; // 8
// Below this the histograms cost more than the sort: insertion sort (stable too).
constexpr std::size_t kInsertionSortMax = 48;

void insertion_sort(DrawItem* items, std::size_t n) {
    for (std::size_t i = 1; i < n; ++i) {
        const DrawItem item = items[i];
        std::size_t j = i;
        // Strictly greater: equal keys stay where they were (stable).
        for (; j > 0 && items[j - 1].key > item.key; --j) items[j] = items[j - 1];
        items[j] = item;
    }
}

struct Digit {
    unsigned shift;
    unsigned bits;
    std::uint64_t mask() const { return (std::uint64_t{1} << bits) - 1; }
};

// Windows over the bits that differ between keys, lowest first: each starts at the lowest varying
// bit not covered yet and ends at the highest varying bit within kMaxDigitBits of it. Bits that
// every key shares need no pass, and a window never spends buckets on constant bits above its
// last varying one. A frame's keys vary in few places (depth, a few mesh and material bits), so
// this is usually two passes where fixed 11-bit digits need three.
unsigned place_digits(std::uint64_t varying, unsigned max_bits, std::array<Digit, kMaxDigits>& digits) {
    unsigned count = 0;
    while (varying != 0) {
        const auto shift = static_cast<unsigned>(std::countr_zero(varying));
        const std::uint64_t window = (varying >> shift) & ((std::uint64_t{1} << max_bits) - 1);
        const auto bits = static_cast<unsigned>(std::bit_width(window));
        digits[count++] = {shift, bits};
        const unsigned end = shift + bits;
        varying = end >= 64 ? 0 : varying & (~std::uint64_t{0} << end);
    }
    return count;
}

// Every digit's histogram in one read of the keys. The digit count is a template parameter so
// the shifts and masks stay in registers and the loop over digits unrolls: with a run-time count
// the loop reloads them per item and per digit, which made this the sort's slowest loop.
template <unsigned kDigits>
void fill_histograms(const DrawItem* items, std::size_t n, const Digit* digits, std::uint32_t* const* counts) {
    unsigned shift[kDigits];
    std::uint64_t mask[kDigits];
    std::uint32_t* bucket[kDigits];
    for (unsigned d = 0; d < kDigits; ++d) {
        shift[d] = digits[d].shift;
        mask[d] = digits[d].mask();
        bucket[d] = counts[d];
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t key = items[i].key;
        for (unsigned d = 0; d < kDigits; ++d) ++bucket[d][(key >> shift[d]) & mask[d]];
    }
}

void fill_histograms(const DrawItem* items, std::size_t n, const Digit* digits, unsigned digit_count,
                     std::uint32_t* const* counts) {
    switch (digit_count) {
        case 1:
            return fill_histograms<1>(items, n, digits, counts);
        case 2: // a frame's keys
            return fill_histograms<2>(items, n, digits, counts);
        case 3:
            return fill_histograms<3>(items, n, digits, counts);
        default:
            for (unsigned d = 0; d < digit_count; d += 3) {
                const unsigned left = digit_count - d;
                if (left >= 3)
                    fill_histograms<3>(items, n, digits + d, counts + d);
                else if (left == 2)
                    fill_histograms<2>(items, n, digits + d, counts + d);
                else
                    fill_histograms<1>(items, n, digits + d, counts + d);
            }
    }
}

// What one read of the keys tells: which bits are set in some and which in all, and whether
// they are in order.
struct KeyCheck {
    std::uint64_t any_set = 0;
    std::uint64_t all_set = ~std::uint64_t{0};
    bool sorted = true;
};

// The check, and in the same read the histograms of `kDigits` guessed digits (0: none).
template <unsigned kDigits>
KeyCheck check_and_fill(const DrawItem* items, std::size_t n, const Digit* digits, std::uint32_t* const* counts) {
    unsigned shift[kDigits + 1];
    std::uint64_t mask[kDigits + 1];
    std::uint32_t* bucket[kDigits + 1];
    for (unsigned d = 0; d < kDigits; ++d) {
        shift[d] = digits[d].shift;
        mask[d] = digits[d].mask();
        bucket[d] = counts[d];
    }
    KeyCheck check;
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t key = items[i].key;
        check.any_set |= key;
        check.all_set &= key;
        check.sorted &= previous <= key;
        previous = key;
        for (unsigned d = 0; d < kDigits; ++d) ++bucket[d][(key >> shift[d]) & mask[d]];
    }
    return check;
}

// Points counts[d] at each digit's buckets in scratch.counts, all zero.
void clear_histograms(const Digit* digits, unsigned digit_count, std::vector<std::uint32_t>& storage,
                      std::array<std::uint32_t*, kMaxDigits>& counts) {
    std::size_t buckets = 0;
    for (unsigned d = 0; d < digit_count; ++d) buckets += std::size_t{1} << digits[d].bits;
    storage.assign(buckets, 0);
    std::uint32_t* next = storage.data();
    for (unsigned d = 0; d < digit_count; ++d) {
        counts[d] = next;
        next += std::size_t{1} << digits[d].bits;
    }
}

} // namespace

unsigned radix_sort(std::vector<DrawItem>& items, SortScratch& scratch) {
    const std::size_t n = items.size();
    if (n < 2) return 0;
    // About twice as many buckets as items at most (1000 items: 11 bits, 100k: 13).
    const unsigned max_bits = std::clamp(static_cast<unsigned>(std::bit_width(n)) + 1, kMinDigitBits, kMaxDigitBits);
    // One read: already sorted? Which key bits differ between items (set in some, clear in
    // others)? And, guessing that they are the bits that varied last time, those digits' histograms.
    std::array<Digit, kMaxDigits> guess{};
    unsigned guess_count = 0;
    if (n > kInsertionSortMax && scratch.last_varying_bits != 0) {
        guess_count = place_digits(scratch.last_varying_bits, max_bits, guess);
    }
    std::array<std::uint32_t*, kMaxDigits> counts{};
    KeyCheck check;
    switch (guess_count) {
        case 1:
            clear_histograms(guess.data(), 1, scratch.counts, counts);
            check = check_and_fill<1>(items.data(), n, guess.data(), counts.data());
            break;
        case 2:
            clear_histograms(guess.data(), 2, scratch.counts, counts);
            check = check_and_fill<2>(items.data(), n, guess.data(), counts.data());
            break;
        case 3: // a frame with depth views: their view field is one more digit
            clear_histograms(guess.data(), 3, scratch.counts, counts);
            check = check_and_fill<3>(items.data(), n, guess.data(), counts.data());
            break;
        default:
            guess_count = 0;
            check = check_and_fill<0>(items.data(), n, guess.data(), counts.data());
    }
    const std::uint64_t varying = check.any_set ^ check.all_set;
    scratch.last_varying_bits = varying;
    if (check.sorted) return 0;
    if (n <= kInsertionSortMax) {
        insertion_sort(items.data(), n);
        return 1;
    }

    ENGINE_ASSERT(n <= 0xFFFFFFFFu, "radix_sort counts items in 32 bits");
    std::array<Digit, kMaxDigits> digits{};
    const unsigned digit_count = place_digits(varying, max_bits, digits);
    const bool guessed_right =
        digit_count == guess_count &&
        std::equal(digits.begin(), digits.begin() + digit_count, guess.begin(),
                   [](const Digit& a, const Digit& b) { return a.shift == b.shift && a.bits == b.bits; });
    if (!guessed_right) {
        // Every digit's histogram, filled in one more read of the keys. Sized once: capacity stays.
        clear_histograms(digits.data(), digit_count, scratch.counts, counts);
        fill_histograms(items.data(), n, digits.data(), digit_count, counts.data());
    }

    // Only grows: clear() between frames keeps the capacity, so this allocates once. With room to
    // spare: the caller gets this buffer back after an odd number of passes, and a frame's item
    // count wobbles (its array may grow a little before the next sort) without reallocating.
    if (scratch.items.capacity() < n) scratch.items.reserve(n + n / 8);
    if (scratch.items.size() < n) scratch.items.resize(n);
    DrawItem* source = items.data();
    DrawItem* target = scratch.items.data();
    for (unsigned d = 0; d < digit_count; ++d) {
        const unsigned shift = digits[d].shift;
        const std::uint64_t mask = digits[d].mask();
        std::uint32_t* bucket = counts[d];
        std::uint32_t offset = 0;
        for (std::size_t b = 0, size = std::size_t{1} << digits[d].bits; b < size; ++b) {
            const std::uint32_t c = bucket[b];
            bucket[b] = offset;
            offset += c;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const DrawItem item = source[i];
            target[bucket[(item.key >> shift) & mask]++] = item;
        }
        std::swap(source, target);
    }

    // After an odd number of passes the result sits in scratch: trade the buffers instead of copying.
    if (source != items.data()) {
        scratch.items.resize(n); // only ever shrinks here; the extra capacity stays
        items.swap(scratch.items);
    }
    return digit_count;
}

std::span<const DrawItem> pass_range(std::span<const DrawItem> sorted, std::uint32_t view, PassId pass) {
    // The view and pass fields sit side by side at the key's top: compare them as one number.
    namespace kl = key_layout;
    const std::uint64_t wanted =
        (kl::kView.encode(view) | kl::kPass.encode(static_cast<std::uint64_t>(pass))) >> kl::kPass.shift;
    const auto top = [](const DrawItem& item) { return item.key >> kl::kPass.shift; };
    const auto first = std::lower_bound(sorted.begin(), sorted.end(), wanted,
                                        [&](const DrawItem& item, std::uint64_t w) { return top(item) < w; });
    const auto last =
        std::partition_point(first, sorted.end(), [&](const DrawItem& item) { return top(item) == wanted; });
    return {first, last};
}

} // namespace engine::render
