// Block compression (engine/assets/texture_compression.hpp), checked by decoding the blocks here
// with the formats' published rules (BC1: two 5:6:5 endpoints and 2-bit indices; BC4, BC5's
// channels: two 8-bit endpoints and 3-bit indices), so the tests know what a GPU samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/assets/panel_textures.hpp"
#include "engine/assets/texture_compression.hpp"
#include "engine/core/error.hpp"

namespace {

using engine::assets::RgbaImage;
using engine::assets::TextureCompression;

std::array<std::uint8_t, 3> expand_565(std::uint16_t c) {
    const int r = c >> 11 & 31, g = c >> 5 & 63, b = c & 31;
    return {std::uint8_t(r << 3 | r >> 2), std::uint8_t(g << 2 | g >> 4), std::uint8_t(b << 3 | b >> 2)};
}

// One BC1 block's 16 texels (RGB), in four-colour mode as BC3 always is, or as the endpoints' order says.
std::array<std::array<std::uint8_t, 3>, 16> decode_bc1(const std::uint8_t* block, bool always_four) {
    const std::uint16_t c0 = std::uint16_t(block[0] | block[1] << 8), c1 = std::uint16_t(block[2] | block[3] << 8);
    const auto e0 = expand_565(c0), e1 = expand_565(c1);
    std::array<std::array<std::uint8_t, 3>, 4> palette{e0, e1, {}, {}};
    for (int ch = 0; ch < 3; ++ch) {
        if (c0 > c1 || always_four) {
            palette[2][ch] = std::uint8_t((2 * e0[ch] + e1[ch]) / 3);
            palette[3][ch] = std::uint8_t((e0[ch] + 2 * e1[ch]) / 3);
        } else {
            palette[2][ch] = std::uint8_t((e0[ch] + e1[ch]) / 2);
            palette[3][ch] = 0;
        }
    }
    const std::uint32_t indices = block[4] | block[5] << 8 | block[6] << 16 | std::uint32_t(block[7]) << 24;
    std::array<std::array<std::uint8_t, 3>, 16> texels{};
    for (int i = 0; i < 16; ++i) texels[i] = palette[indices >> (2 * i) & 3];
    return texels;
}

// One BC4 block (one channel): BC5's red and green, BC3's alpha.
std::array<std::uint8_t, 16> decode_bc4(const std::uint8_t* block) {
    const int e0 = block[0], e1 = block[1];
    std::array<int, 8> palette{e0, e1};
    for (int i = 1; i < 7; ++i) {
        palette[1 + i] = e0 > e1 ? ((7 - i) * e0 + i * e1) / 7
                         : i < 5 ? ((5 - i) * e0 + i * e1) / 5
                                 : (i == 5 ? 0 : 255);
    }
    std::uint64_t bits = 0;
    for (int b = 0; b < 6; ++b) bits |= std::uint64_t(block[2 + b]) << (8 * b);
    std::array<std::uint8_t, 16> texels{};
    for (int i = 0; i < 16; ++i) texels[i] = std::uint8_t(palette[bits >> (3 * i) & 7]);
    return texels;
}

// The whole image back to RGBA8 (BC1: alpha 255; BC5: blue 0, alpha 255, as Vulkan samples them).
RgbaImage decode(const std::vector<std::uint8_t>& blocks, std::uint32_t width, std::uint32_t height,
                 TextureCompression compression) {
    RgbaImage image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    const std::uint32_t blocks_x = (width + 3) / 4;
    const std::size_t bytes = engine::assets::block_bytes(compression);
    for (std::uint32_t by = 0; by < (height + 3) / 4; ++by) {
        for (std::uint32_t bx = 0; bx < blocks_x; ++bx) {
            const std::uint8_t* block = &blocks[(std::size_t(by) * blocks_x + bx) * bytes];
            std::array<std::array<std::uint8_t, 4>, 16> texels{};
            if (compression == TextureCompression::Bc5) {
                const auto red = decode_bc4(block), green = decode_bc4(block + 8);
                for (int i = 0; i < 16; ++i) texels[i] = {red[i], green[i], 0, 255};
            } else {
                const bool bc3 = compression == TextureCompression::Bc3;
                const auto rgb = decode_bc1(bc3 ? block + 8 : block, bc3);
                std::array<std::uint8_t, 16> alpha{};
                alpha.fill(255);
                if (bc3) alpha = decode_bc4(block);
                for (int i = 0; i < 16; ++i) texels[i] = {rgb[i][0], rgb[i][1], rgb[i][2], alpha[i]};
            }
            for (std::uint32_t y = 0; y < 4; ++y) {
                for (std::uint32_t x = 0; x < 4; ++x) {
                    if (bx * 4 + x >= width || by * 4 + y >= height) continue;
                    std::copy_n(texels[y * 4 + x].begin(), 4, &image.pixels[((by * 4 + y) * width + bx * 4 + x) * 4]);
                }
            }
        }
    }
    return image;
}

// A smooth colour field: what block compression keeps well.
RgbaImage gradient(std::uint32_t width, std::uint32_t height, std::uint8_t alpha = 255) {
    RgbaImage image{width, height, {}};
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            image.pixels.insert(image.pixels.end(), {std::uint8_t(x * 255 / std::max(width - 1, 1u)),
                                                     std::uint8_t(y * 255 / std::max(height - 1, 1u)),
                                                     std::uint8_t(128 + (x + y) % 64), alpha});
        }
    }
    return image;
}

int largest_difference(const RgbaImage& a, const RgbaImage& b, int channels) {
    int largest = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (int(i % 4) >= channels) continue;
        largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    }
    return largest;
}

TEST(TextureCompression, SizesAreWholeBlocks) {
    EXPECT_EQ(engine::assets::compressed_bytes(2048, 2048, TextureCompression::Bc1), 2048u * 2048u / 2u);
    EXPECT_EQ(engine::assets::compressed_bytes(2048, 2048, TextureCompression::Bc5), 2048u * 2048u);
    EXPECT_EQ(engine::assets::compressed_bytes(5, 3, TextureCompression::Bc1), 2u * 1u * 8u);
    EXPECT_EQ(engine::assets::compressed_bytes(1, 1, TextureCompression::Bc3), 16u);
    EXPECT_EQ(engine::assets::compressed_bytes(64, 64, TextureCompression::None), 0u);
    EXPECT_EQ(engine::assets::compress_mip(gradient(5, 3), TextureCompression::Bc1).size(), 16u);
}

TEST(TextureCompression, Bc1KeepsASmoothColourMapWithinAFewCodes) {
    const RgbaImage image = gradient(64, 64);
    const auto blocks = engine::assets::compress_mip(image, TextureCompression::Bc1);
    const RgbaImage back = decode(blocks, 64, 64, TextureCompression::Bc1);
    EXPECT_LE(largest_difference(back, image, 3), 12);
}

TEST(TextureCompression, Bc3KeepsAlphaAndBc5KeepsANormalMapsRedAndGreen) {
    const RgbaImage translucent = gradient(64, 64, 100);
    const RgbaImage bc3 =
        decode(engine::assets::compress_mip(translucent, TextureCompression::Bc3), 64, 64, TextureCompression::Bc3);
    EXPECT_LE(largest_difference(bc3, translucent, 3), 12);
    for (std::size_t i = 3; i < bc3.pixels.size(); i += 4) ASSERT_NEAR(bc3.pixels[i], 100, 1);

    // The panels' normal map: flat panels, bevelled seams and rivets. BC5's two channels each
    // have eight levels a block between their own endpoints: within a few codes even at the seams.
    const RgbaImage normal = engine::assets::make_panel_normal_map(128, 4).mips[0];
    const RgbaImage bc5 =
        decode(engine::assets::compress_mip(normal, TextureCompression::Bc5), 128, 128, TextureCompression::Bc5);
    EXPECT_LE(largest_difference(bc5, normal, 2), 10);
}

// A block past the image's edge repeats the edge's texels, so an edge block decodes as the image.
TEST(TextureCompression, BlocksPastAnEdgeRepeatIt) {
    RgbaImage image{5, 3, {}};
    for (std::uint32_t i = 0; i < 15; ++i) {
        const bool right = i % 5 == 4;
        image.pixels.insert(image.pixels.end(),
                            {std::uint8_t(right ? 240 : 16), 64, std::uint8_t(right ? 8 : 200), 255});
    }
    const RgbaImage back =
        decode(engine::assets::compress_mip(image, TextureCompression::Bc1), 5, 3, TextureCompression::Bc1);
    EXPECT_LE(largest_difference(back, image, 3), 4);
}

// Rows of blocks are split between threads on large mips: each block is as compressed alone.
TEST(TextureCompression, ALargeMipCompressesAsItsBlocksDoAlone) {
    const RgbaImage image = gradient(512, 512);
    const auto blocks = engine::assets::compress_mip(image, TextureCompression::Bc1);
    for (const std::uint32_t block : {0u, 127u, 128u * 64u + 5u, 128u * 128u - 1u}) {
        const std::uint32_t bx = block % 128, by = block / 128;
        RgbaImage alone{4, 4, {}};
        for (std::uint32_t y = 0; y < 4; ++y) {
            const std::uint8_t* row = &image.pixels[((by * 4 + y) * 512 + bx * 4) * 4];
            alone.pixels.insert(alone.pixels.end(), row, row + 16);
        }
        const auto expected = engine::assets::compress_mip(alone, TextureCompression::Bc1);
        EXPECT_TRUE(std::equal(expected.begin(), expected.end(), blocks.begin() + block * 8)) << "block " << block;
    }
}

TEST(TextureCompression, TheImporterPicksByAlphaAndByUse) {
    RgbaImage opaque = gradient(8, 8);
    EXPECT_EQ(engine::assets::compression_for(opaque, false), TextureCompression::Bc1);
    EXPECT_EQ(engine::assets::compression_for(opaque, true), TextureCompression::Bc5);
    opaque.pixels[7 * 4 + 3] = 254;
    EXPECT_EQ(engine::assets::compression_for(opaque, false), TextureCompression::Bc3);
}

TEST(TextureCompression, NothingToCompressOrPixelsThatDoNotFitAreErrors) {
    EXPECT_THROW(engine::assets::compress_mip(gradient(4, 4), TextureCompression::None), engine::Error);
    RgbaImage short_of_pixels = gradient(4, 4);
    short_of_pixels.pixels.resize(10);
    EXPECT_THROW(engine::assets::compress_mip(short_of_pixels, TextureCompression::Bc1), engine::Error);
}

} // namespace
