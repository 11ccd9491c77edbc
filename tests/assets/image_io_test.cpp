// PNG round trip, and failures that name the file and leave nothing half-written behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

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

// Found by fuzz_image_decode: stb would write past its Huffman table. The whole fuzz input is
// replayed by fuzz_regression_tests; this is the smallest file with the same fault.
TEST(ImageIo, AJpegHuffmanTableOfMoreThan256CodesIsRefusedBeforeStbReadsIt) {
    std::vector<std::uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xC4};
    const std::size_t length = 2 + 17 + 300;
    jpeg.push_back(static_cast<std::uint8_t>(length >> 8));
    jpeg.push_back(static_cast<std::uint8_t>(length & 0xFF));
    jpeg.push_back(0x00);                                         // class 0, table 0
    for (int i = 0; i < 16; ++i) jpeg.push_back(i < 15 ? 20 : 0); // 15 x 20 = 300 codes
    jpeg.resize(jpeg.size() + 300, 0x01);
    jpeg.insert(jpeg.end(), {0xFF, 0xD9});
    engine::testing::expect_error_containing([&] { decode_image(jpeg, "bad.jpg"); }, "declares 300 codes");
}

// Also found by fuzzing: stb would allocate what an IDAT chunk's length claims before reading it.
TEST(ImageIo, APngChunkLongerThanTheFileIsRefusedBeforeStbAllocatesForIt) {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    png.insert(png.end(), {0x7F, 0xFF, 0xFF, 0xF0, 'I', 'D', 'A', 'T', 1, 2, 3, 4});
    engine::testing::expect_error_containing([&] { decode_image(png, "big.png"); },
                                             "PNG chunk 'IDAT' at byte 8 claims 2147483632 bytes");
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// And: a 675-byte JPEG claiming 15624x4096 took seconds for stb to fill with zeros.
TEST(ImageIo, AJpegClaimingFarMorePixelsThanItsBytesCanHoldIsRefused) {
    const std::vector<std::uint8_t> bytes = read_file_bytes(
        engine::testing::source_path("tests/data/fuzz/image_decode/stb-jpeg-15624x4096-from-675-bytes.jpg"));
    engine::testing::expect_error_containing([&] { decode_image(bytes, "tiny.jpg"); },
                                             "15624x4096 pixels from 675 bytes");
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
