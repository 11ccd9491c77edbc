// PNG round trip, and failures that name the file and leave nothing half-written behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/assets/image_io.hpp"
#include "engine/core/error.hpp"
#include "expect_error.hpp"
#include "golden_image.hpp"

namespace engine::assets {
namespace {

RgbaImage gradient(std::uint32_t w, std::uint32_t h) {
    RgbaImage image{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<std::uint8_t>(i * 7);
    return image;
}

TEST(ImageIo, PngRoundTripIsExact) {
    const std::string path = engine::testing::output_path("round_trip.png");
    const RgbaImage image = gradient(5, 3);
    write_png(path, image);
    const RgbaImage back = read_png(path);
    EXPECT_EQ(back.width, 5u);
    EXPECT_EQ(back.height, 3u);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST(ImageIo, WritingIntoAMissingFolderFailsWithoutLeavingAFile) {
    const std::string path = engine::testing::output_path("no-such-folder/out.png");
    engine::testing::expect_error_containing([&] { write_png(path, gradient(2, 2)); }, path);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(ImageIo, AnImageWhoseSizeDoesNotMatchItsPixelsIsRefused) {
    RgbaImage image = gradient(4, 4);
    image.pixels.resize(10);
    EXPECT_THROW(write_png(engine::testing::output_path("bad.png"), image), Error);
}

TEST(ImageIo, ReadingAMissingFileNamesIt) {
    engine::testing::expect_error_containing([&] { read_png("/nonexistent/golden.png"); }, "/nonexistent/golden.png");
}

TEST(GoldenComparison, ToleranceCountsPixelsOffByMoreThanTheChannelLimit) {
    const RgbaImage a = gradient(10, 10);
    RgbaImage b = a;
    b.pixels[0] = static_cast<std::uint8_t>(b.pixels[0] + 10); // one pixel off by 10
    b.pixels[5] = static_cast<std::uint8_t>(b.pixels[5] + 2);  // another within the limit
    RgbaImage diff;
    EXPECT_TRUE(
        engine::testing::compare_images(a, b, {.max_channel_difference = 3, .max_fraction_off = 0.01}, &diff).passed);
    EXPECT_FALSE(
        engine::testing::compare_images(a, b, {.max_channel_difference = 3, .max_fraction_off = 0.0}, &diff).passed);
    EXPECT_EQ(diff.pixels[0], 80); // |difference| * 8
    EXPECT_FALSE(engine::testing::compare_images(a, gradient(10, 9), {}, nullptr).passed);
}

} // namespace
} // namespace engine::assets
