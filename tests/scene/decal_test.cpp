#include "engine/scene/decal.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace engine::scene {
namespace {

TEST(Decal, TheDefaultsAreUsableAndPaintEveryFacing) {
    const Decal decal;
    EXPECT_FALSE(decal_problem(decal));
    EXPECT_EQ(decal.color, glm::vec4(1.0f));
    EXPECT_FALSE(decal.albedo_texture.valid());
    EXPECT_FALSE(decal.normal_map.valid());
    EXPECT_FLOAT_EQ(decal.opacity, 1.0f);
    for (const float angle : {0.0f, 45.0f, 90.0f, 135.0f, 180.0f}) {
        EXPECT_FLOAT_EQ(decal_angle_fade(decal, angle), 1.0f) << angle;
    }
}

TEST(Decal, ProblemsNameTheField) {
    const auto problem = [](void (*change)(Decal&)) {
        Decal decal;
        change(decal);
        return decal_problem(decal).value_or("");
    };
    EXPECT_EQ(problem([](Decal& d) { d.opacity = 2.0f; }), "opacity must be within 0..1");
    EXPECT_EQ(problem([](Decal& d) { d.opacity = -0.1f; }), "opacity must be within 0..1");
    EXPECT_EQ(problem([](Decal& d) { d.opacity = std::numeric_limits<float>::quiet_NaN(); }),
              "opacity must be within 0..1");
    for (void (*change)(Decal&) : {+[](Decal& d) {
                                       d.angle_fade = {90.0f, 10.0f};
                                   },
                                   +[](Decal& d) {
                                       d.angle_fade = {-1.0f, 10.0f};
                                   },
                                   +[](Decal& d) {
                                       d.angle_fade = {10.0f, 181.0f};
                                   }}) {
        EXPECT_EQ(problem(change).find("angleFade must be [start, end]"), 0u) << problem(change);
    }
    EXPECT_EQ(problem([](Decal& d) { d.color.g = -0.5f; }).find("color must be"), 0u);
    EXPECT_EQ(problem([](Decal& d) { d.color.a = std::numeric_limits<float>::infinity(); }).find("color must be"), 0u);
    // The edges of the ranges are allowed.
    EXPECT_EQ(problem([](Decal& d) { d.opacity = 0.0f; }), "");
    EXPECT_EQ(problem([](Decal& d) { d.angle_fade = {0.0f, 0.0f}; }), "");
    EXPECT_EQ(problem([](Decal& d) { d.angle_fade = {180.0f, 180.0f}; }), "");
    EXPECT_EQ(problem([](Decal& d) { d.color = glm::vec4(0.0f); }), "");
}

TEST(Decal, AngleFadeRunsFromStartToEnd) {
    Decal decal;
    decal.angle_fade = {30.0f, 60.0f};
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 30.0f), 1.0f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 45.0f), 0.5f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 54.0f), 0.2f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 60.0f), 0.0f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 120.0f), 0.0f);
}

TEST(Decal, AngleFadeWithStartEqualToEndIsACut) {
    Decal decal;
    decal.angle_fade = {90.0f, 90.0f};
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 89.0f), 1.0f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 90.0f), 1.0f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 91.0f), 0.0f);
    decal.angle_fade = {0.0f, 0.0f}; // only surfaces facing +Y exactly
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(decal_angle_fade(decal, 1.0f), 0.0f);
}

} // namespace
} // namespace engine::scene
