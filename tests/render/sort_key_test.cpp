#include "engine/render/sort_key.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace engine::render {
namespace {

namespace kl = key_layout;

SortKeyFields opaque_fields() {
    SortKeyFields f;
    f.pass = PassId::GBuffer;
    f.queue = RenderQueue::Opaque;
    f.far_plane = 100.0f;
    f.view_depth = 10.0f;
    return f;
}

SortKeyFields transparent_fields() {
    SortKeyFields f = opaque_fields();
    f.pass = PassId::Transparent;
    f.queue = RenderQueue::Transparent;
    return f;
}

// The largest value every optimisation field can be asked to hold, so truncation is exercised.
SortKeyFields saturated(SortKeyFields f) {
    f.pipeline = 0xFF;
    f.mirrored = true;
    f.light = 1'000'000;
    f.material = 0xFFFFFFFFu;
    f.mesh = 0xFFFFFFFFu;
    f.view_depth = 1e30f;
    return f;
}

TEST(SortKey, FieldMasksTileTheKeyWithoutOverlap) {
    for (const auto& fields :
         {std::span<const KeyField>(kl::kOpaqueFields), std::span<const KeyField>(kl::kTransparentFields)}) {
        std::uint64_t covered = 0;
        int bits = 0;
        for (const KeyField& f : fields) {
            EXPECT_EQ(covered & f.mask, 0u);
            covered |= f.mask;
            bits += std::popcount(f.mask);
            EXPECT_EQ(f.mask >> f.shift << f.shift, f.mask) << "mask below its shift";
            EXPECT_EQ(std::countr_zero(f.mask), static_cast<int>(f.shift));
        }
        EXPECT_EQ(covered, ~0ull);
        EXPECT_EQ(bits, 64);
    }
    // The common top: view 5 bits, pass 5, queue 2.
    EXPECT_EQ(kl::kView.shift, 59u);
    EXPECT_EQ(std::popcount(kl::kView.mask), 5);
    EXPECT_EQ(kl::kPass.shift, 54u);
    EXPECT_EQ(std::popcount(kl::kPass.mask), 5);
    EXPECT_EQ(kl::kQueue.shift, 52u);
    EXPECT_EQ(std::popcount(kl::kQueue.mask), 2);
    // Opaque: light 8, pipeline 4, winding 1, material 13, mesh 14, depth 12.
    EXPECT_EQ(std::popcount(kl::opaque::kMaterial.mask), 13);
    EXPECT_EQ(std::popcount(kl::opaque::kMesh.mask), 14);
    EXPECT_EQ(std::popcount(kl::opaque::kDepth.mask), 12);
    // Transparent: inverted depth 22, pipeline 4, light 8, winding 1, material 9, mesh 8.
    EXPECT_EQ(std::popcount(kl::transparent::kDepth.mask), 22);
    EXPECT_EQ(std::popcount(kl::transparent::kMaterial.mask), 9);
    EXPECT_EQ(std::popcount(kl::transparent::kMesh.mask), 8);
}

TEST(SortKey, FieldsDecodeWhatWasEncoded) {
    SortKeyFields f = opaque_fields();
    f.pass = PassId::ForwardAdd;
    f.queue = RenderQueue::Cutout;
    f.pipeline = 5;
    f.mirrored = true;
    f.light = 6;
    f.material = 1234;
    f.mesh = 4321;
    f.view = 17;
    const std::uint64_t key = make_sort_key(f);
    EXPECT_EQ(key_view(key), 17u);
    EXPECT_EQ(key_pass(key), PassId::ForwardAdd);
    EXPECT_EQ(key_queue(key), RenderQueue::Cutout);
    EXPECT_EQ(kl::opaque::kPipeline.decode(key), 5u);
    EXPECT_EQ(kl::opaque::kWinding.decode(key), 1u);
    EXPECT_EQ(kl::opaque::kLight.decode(key), 7u); // index + 1
    EXPECT_EQ(kl::opaque::kMaterial.decode(key), 1234u);
    EXPECT_EQ(kl::opaque::kMesh.decode(key), 4321u);
    EXPECT_EQ(kl::opaque::kDepth.decode(key), quantize_depth(10.0f, 100.0f, 12));
}

TEST(SortKey, TruncatedFieldsNeverSpillIntoTheCorrectnessFields) {
    for (SortKeyFields f : {opaque_fields(), transparent_fields()}) {
        for (const std::uint32_t view : {0u, 1u, 31u}) {
            f.view = view;
            const std::uint64_t key = make_sort_key(saturated(f));
            EXPECT_EQ(key_view(key), view);
            EXPECT_EQ(key_pass(key), f.pass);
            EXPECT_EQ(key_queue(key), f.queue);
        }
    }
    // Material and mesh ids beyond their bits keep their low bits and leave the neighbours alone.
    SortKeyFields f = opaque_fields();
    f.material = 0x12345;
    f.mesh = 0x10002;
    const std::uint64_t key = make_sort_key(f);
    EXPECT_EQ(kl::opaque::kMaterial.decode(key), 0x0345u);
    EXPECT_EQ(kl::opaque::kMesh.decode(key), 0x0002u);
    EXPECT_EQ(kl::opaque::kWinding.decode(key), 0u);
}

TEST(SortKey, PassOrderDominatesEverything) {
    for (std::size_t p = 0; p + 1 < kPassCount; ++p) {
        SortKeyFields low = saturated(transparent_fields());
        low.pass = static_cast<PassId>(p);
        SortKeyFields high = opaque_fields();
        high.pass = static_cast<PassId>(p + 1);
        high.view_depth = 0.0f;
        high.material = high.mesh = 0;
        EXPECT_LT(make_sort_key(low), make_sort_key(high)) << "pass " << p;
    }
}

// The view is the top field: every draw of view v sorts before every draw of view v + 1, whatever
// the pass, queue and the rest.
TEST(SortKey, ViewOrderDominatesEverything) {
    for (std::uint32_t v = 0; v + 1 < kMaxViews; ++v) {
        SortKeyFields low = saturated(transparent_fields());
        low.pass = PassId::Post; // the last pass
        low.view = v;
        SortKeyFields high = opaque_fields();
        high.pass = PassId::Shadows; // the first pass
        high.view = v + 1;
        high.view_depth = 0.0f;
        high.material = high.mesh = 0;
        EXPECT_LT(make_sort_key(low), make_sort_key(high)) << "view " << v;
    }
}

TEST(SortKey, QueuesOrderOpaqueCutoutTransparent) {
    SortKeyFields opaque = saturated(opaque_fields());
    SortKeyFields cutout = opaque_fields();
    cutout.queue = RenderQueue::Cutout;
    SortKeyFields cutout_max = saturated(cutout);
    SortKeyFields transparent = opaque_fields();
    transparent.queue = RenderQueue::Transparent;
    transparent.view_depth = 1e30f; // farthest: the smallest transparent key
    EXPECT_LT(make_sort_key(opaque), make_sort_key(cutout));
    EXPECT_LT(make_sort_key(cutout_max), make_sort_key(transparent));
    EXPECT_EQ(queue_for(scene::RenderingMode::Opaque), RenderQueue::Opaque);
    EXPECT_EQ(queue_for(scene::RenderingMode::Cutout), RenderQueue::Cutout);
    EXPECT_EQ(queue_for(scene::RenderingMode::Fade), RenderQueue::Transparent);
    EXPECT_EQ(queue_for(scene::RenderingMode::Transparent), RenderQueue::Transparent);
}

TEST(SortKey, OpaqueGroupsByStateThenFrontToBack) {
    SortKeyFields near = opaque_fields();
    near.view_depth = 1.0f;
    SortKeyFields far = near;
    far.view_depth = 90.0f;
    EXPECT_LT(make_sort_key(near), make_sort_key(far));

    // State above depth: a far object of material 1 before a near one of material 2.
    SortKeyFields far_material1 = far;
    far_material1.material = 1;
    SortKeyFields near_material2 = near;
    near_material2.material = 2;
    EXPECT_LT(make_sort_key(far_material1), make_sort_key(near_material2));

    // Mesh groups inside a material, mirrored objects after the others, pipelines above materials.
    SortKeyFields far_mesh1 = far;
    far_mesh1.mesh = 1;
    SortKeyFields near_mesh2 = near;
    near_mesh2.mesh = 2;
    EXPECT_LT(make_sort_key(far_mesh1), make_sort_key(near_mesh2));
    SortKeyFields mirrored = near;
    mirrored.mirrored = true;
    SortKeyFields other_material = far;
    other_material.material = 9;
    EXPECT_LT(make_sort_key(other_material), make_sort_key(mirrored));
    SortKeyFields pipeline1 = near;
    pipeline1.pipeline = 1;
    SortKeyFields pipeline0 = saturated(opaque_fields());
    pipeline0.pipeline = 0;
    pipeline0.light = near.light;
    EXPECT_LT(make_sort_key(pipeline0), make_sort_key(pipeline1));
}

TEST(SortKey, TransparentSortsBackToFrontAcrossMaterials) {
    SortKeyFields far = transparent_fields();
    far.view_depth = 80.0f;
    far.material = 7;
    SortKeyFields near = transparent_fields();
    near.view_depth = 5.0f;
    near.material = 1;
    EXPECT_LT(make_sort_key(far), make_sort_key(near));
    // A spread of depths comes out strictly back to front.
    std::uint64_t previous = 0;
    for (float depth = 99.0f; depth > 0.01f; depth *= 0.9f) {
        SortKeyFields f = transparent_fields();
        f.view_depth = depth;
        const std::uint64_t key = make_sort_key(f);
        EXPECT_GT(key, previous) << depth;
        previous = key;
    }
}

TEST(SortKey, TransparentBaseDrawPrecedesItsAddDrawsAtEqualDepth) {
    SortKeyFields base = transparent_fields();
    base.pipeline = 0;
    base.light = 3; // the main light
    SortKeyFields add = base;
    add.pipeline = 1;
    add.light = 0;
    EXPECT_LT(make_sort_key(base), make_sort_key(add));
}

TEST(SortKey, LightSlotsPutNoLightFirstAndSaturate) {
    EXPECT_EQ(light_slot(kNoLight), 0u);
    EXPECT_EQ(light_slot(0), 1u);
    EXPECT_EQ(light_slot(253), 254u);
    EXPECT_EQ(light_slot(254), 255u);
    EXPECT_EQ(light_slot(100'000), 255u);
    SortKeyFields a = opaque_fields();
    a.pass = PassId::ForwardAdd;
    a.light = 0;
    a.material = 50;
    SortKeyFields b = opaque_fields();
    b.pass = PassId::ForwardAdd;
    b.light = 1;
    b.material = 2;
    EXPECT_LT(make_sort_key(a), make_sort_key(b)) << "forward add draws go light by light";
}

// The planner makes a material's part of its G-buffer keys once a frame and ORs in each object's
// winding, mesh and depth: that must be make_sort_key's key, bit for bit.
TEST(SortKey, OpaqueObjectBitsCompleteTheMaterialsKey) {
    std::mt19937 rng(17);
    for (int i = 0; i < 10'000; ++i) {
        SortKeyFields f;
        f.pass = static_cast<PassId>(rng() % kPassCount);
        f.queue = rng() % 2 == 0 ? RenderQueue::Opaque : RenderQueue::Cutout;
        f.pipeline = static_cast<std::uint8_t>(rng() % 3);
        f.light = rng() % 3 == 0 ? kNoLight : static_cast<std::uint32_t>(rng() % 300);
        f.material = static_cast<std::uint32_t>(rng() % 70'000); // past the field too: truncated alike
        f.mesh = static_cast<std::uint32_t>(rng() % 70'000);
        f.mirrored = rng() % 2 == 0;
        f.view = static_cast<std::uint32_t>(rng() % kMaxViews);
        f.view_depth = static_cast<float>(rng() % 200'000) * 0.01f - 100.0f;
        f.far_plane = 1.0f + static_cast<float>(rng() % 1000);
        SortKeyFields material_part = f;
        material_part.mirrored = false;
        material_part.mesh = 0;
        material_part.view_depth = 0.0f;
        ASSERT_EQ(
            make_sort_key(material_part) |
                opaque_object_key_bits(f.mirrored, f.mesh, quantize_depth(f.view_depth, f.far_plane, kOpaqueDepthBits)),
            make_sort_key(f))
            << i;
    }
}

TEST(SortKey, DepthQuantisationIsMonotonicLogarithmicAndClamped) {
    constexpr float far = 1000.0f;
    EXPECT_EQ(quantize_depth(0.0f, far, 12), 0u);
    EXPECT_EQ(quantize_depth(-5.0f, far, 12), 0u);
    EXPECT_EQ(quantize_depth(std::numeric_limits<float>::quiet_NaN(), far, 12), 0u);
    EXPECT_EQ(quantize_depth(far / 65536.0f, far, 12), 0u);
    EXPECT_EQ(quantize_depth(far, far, 12), 4095u);
    EXPECT_EQ(quantize_depth(far * 10.0f, far, 12), 4095u);
    EXPECT_EQ(quantize_depth(std::numeric_limits<float>::infinity(), far, 12), 4095u);
    EXPECT_EQ(quantize_depth(far, far, 24), (1u << 24) - 1u);
    EXPECT_EQ(quantize_depth(far, far, kl::transparent::kDepthBits), (1u << 22) - 1u);

    std::uint32_t previous = 0;
    for (float d = 0.0f; d < 2.0f * far; d += 0.37f) {
        const std::uint32_t q = quantize_depth(d, far, 12);
        EXPECT_GE(q, previous) << d;
        previous = q;
    }
    // Logarithmic: one octave of depth spans the same number of buckets near and far...
    const auto octave = [&](float d) { return quantize_depth(2.0f * d, far, 12) - quantize_depth(d, far, 12); };
    EXPECT_EQ(octave(1.0f), 256u);
    EXPECT_EQ(octave(400.0f), 256u);
    // ...so near the camera a 1% step still changes the bucket, where a linear 12-bit one would not.
    EXPECT_LT(quantize_depth(1.0f, far, 12), quantize_depth(1.01f, far, 12));
    static_assert(quantize_depth(500.0f, 1000.0f, 12) == 15u * 256u, "half the far plane: top octave");
    // The transparent layout's 22 bits: 2^18 steps an octave, strictly monotonic over 0.01% steps.
    EXPECT_EQ(quantize_depth(2.0f, far, 22) - quantize_depth(1.0f, far, 22), 1u << 18);
    for (float d = 0.1f; d < far; d *= 1.0001f) {
        ASSERT_LT(quantize_depth(d, far, 22), quantize_depth(d * 1.0001f, far, 22)) << d;
    }
}

TEST(SortKey, DrawItemsCarryKeyIndexAndLight) {
    SortKeyFields f = opaque_fields();
    f.light = 4;
    const DrawItem item = make_draw_item(f, 17);
    EXPECT_EQ(item.key, make_sort_key(f));
    EXPECT_EQ(item.index, 17u);
    EXPECT_EQ(item.light, 4u);
    static_assert(sizeof(DrawItem) == 16);
}

TEST(SortKey, PassRangeFindsEachPassInASortedArray) {
    std::vector<DrawItem> items;
    const PassId passes[] = {PassId::Shadows, PassId::GBuffer, PassId::GBuffer, PassId::Transparent};
    for (std::uint32_t i = 0; i < 4; ++i) {
        SortKeyFields f = opaque_fields();
        f.pass = passes[i];
        items.push_back(make_draw_item(f, i));
    }
    const auto gbuffer = pass_range(items, 0, PassId::GBuffer);
    ASSERT_EQ(gbuffer.size(), 2u);
    EXPECT_EQ(gbuffer[0].index, 1u);
    EXPECT_EQ(pass_range(items, 0, PassId::Shadows).size(), 1u);
    EXPECT_EQ(pass_range(items, 0, PassId::Transparent).front().index, 3u);
    EXPECT_TRUE(pass_range(items, 0, PassId::Lights).empty());
    EXPECT_TRUE(pass_range(items, 1, PassId::GBuffer).empty());
    EXPECT_TRUE(pass_range({}, 0, PassId::Lights).empty());
}

// A pass's range depends on the view: the same pass of different views are separate runs, in
// view order, and a view's passes stay in pass order inside its run.
TEST(SortKey, PassRangeIsPerView) {
    std::vector<DrawItem> items;
    std::uint32_t index = 0;
    const auto add = [&](std::uint32_t view, PassId pass, RenderQueue queue) {
        SortKeyFields f = opaque_fields();
        f.view = view;
        f.pass = pass;
        f.queue = queue;
        items.push_back(make_draw_item(f, index++));
    };
    add(3, PassId::Shadows, RenderQueue::Cutout);          // 0
    add(0, PassId::Transparent, RenderQueue::Transparent); // 1
    add(1, PassId::Shadows, RenderQueue::Opaque);          // 2
    add(0, PassId::GBuffer, RenderQueue::Opaque);          // 3
    add(3, PassId::Shadows, RenderQueue::Opaque);          // 4
    add(1, PassId::Shadows, RenderQueue::Opaque);          // 5
    add(0, PassId::Shadows, RenderQueue::Opaque);          // 6
    SortScratch scratch;
    radix_sort(items, scratch);
    for (std::size_t i = 1; i < items.size(); ++i) EXPECT_LE(key_view(items[i - 1].key), key_view(items[i].key));
    const auto indices = [](std::span<const DrawItem> range) {
        std::vector<std::uint32_t> out;
        for (const DrawItem& item : range) out.push_back(item.index);
        return out;
    };
    EXPECT_EQ(indices(pass_range(items, 0, PassId::Shadows)), (std::vector<std::uint32_t>{6}));
    EXPECT_EQ(indices(pass_range(items, 0, PassId::GBuffer)), (std::vector<std::uint32_t>{3}));
    EXPECT_EQ(indices(pass_range(items, 0, PassId::Transparent)), (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(indices(pass_range(items, 1, PassId::Shadows)), (std::vector<std::uint32_t>{2, 5}));
    EXPECT_TRUE(pass_range(items, 2, PassId::Shadows).empty());
    EXPECT_EQ(indices(pass_range(items, 3, PassId::Shadows)), (std::vector<std::uint32_t>{4, 0})) << "opaque first";
    EXPECT_TRUE(pass_range(items, 3, PassId::GBuffer).empty());
    EXPECT_TRUE(pass_range(items, 31, PassId::Shadows).empty());
}

// ---- radix sort ----

std::vector<DrawItem> random_items(std::size_t n, std::uint64_t key_mask, std::uint32_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<DrawItem> items(n);
    for (std::size_t i = 0; i < n; ++i) {
        items[i] = {rng() & key_mask, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(rng())};
    }
    return items;
}

std::vector<DrawItem> stable_sorted(std::vector<DrawItem> items) {
    std::stable_sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) { return a.key < b.key; });
    return items;
}

void expect_same_items(const std::vector<DrawItem>& actual, const std::vector<DrawItem>& expected) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
        ASSERT_EQ(actual[i].key, expected[i].key) << "at " << i;
        ASSERT_EQ(actual[i].index, expected[i].index) << "at " << i;
        ASSERT_EQ(actual[i].light, expected[i].light) << "at " << i;
    }
}

TEST(RadixSort, MatchesStableSortOnRandomKeys) {
    for (const std::size_t n : {0u, 1u, 2u, 3u, 47u, 48u, 49u, 1000u, 100'000u}) {
        SCOPED_TRACE(n);
        std::vector<DrawItem> items = random_items(n, ~0ull, static_cast<std::uint32_t>(n) + 1);
        const std::vector<DrawItem> expected = stable_sorted(items);
        SortScratch scratch;
        radix_sort(items, scratch);
        expect_same_items(items, expected);
    }
}

TEST(RadixSort, IsStableWithManyDuplicateKeys) {
    // 16 distinct keys spread over every digit, so each pass must keep the order of equal keys.
    const std::uint64_t mask = (1ull << 63) | (1ull << 50) | (1ull << 30) | (1ull << 5);
    for (const std::size_t n : {2u, 40u, 1000u, 100'000u}) {
        SCOPED_TRACE(n);
        std::vector<DrawItem> items = random_items(n, mask, 7);
        const std::vector<DrawItem> expected = stable_sorted(items);
        SortScratch scratch;
        radix_sort(items, scratch);
        expect_same_items(items, expected);
        for (std::size_t i = 1; i < items.size(); ++i) {
            if (items[i].key == items[i - 1].key) {
                ASSERT_LT(items[i - 1].index, items[i].index);
            }
        }
    }
}

TEST(RadixSort, ReturnsAtOnceWhenAlreadySorted) {
    std::vector<DrawItem> items = stable_sorted(random_items(1000, ~0ull, 3));
    const std::vector<DrawItem> before = items;
    const DrawItem* storage = items.data();
    SortScratch scratch;
    EXPECT_EQ(radix_sort(items, scratch), 0u);
    EXPECT_EQ(items.data(), storage);
    EXPECT_EQ(scratch.items.capacity(), 0u) << "no scratch needed for sorted input";
    expect_same_items(items, before);

    std::vector<DrawItem> equal_keys = random_items(1000, 0, 4);
    EXPECT_EQ(radix_sort(equal_keys, scratch), 0u);
    EXPECT_EQ(equal_keys[999].index, 999u);
}

TEST(RadixSort, SkipsDigitsThatAllItemsShare) {
    SortScratch scratch;
    // Keys differing only in the lowest digit: one pass.
    std::vector<DrawItem> low = random_items(1000, 0x7FFull, 5);
    for (DrawItem& item : low) item.key |= 0xABCull << 40; // the same high bits everywhere
    const auto low_expected = stable_sorted(low);
    EXPECT_EQ(radix_sort(low, scratch), 1u);
    expect_same_items(low, low_expected);
    // Only the pass bits (the top digit) and the depth (the lowest): two passes.
    std::vector<DrawItem> two = random_items(1000, kl::kPass.mask | 0x3FFull, 6);
    const auto two_expected = stable_sorted(two);
    EXPECT_EQ(radix_sort(two, scratch), 2u);
    expect_same_items(two, two_expected);
    // Random 64-bit keys over 1000 items: 11-bit digits (about twice the items in buckets), six.
    std::vector<DrawItem> all = random_items(1000, ~0ull, 7);
    const auto all_expected = stable_sorted(all);
    EXPECT_EQ(radix_sort(all, scratch), 6u);
    expect_same_items(all, all_expected);
    // 10'000 items get 13-bit digits: random keys take five, and a 12-bit depth with a mesh bit
    // right above it and a few material bits far above take two (fixed digits would need three).
    std::vector<DrawItem> many = random_items(10'000, ~0ull, 9);
    const auto many_expected = stable_sorted(many);
    EXPECT_EQ(radix_sort(many, scratch), 5u);
    expect_same_items(many, many_expected);
    std::vector<DrawItem> frame = random_items(10'000, 0x1FFFull | (0x7ull << 28), 8);
    const auto frame_expected = stable_sorted(frame);
    EXPECT_EQ(radix_sort(frame, scratch), 2u);
    expect_same_items(frame, frame_expected);
}

// The histograms are filled during the check for the digits of the last sort's varying bits and
// used only when this sort's digits are the same: right and wrong guesses sort alike.
TEST(RadixSort, HistogramsGuessedFromTheLastSortGiveTheSameOrder) {
    SortScratch scratch;
    const std::uint64_t frame_bits = 0x1FFFull | (0x7ull << 28);
    const std::uint64_t masks[] = {frame_bits, frame_bits, frame_bits,   0x7FFull,    frame_bits,
                                   ~0ull,      frame_bits, 0x3ull << 40, 0x3ull << 40};
    std::uint32_t seed = 40;
    for (const std::uint64_t mask : masks) {
        SCOPED_TRACE(testing::Message() << std::hex << mask);
        std::vector<DrawItem> items = random_items(20'000, mask, seed++);
        const auto expected = stable_sorted(items);
        radix_sort(items, scratch);
        expect_same_items(items, expected);
        EXPECT_EQ(scratch.last_varying_bits, mask) << "random keys vary in every bit of their mask";
    }
}

TEST(RadixSort, SortsReversedInputAndReusesBuffers) {
    std::vector<DrawItem> items = stable_sorted(random_items(10'000, ~0ull, 8));
    std::reverse(items.begin(), items.end());
    const auto expected = stable_sorted(items);
    SortScratch scratch;
    scratch.items.resize(25'000); // larger than needed: may shrink in size, keeps capacity
    radix_sort(items, scratch);
    expect_same_items(items, expected);

    // Frame after frame with the same two vectors: no allocation once both have grown.
    const std::size_t capacity = std::max(items.capacity(), scratch.items.capacity());
    for (std::uint32_t frame = 0; frame < 5; ++frame) {
        items = random_items(10'000, ~0ull, 100 + frame);
        items.reserve(capacity);
        const DrawItem* a = items.data();
        const DrawItem* b = scratch.items.data();
        radix_sort(items, scratch);
        EXPECT_TRUE(items.data() == a || items.data() == b);
        EXPECT_TRUE(std::is_sorted(items.begin(), items.end(),
                                   [](const DrawItem& x, const DrawItem& y) { return x.key < y.key; }));
    }
}

TEST(RadixSort, SortsRealKeysIntoPassOrder) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> depth(0.0f, 120.0f);
    std::vector<DrawItem> items;
    for (std::uint32_t i = 0; i < 5000; ++i) {
        SortKeyFields f;
        f.pass = static_cast<PassId>(rng() % kPassCount);
        f.queue = static_cast<RenderQueue>(rng() % 3);
        f.material = rng() % 40;
        f.mesh = rng() % 7;
        f.view_depth = depth(rng);
        f.far_plane = 100.0f;
        items.push_back(make_draw_item(f, i));
    }
    const auto expected = stable_sorted(items);
    SortScratch scratch;
    radix_sort(items, scratch);
    expect_same_items(items, expected);
    std::size_t total = 0;
    for (std::size_t p = 0; p < kPassCount; ++p) total += pass_range(items, 0, static_cast<PassId>(p)).size();
    EXPECT_EQ(total, items.size());
}

} // namespace
} // namespace engine::render
