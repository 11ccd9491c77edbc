#pragma once
// Sort keys and draw items: every visible object of every pass of every view becomes one 16-byte
// DrawItem whose 64-bit key orders the frame. One radix sort of the keys puts the views in order
// (the camera, view 0, first; bgfx orders its views the same way), each view's passes in execution
// order, each pass's queues in order (opaque, cutout, transparent), and inside a queue the draws
// that can share state (and be batched) next to each other: opaque front to back, transparent back
// to front.
//
// Key layout, most significant bit first. The top 12 bits are the same for every queue; below them
// the layout depends on whether the queue sorts back to front (sorts_back_to_front()).
//
//  Opaque and cutout queues (state first, then depth front to back):
//   63  59 58  54 53 52 51     44 43  40 39 38          26 25          12 11          0
//  +------+------+-----+---------+------+--+-------------+--------------+-------------+
//  | view | pass |queue|  light  | pipe |mw|   material  |     mesh     | depth bucket|
//  |  5   |  5   |  2  |    8    |  4   |1 |      13     |      14      |     12      |
//  +------+------+-----+---------+------+--+-------------+--------------+-------------+
//
//  Transparent queue (depth first, inverted: far draws sort first, so blending composes correctly):
//   63  59 58  54 53 52 51                   30 29  26 25     18 17 16      8 7      0
//  +------+------+-----+------------------------+------+---------+--+---------+--------+
//  | view | pass |queue| inverted depth bucket  | pipe |  light  |mw| material|  mesh  |
//  |  5   |  5   |  2  |           22           |  4   |    8    |1 |    9    |   8    |
//  +------+------+-----+------------------------+------+---------+--+---------+--------+
//
//  view      correctness: the FramePlan::views index (kMaxViews = 32 fit 5 bits), so every view's
//            draws form one run; the camera is view 0.
//  pass      correctness: PassId, in execution order inside a view.
//  queue     correctness: RenderQueue; opaque < cutout < transparent (cutout after opaque so the
//            cheaper, early-z friendly draws fill depth first, as Unity's Geometry < AlphaTest).
//  depth     transparent: correctness (back to front); opaque: optimisation (front to back, less
//            overdraw), last so it never splits a batch.
//  light     optimisation, may be truncated: light index + 1, saturated at 255 (kNoLight -> 0), so a
//            forward add pass draws light by light and same-light draws can merge. Exact for the
//            first 254 lights of a frame. In the transparent layout it sits under the pipeline, so
//            an object's base draw (lower pipeline value) precedes its add draws at equal depth.
//  pipeline  optimisation, may be truncated: shader variant / pipeline, low 4 bits.
//  mw        optimisation: mirrored winding (negative determinant). Mirrored objects can be neither
//            instanced nor batched with the others, so grouping them keeps the others together.
//  material, mesh: optimisation, may be truncated to the low bits; batching compares the full ids.
//
// Depth quantisation: a piecewise-linear log2 of t = view_depth / far_plane, read straight off the
// float's exponent and top mantissa bits. It covers the 16 octaves t in [2^-16, 1) with
// 2^(bits - 4) even steps per octave (opaque: 256 per octave, about 0.3% of the depth; transparent:
// 2^18 per octave, about 4e-6 of it), so precision follows perspective's own distribution instead
// of wasting most buckets on the far half. Depths at or below far / 65536 (and negative or NaN
// ones) share bucket 0; depths at or beyond the far plane share the last bucket.
#include <bit>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "engine/render/frame_plan.hpp"
#include "engine/scene/material.hpp"

namespace engine::render {

// A key field: its lowest bit and its mask, already shifted into place.
struct KeyField {
    unsigned shift;
    std::uint64_t mask;

    constexpr std::uint64_t encode(std::uint64_t value) const { return (value << shift) & mask; }
    constexpr std::uint64_t decode(std::uint64_t key) const { return (key & mask) >> shift; }
};

constexpr KeyField make_key_field(unsigned shift, unsigned bits) {
    return {shift, ((bits >= 64 ? ~0ull : (1ull << bits) - 1)) << shift};
}

// Render queues inside a pass, in draw order.
enum class RenderQueue : std::uint8_t {
    Opaque = 0,
    Cutout = 1,
    Transparent = 2, // Fade and Transparent materials alike: both blend, so both go back to front
};

constexpr RenderQueue queue_for(scene::RenderingMode mode) {
    switch (mode) {
        case scene::RenderingMode::Opaque:
            return RenderQueue::Opaque;
        case scene::RenderingMode::Cutout:
            return RenderQueue::Cutout;
        case scene::RenderingMode::Fade:
        case scene::RenderingMode::Transparent:
            return RenderQueue::Transparent;
    }
    return RenderQueue::Opaque;
}

constexpr bool sorts_back_to_front(RenderQueue queue) { return queue >= RenderQueue::Transparent; }

namespace key_layout {

inline constexpr KeyField kView = make_key_field(59, 5);
inline constexpr KeyField kPass = make_key_field(54, 5);
inline constexpr KeyField kQueue = make_key_field(52, 2);

namespace opaque {
inline constexpr KeyField kLight = make_key_field(44, 8);
inline constexpr KeyField kPipeline = make_key_field(40, 4);
inline constexpr KeyField kWinding = make_key_field(39, 1);
inline constexpr KeyField kMaterial = make_key_field(26, 13);
inline constexpr KeyField kMesh = make_key_field(12, 14);
inline constexpr KeyField kDepth = make_key_field(0, 12);
} // namespace opaque

namespace transparent {
inline constexpr unsigned kDepthBits = 22;
inline constexpr KeyField kDepth = make_key_field(30, kDepthBits);
inline constexpr KeyField kPipeline = make_key_field(26, 4);
inline constexpr KeyField kLight = make_key_field(18, 8);
inline constexpr KeyField kWinding = make_key_field(17, 1);
inline constexpr KeyField kMaterial = make_key_field(8, 9);
inline constexpr KeyField kMesh = make_key_field(0, 8);
} // namespace transparent

// True when the fields' masks are pairwise disjoint and together cover all 64 bits.
constexpr bool tiles_the_key(std::span<const KeyField> fields) {
    std::uint64_t covered = 0;
    for (const KeyField& field : fields) {
        if ((covered & field.mask) != 0) return false;
        covered |= field.mask;
    }
    return covered == ~0ull;
}

inline constexpr KeyField kOpaqueFields[] = {
    kView,         kPass,          kQueue, opaque::kLight, opaque::kPipeline, opaque::kWinding, opaque::kMaterial,
    opaque::kMesh, opaque::kDepth,
};
inline constexpr KeyField kTransparentFields[] = {
    kView,
    kPass,
    kQueue,
    transparent::kDepth,
    transparent::kPipeline,
    transparent::kLight,
    transparent::kWinding,
    transparent::kMaterial,
    transparent::kMesh,
};
static_assert(tiles_the_key(kOpaqueFields), "opaque key fields overlap or leave bits unused");
static_assert(tiles_the_key(kTransparentFields), "transparent key fields overlap or leave bits unused");
// The correctness fields must hold every value they are given.
static_assert(kMaxViews <= (kView.mask >> kView.shift) + 1, "kMaxViews does not fit the view field");
static_assert(kPassCount <= (kPass.mask >> kPass.shift) + 1, "PassId does not fit the pass field");
static_assert(static_cast<std::uint64_t>(RenderQueue::Transparent) <= kQueue.mask >> kQueue.shift,
              "RenderQueue does not fit the queue field");
// Both layouts share the correctness fields on top, so view, pass and queue order never depend on
// the layout.
static_assert(kView.shift == kPass.shift + 5 && kPass.shift == kQueue.shift + 2);
static_assert(opaque::kLight.shift + 8 == kQueue.shift &&
              transparent::kDepth.shift + transparent::kDepthBits == kQueue.shift);

inline constexpr unsigned kDepthOctaves = 16;                   // depth / far in [2^-16, 1)
inline constexpr unsigned kDepthOctaveBits = 4;                 // log2(kDepthOctaves)
inline constexpr float kNearestDepthFraction = 1.0f / 65536.0f; // 2^-kDepthOctaves
static_assert(1u << kDepthOctaveBits == kDepthOctaves);

} // namespace key_layout

// A depth quantised to `bits` bits (see the header comment): 0 nearest, 2^bits - 1 at or beyond the
// far plane. far_plane must be positive; bits in [kDepthOctaveBits, 27] (the key uses 12 and 22).
constexpr std::uint32_t quantize_depth(float view_depth, float far_plane, unsigned bits) {
    const float t = view_depth / far_plane;
    if (!(t > key_layout::kNearestDepthFraction)) return 0; // also NaN and negative depths
    const std::uint32_t above_nearest =
        std::bit_cast<std::uint32_t>(t) - std::bit_cast<std::uint32_t>(key_layout::kNearestDepthFraction);
    const std::uint32_t bucket = above_nearest >> (23u - (bits - key_layout::kDepthOctaveBits));
    const std::uint32_t last = (1u << bits) - 1u;
    return bucket < last ? bucket : last;
}

// kNoLight -> 0, light i -> i + 1 up to 255: no-light draws first, then in light order.
constexpr std::uint64_t light_slot(std::uint32_t light) {
    const std::uint64_t slot = static_cast<std::uint64_t>(light) + 1u;
    return light == kNoLight ? 0u : (slot < 255u ? slot : 255u);
}

// What a draw's key is made of. Ids are the full ones; the key keeps the bits its layout has room for.
struct SortKeyFields {
    std::uint32_t view = 0; // FramePlan::views index, below kMaxViews (0: the camera)
    PassId pass = PassId::ForwardBase;
    RenderQueue queue = RenderQueue::Opaque; // decides the layout: Transparent sorts back to front
    std::uint8_t pipeline = 0;               // shader variant; for transparent, base < add
    bool mirrored = false;                   // negative determinant (flipped winding)
    std::uint32_t light = kNoLight;          // the same light as the DrawItem's
    std::uint32_t material = 0;
    std::uint32_t mesh = 0;
    float view_depth = 0.0f; // distance in front of the view along its forward axis
    float far_plane = 1000.0f;
};

// The opaque layout's depth bucket width.
inline constexpr unsigned kOpaqueDepthBits = 12;

// The bits of an opaque-layout key that vary object by object: winding, mesh and depth bucket
// (quantize_depth(view_depth, far_plane, kOpaqueDepthBits)). Every other field comes from the
// view, pass, queue, material, pipeline and light, so a caller building many keys can make those once
// (make_sort_key with mesh 0, not mirrored, depth 0) and OR these in: make_sort_key(f) ==
// make_sort_key(f without mirrored, mesh, depth) | opaque_object_key_bits(f.mirrored, f.mesh, bucket).
constexpr std::uint64_t opaque_object_key_bits(bool mirrored, std::uint32_t mesh, std::uint32_t depth_bucket) {
    namespace o = key_layout::opaque;
    return o::kWinding.encode(mirrored ? 1u : 0u) | o::kMesh.encode(mesh) | o::kDepth.encode(depth_bucket);
}

constexpr std::uint64_t make_sort_key(const SortKeyFields& f) {
    namespace kl = key_layout;
    std::uint64_t key = kl::kView.encode(f.view) | kl::kPass.encode(static_cast<std::uint64_t>(f.pass)) |
                        kl::kQueue.encode(static_cast<std::uint64_t>(f.queue));
    const std::uint64_t light = light_slot(f.light);
    if (sorts_back_to_front(f.queue)) {
        namespace t = kl::transparent;
        constexpr unsigned depth_bits = t::kDepthBits;
        const std::uint32_t inverted =
            ((1u << depth_bits) - 1u) - quantize_depth(f.view_depth, f.far_plane, depth_bits);
        key |= t::kDepth.encode(inverted) | t::kPipeline.encode(f.pipeline) | t::kLight.encode(light) |
               t::kWinding.encode(f.mirrored ? 1u : 0u) | t::kMaterial.encode(f.material) | t::kMesh.encode(f.mesh);
    } else {
        namespace o = kl::opaque;
        key |= o::kLight.encode(light) | o::kPipeline.encode(f.pipeline) | o::kMaterial.encode(f.material) |
               opaque_object_key_bits(f.mirrored, f.mesh, quantize_depth(f.view_depth, f.far_plane, kOpaqueDepthBits));
    }
    return key;
}

constexpr std::uint32_t key_view(std::uint64_t key) {
    return static_cast<std::uint32_t>(key_layout::kView.decode(key));
}
constexpr PassId key_pass(std::uint64_t key) { return static_cast<PassId>(key_layout::kPass.decode(key)); }
constexpr RenderQueue key_queue(std::uint64_t key) { return static_cast<RenderQueue>(key_layout::kQueue.decode(key)); }

// One object in one pass. `index` is its position in the view's RenderableSoa, `light` an index into
// the frame's lights or kNoLight. Kept at 16 bytes: the sort moves every item once per digit pass.
struct DrawItem {
    std::uint64_t key;
    std::uint32_t index;
    std::uint32_t light;
};
static_assert(sizeof(DrawItem) == 16 && std::is_trivially_copyable_v<DrawItem>);

constexpr DrawItem make_draw_item(const SortKeyFields& fields, std::uint32_t index) {
    return {make_sort_key(fields), index, fields.light};
}

// What radix_sort may grow and keeps between calls: reused every frame, it allocates nothing.
struct SortScratch {
    std::vector<DrawItem> items;
    std::vector<std::uint32_t> counts;
    // The key bits that varied in the last sort: the next sort fills its digits' histograms while
    // it reads the keys to check them, and uses them only if this sort's keys vary in the same
    // places (a frame's keys do, frame after frame); otherwise it fills them in a read of its own.
    std::uint64_t last_varying_bits = 0;
};

// Sorts by key, stable (equal keys keep their order): LSD radix whose digits sit only on the bits
// that differ between the keys (up to 13 bits a digit at 4096 items and more, so a frame's keys,
// varying in depth and a few mesh and material bits, usually take two passes; random 64-bit keys
// take five; smaller arrays get narrower digits). One read finds
// those bits and returns at once when the items are already sorted; short arrays get an insertion
// sort instead, which beats filling the histograms. The result ends in `items`, which may trade its
// storage with scratch.items (both keep their capacity). Returns the number of scatter passes it
// ran: 0 when already sorted, 1 for an insertion sort.
unsigned radix_sort(std::vector<DrawItem>& items, SortScratch& scratch);

// The run of `sorted` (sorted by key) that belongs to `pass` of view `view`; empty when it has none.
// (A pass's draws of different views are different runs: the view is the key's top field.)
std::span<const DrawItem> pass_range(std::span<const DrawItem> sorted, std::uint32_t view, PassId pass);

} // namespace engine::render
