// Reflection probes without a device: deferred draw order and falloff, per-object probe selection.
#include <gtest/gtest.h>

#include "engine/render/probe_capture.hpp"
#include "engine/render/reflection_probes.hpp"

namespace engine::render {
namespace {

void add_probe(ProbeSoa& probes, glm::vec3 centre, glm::vec3 size, int importance = 1, float blend = 1.0f) {
    probes.box.push_back(scene::Bounds{centre - size * 0.5f, centre + size * 0.5f});
    probes.importance.push_back(importance);
    probes.blend_distance.push_back(blend);
    probes.box_projection.push_back(0);
}

// The tutorial's Reflections scene: a probe inside the structure, a small one outside that does not
// overlap it, and one in between that overlaps both to smooth the transition.
constexpr std::uint32_t kInside = 0;  // x in [-5, 5], volume 400
constexpr std::uint32_t kOutside = 1; // x in [9, 15], volume 144
constexpr std::uint32_t kMiddle = 2;  // x in [4, 10], volume 72
ProbeSoa reflections_scene() {
    ProbeSoa probes;
    add_probe(probes, {0, 2, 0}, {10, 4, 10});
    add_probe(probes, {12, 2, 0}, {6, 4, 6});
    add_probe(probes, {7, 2, 0}, {6, 3, 4});
    return probes;
}

const std::vector<std::uint32_t> kAllThree = {0, 1, 2};

TEST(ReflectionProbe, DeferredOrderDrawsLargerVolumesFirst) {
    const ProbeSoa probes = reflections_scene();
    std::vector<std::uint32_t> order = {7, 7}; // replaced, not appended to
    order_probes_for_deferred(probes, std::vector<std::uint32_t>{2, 0, 1}, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{kInside, kOutside, kMiddle}));
}

TEST(ReflectionProbe, ImportanceOverridesSize) {
    ProbeSoa probes = reflections_scene();
    probes.importance[kInside] = 2; // the largest now wins everywhere it reaches: drawn last
    std::vector<std::uint32_t> order;
    order_probes_for_deferred(probes, kAllThree, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{kOutside, kMiddle, kInside}));

    probes.importance[kOutside] = -1; // lower importance goes before everything, whatever its size
    order_probes_for_deferred(probes, kAllThree, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{kOutside, kMiddle, kInside}));
}

TEST(ReflectionProbe, DeferredOrderTiesByIndexAndKeepsOnlyTheVisible) {
    ProbeSoa probes;
    for (int i = 0; i < 4; ++i) add_probe(probes, {static_cast<float>(i) * 20.0f, 0, 0}, {4, 4, 4});
    std::vector<std::uint32_t> order;
    order_probes_for_deferred(probes, std::vector<std::uint32_t>{3, 1, 2}, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 2, 3}));
}

TEST(ReflectionProbe, GrownBoxAddsTheBlendDistanceOnEverySide) {
    ProbeSoa probes;
    add_probe(probes, {1, 2, 3}, {2, 4, 6}, 1, 1.5f);
    add_probe(probes, {0, 0, 0}, {2, 2, 2}, 1, 0.0f);
    add_probe(probes, {0, 0, 0}, {2, 2, 2}, 1, -3.0f);
    const scene::Bounds grown = grown_box(probes, 0);
    EXPECT_EQ(grown.min, glm::vec3(-1.5f, -1.5f, -1.5f));
    EXPECT_EQ(grown.max, glm::vec3(3.5f, 5.5f, 7.5f));
    EXPECT_EQ(grown_box(probes, 1).min, probes.box[1].min);
    EXPECT_EQ(grown_box(probes, 1).max, probes.box[1].max);
    EXPECT_EQ(grown_box(probes, 2).min, probes.box[2].min); // a negative blend distance does not shrink it
}

TEST(ReflectionProbe, DeferredWeightFallsOffOverTheBlendDistance) {
    const scene::Bounds box{glm::vec3(-1), glm::vec3(1)};
    EXPECT_FLOAT_EQ(deferred_probe_weight(box, 2.0f, {0, 0, 0}), 1.0f);    // inside
    EXPECT_FLOAT_EQ(deferred_probe_weight(box, 2.0f, {1, 0.5f, 0}), 1.0f); // on a face
    EXPECT_FLOAT_EQ(deferred_probe_weight(box, 2.0f, {2, 0, 0}), 0.5f);    // halfway through the band
    EXPECT_FLOAT_EQ(deferred_probe_weight(box, 2.0f, {0, -1.5f, 0}), 0.75f);
    EXPECT_FLOAT_EQ(deferred_probe_weight(box, 2.0f, {3, 0, 0}), 0.0f);          // the grown box's face
    EXPECT_FLOAT_EQ(deferred_probe_weight(box, 2.0f, {5, 0, 0}), 0.0f);          // beyond
    EXPECT_NEAR(deferred_probe_weight(box, 2.0f, {1.6f, 1.8f, 0}), 0.5f, 1e-6f); // off an edge: Euclidean distance 1
}

TEST(ReflectionProbe, DeferredWeightWithoutBlendDistanceIsAHardEdge) {
    const scene::Bounds box{glm::vec3(-1), glm::vec3(1)};
    EXPECT_EQ(deferred_probe_weight(box, 0.0f, {0, 0, 0}), 1.0f);
    EXPECT_EQ(deferred_probe_weight(box, 0.0f, {1, 1, 1}), 1.0f);
    EXPECT_EQ(deferred_probe_weight(box, 0.0f, {1.001f, 0, 0}), 0.0f);
}

TEST(ReflectionProbe, ObjectWithNoCandidateFallsBackToTheSkybox) {
    const ObjectProbes selected = select_object_probes(reflections_scene(), {{30, 0, 30}, {31, 1, 31}});
    EXPECT_EQ(selected.count, 0u);
    EXPECT_EQ(selected.probe[0], kNoProbe);
    EXPECT_EQ(selected.probe[1], kNoProbe);
    EXPECT_EQ(selected.weight[0], 0.0f);
    EXPECT_EQ(select_object_probes(reflections_scene(), scene::Bounds::empty()).count, 0u);
}

TEST(ReflectionProbe, ObjectWithOneCandidate) {
    const ObjectProbes selected = select_object_probes(reflections_scene(), {{-1, 1, -1}, {1, 2, 1}});
    EXPECT_EQ(selected.count, 1u);
    EXPECT_EQ(selected.probe[0], kInside);
    EXPECT_EQ(selected.weight[0], 1.0f);
    EXPECT_EQ(selected.probe[1], kNoProbe);
    EXPECT_EQ(selected.weight[1], 0.0f);
}

TEST(ReflectionProbe, TouchingBoxIsNoCandidate) {
    // x in [5, 6]: touches the inside probe's face, lies in the middle probe.
    const ObjectProbes selected = select_object_probes(reflections_scene(), {{5, 1, -0.5f}, {6, 2, 0.5f}});
    EXPECT_EQ(selected.count, 1u);
    EXPECT_EQ(selected.probe[0], kMiddle);
}

// x in [2.5, 4.5]: 2 units inside the inside probe, 0.5 inside the middle one.
const scene::Bounds kStraddling{{2.5f, 1, -0.5f}, {4.5f, 2, 0.5f}};

TEST(ReflectionProbe, TwoCandidatesOfEqualImportanceBlendByIntersectionVolume) {
    const ObjectProbes selected = select_object_probes(reflections_scene(), kStraddling);
    EXPECT_EQ(selected.count, 2u);
    EXPECT_EQ(selected.probe[0], kInside);
    EXPECT_EQ(selected.probe[1], kMiddle);
    EXPECT_FLOAT_EQ(selected.weight[0], 0.8f);
    EXPECT_FLOAT_EQ(selected.weight[1], 0.2f);
}

TEST(ReflectionProbe, TwoCandidatesOfDifferentImportance) {
    ProbeSoa probes = reflections_scene();
    probes.importance[kMiddle] = 2; // the smaller share wins outright
    const ObjectProbes selected = select_object_probes(probes, kStraddling);
    EXPECT_EQ(selected.count, 1u);
    EXPECT_EQ(selected.probe[0], kMiddle);
    EXPECT_EQ(selected.weight[0], 1.0f);
    EXPECT_EQ(selected.probe[1], kNoProbe);
}

TEST(ReflectionProbe, FlatObjectBlendsByArea) {
    const scene::Bounds floor{{2.5f, 1, -0.5f}, {4.5f, 1, 0.5f}}; // zero height
    const ObjectProbes selected = select_object_probes(reflections_scene(), floor);
    EXPECT_EQ(selected.count, 2u);
    EXPECT_EQ(selected.probe[0], kInside);
    EXPECT_FLOAT_EQ(selected.weight[0], 0.8f);
}

// x in [4.5, 10]: 0.5 in the inside probe, 5.5 in the middle one, 1 in the outside one.
const scene::Bounds kAcrossAll{{4.5f, 1, -0.5f}, {10, 2, 0.5f}};

TEST(ReflectionProbe, ThreeCandidatesKeepTheTwoThatHoldMost) {
    const ObjectProbes selected = select_object_probes(reflections_scene(), kAcrossAll);
    EXPECT_EQ(selected.count, 2u);
    EXPECT_EQ(selected.probe[0], kMiddle);
    EXPECT_EQ(selected.probe[1], kOutside);
    EXPECT_FLOAT_EQ(selected.weight[0], 5.5f / 6.5f);
    EXPECT_FLOAT_EQ(selected.weight[0] + selected.weight[1], 1.0f);
}

TEST(ReflectionProbe, ThreeCandidatesWithTheMostImportantAlone) {
    ProbeSoa probes = reflections_scene();
    probes.importance[kInside] = 3;
    ObjectProbes selected = select_object_probes(probes, kAcrossAll);
    EXPECT_EQ(selected.count, 1u);
    EXPECT_EQ(selected.probe[0], kInside);
    EXPECT_EQ(selected.weight[0], 1.0f);

    // Two share the top importance: they blend, the third is left out even though it holds more.
    probes.importance[kOutside] = 3;
    selected = select_object_probes(probes, kAcrossAll);
    EXPECT_EQ(selected.count, 2u);
    EXPECT_EQ(selected.probe[0], kOutside);
    EXPECT_EQ(selected.probe[1], kInside);
    EXPECT_FLOAT_EQ(selected.weight[0], 1.0f / 1.5f);
}

TEST(ReflectionProbe, EqualCandidatesTieByIndex) {
    ProbeSoa probes;
    add_probe(probes, {0, 0, 0}, {4, 4, 4});
    add_probe(probes, {0, 0, 0}, {4, 4, 4});
    add_probe(probes, {0, 0, 0}, {4, 4, 4});
    const ObjectProbes selected = select_object_probes(probes, {glm::vec3(-1), glm::vec3(1)});
    EXPECT_EQ(selected.count, 2u);
    EXPECT_EQ(selected.probe[0], 0u);
    EXPECT_EQ(selected.probe[1], 1u);
    EXPECT_FLOAT_EQ(selected.weight[0], 0.5f);
}

TEST(ReflectionProbe, BatchSelectionMatchesOneByOne) {
    const ProbeSoa probes = reflections_scene();
    const std::vector<scene::Bounds> bounds = {
        kStraddling, {{30, 0, 30}, {31, 1, 31}}, kAcrossAll, {{-1, 1, -1}, {1, 2, 1}}};
    const std::vector<std::uint32_t> objects = {3, 0, 2, 1, 0};
    std::vector<ObjectProbes> selected(9); // replaced
    select_object_probes(probes, bounds, objects, selected);
    ASSERT_EQ(selected.size(), objects.size());
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const ObjectProbes one = select_object_probes(probes, bounds[objects[i]]);
        EXPECT_EQ(selected[i].count, one.count) << i;
        for (int k = 0; k < 2; ++k) {
            EXPECT_EQ(selected[i].probe[k], one.probe[k]) << i;
            EXPECT_EQ(selected[i].weight[k], one.weight[k]) << i;
        }
    }
}

} // namespace
} // namespace engine::render

// ---------------------------------------------------------------------------------------------
// Capture scheduling (probe_capture.hpp): baked once, realtime by Unity's time slicing.

namespace {

engine::render::ProbeSoa probes_of(engine::scene::ProbeType type, engine::scene::ProbeRefresh refresh,
                                   engine::scene::ProbeTimeSlicing slicing, std::size_t count = 1) {
    engine::render::ProbeSoa probes;
    for (std::size_t i = 0; i < count; ++i) {
        probes.box.push_back({glm::vec3(-1.0f), glm::vec3(1.0f)});
        probes.importance.push_back(1);
        probes.blend_distance.push_back(1.0f);
        probes.box_projection.push_back(0);
        probes.position.push_back(glm::vec3(0.0f));
        probes.resolution.push_back(128);
        probes.clip_planes.push_back({0.3f, 100.0f});
        probes.type.push_back(type);
        probes.refresh.push_back(refresh);
        probes.time_slicing.push_back(slicing);
    }
    return probes;
}

} // namespace

TEST(ProbeScheduler, BakedProbesAreCapturedWholeOnceAndAgainOnDemand) {
    using namespace engine::scene;
    const engine::render::ProbeSoa probes =
        probes_of(ProbeType::Baked, ProbeRefresh::OnAwake, ProbeTimeSlicing::IndividualFaces, 2);
    engine::render::ProbeScheduler scheduler;
    std::vector<engine::render::ProbeUpdate> updates;
    scheduler.schedule(probes, updates);
    ASSERT_EQ(updates.size(), 2u);
    for (const auto& u : updates) {
        EXPECT_EQ(u.faces, engine::render::kAllCubeFaces);
        EXPECT_TRUE(u.prefilter);
    }
    scheduler.schedule(probes, updates);
    EXPECT_TRUE(updates.empty());
    scheduler.request_capture(1);
    scheduler.schedule(probes, updates);
    ASSERT_EQ(updates.size(), 1u);
    EXPECT_EQ(updates[0].probe, 1u);
    EXPECT_EQ(updates[0].faces, engine::render::kAllCubeFaces);
    EXPECT_TRUE(scheduler.captured(1));
}

TEST(ProbeScheduler, IndividualFacesCaptureOneFaceAFramePrefilteringWithTheSixth) {
    using namespace engine::scene;
    const engine::render::ProbeSoa probes =
        probes_of(ProbeType::Realtime, ProbeRefresh::EveryFrame, ProbeTimeSlicing::IndividualFaces);
    engine::render::ProbeScheduler scheduler;
    std::vector<engine::render::ProbeUpdate> updates;
    for (int frame = 0; frame < 12; ++frame) {
        scheduler.schedule(probes, updates);
        ASSERT_EQ(updates.size(), 1u);
        EXPECT_EQ(updates[0].faces, 1u << (frame % 6)) << "frame " << frame;
        EXPECT_EQ(updates[0].prefilter, frame % 6 == 5) << "frame " << frame;
        EXPECT_EQ(scheduler.captured(0), frame >= 5);
    }
}

TEST(ProbeScheduler, AllFacesAtOnceAlternatesFacesAndPrefilterAndNoSlicingDoesBoth) {
    using namespace engine::scene;
    engine::render::ProbeScheduler scheduler;
    std::vector<engine::render::ProbeUpdate> updates;
    const auto at_once = probes_of(ProbeType::Realtime, ProbeRefresh::EveryFrame, ProbeTimeSlicing::AllFacesAtOnce);
    for (int frame = 0; frame < 4; ++frame) {
        scheduler.schedule(at_once, updates);
        ASSERT_EQ(updates.size(), 1u);
        EXPECT_EQ(updates[0].faces, frame % 2 == 0 ? engine::render::kAllCubeFaces : 0u);
        EXPECT_EQ(updates[0].prefilter, frame % 2 == 1);
    }
    scheduler.reset();
    const auto none = probes_of(ProbeType::Realtime, ProbeRefresh::EveryFrame, ProbeTimeSlicing::NoTimeSlicing);
    for (int frame = 0; frame < 3; ++frame) {
        scheduler.schedule(none, updates);
        ASSERT_EQ(updates.size(), 1u);
        EXPECT_EQ(updates[0].faces, engine::render::kAllCubeFaces);
        EXPECT_TRUE(updates[0].prefilter);
    }
}

TEST(ProbeCapture, CubeFaceViewsLookWhereTheirTexelsPoint) {
    // The centre texel of each face is its axis; the face's camera looks along it.
    for (std::uint32_t face = 0; face < engine::render::kCubeFaces; ++face) {
        const glm::vec3 centre = engine::render::cube_texel_direction(face, 0.5f, 0.5f);
        const engine::render::ViewInfo view = engine::render::cube_face_view(glm::vec3(1, 2, 3), face, 0.1f, 10.0f);
        EXPECT_NEAR(glm::dot(glm::normalize(centre), view.forward), 1.0f, 1e-5f) << face;
    }
    EXPECT_NEAR(engine::render::probe_mip_for_roughness(1.0f), 6.0f, 1e-5f);
    for (float mip : {0.0f, 1.0f, 3.5f, 6.0f}) {
        EXPECT_NEAR(engine::render::probe_mip_for_roughness(engine::render::roughness_for_probe_mip(mip)), mip, 1e-4f);
    }
    EXPECT_EQ(engine::render::probe_mip_levels(128), 7u);
    EXPECT_EQ(engine::render::probe_mip_levels(16), 5u);
}
