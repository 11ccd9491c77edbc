// build_mips on sizes whose answer is known: odd sizes keep every texel's share (the old 2x2 box
// dropped the last row and column), every level keeps the base's mean, and colour is averaged in
// linear light.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/assets/mipmaps.hpp"

namespace engine::assets {
namespace {

RgbaImage grey_row(std::initializer_list<std::uint8_t> values) {
    RgbaImage image;
    image.width = static_cast<std::uint32_t>(values.size());
    image.height = 1;
    for (const std::uint8_t v : values) image.pixels.insert(image.pixels.end(), {v, v, v, 255});
    return image;
}

double mean_red(const RgbaImage& image) {
    double sum = 0.0;
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) sum += image.pixels[p];
    return sum / (double(image.width) * image.height);
}

TEST(Mipmaps, AThreeTexelRowAveragesAllThreeTexels) {
    const std::vector<RgbaImage> mips = build_mips(grey_row({0, 255, 0}), false);
    ASSERT_EQ(mips.size(), 2u);
    ASSERT_EQ(mips[1].width, 1u);
    EXPECT_EQ(mips[1].pixels[0], 85u) << "255 / 3: the third texel counts too";
    EXPECT_EQ(mips[1].pixels[3], 255u);
}

TEST(Mipmaps, AFiveTexelRowSharesItsMiddleTexelBetweenTheTwoHalves) {
    const std::vector<RgbaImage> mips = build_mips(grey_row({0, 0, 250, 100, 100}), false);
    ASSERT_EQ(mips[1].width, 2u);
    EXPECT_EQ(mips[1].pixels[0], 50u);  // (0 + 0 + 0.5 * 250) / 2.5
    EXPECT_EQ(mips[1].pixels[4], 130u); // (0.5 * 250 + 100 + 100) / 2.5
}

TEST(Mipmaps, EveryLevelOfAnOddSizedImageKeepsTheMean) {
    RgbaImage image;
    image.width = 7;
    image.height = 5;
    for (std::uint32_t i = 0; i < image.width * image.height; ++i) {
        const auto v = static_cast<std::uint8_t>((i * 37) % 256);
        image.pixels.insert(image.pixels.end(), {v, v, v, 255});
    }
    const double base = mean_red(image);
    const std::vector<RgbaImage> mips = build_mips(image, false);
    ASSERT_EQ(mips.size(), 3u); // 7x5, 3x2, 1x1
    EXPECT_EQ(mips[1].width, 3u);
    EXPECT_EQ(mips[1].height, 2u);
    for (const RgbaImage& level : mips) EXPECT_NEAR(mean_red(level), base, 1.0) << level.width << "x" << level.height;
}

TEST(Mipmaps, ColourIsAveragedInLinearLight) {
    // Black and white sRGB average to linear 0.5, which is sRGB code 188, not 128.
    const std::vector<RgbaImage> colour = build_mips(grey_row({0, 255}), true);
    EXPECT_NEAR(colour[1].pixels[0], 188, 1);
    EXPECT_EQ(colour[1].pixels[3], 255u) << "alpha is averaged as stored";
    const std::vector<RgbaImage> data = build_mips(grey_row({0, 255}), false);
    EXPECT_EQ(data[1].pixels[0], 128u);
}

} // namespace
} // namespace engine::assets
