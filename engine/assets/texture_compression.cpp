#include "engine/assets/texture_compression.hpp"

#include <algorithm>
#include <array>
#include <cstring> // stb_dxt uses memcpy without including it
#include <string>
#include <thread>

#include "engine/core/error.hpp"

#define STB_DXT_IMPLEMENTATION
#include <stb/stb_dxt.h>

namespace engine::assets {
namespace {

// The 4x4 texels of block (bx, by), clamped to the image: a block past an edge repeats it.
std::array<std::uint8_t, 64> block_texels(const RgbaImage& mip, std::uint32_t bx, std::uint32_t by) {
    std::array<std::uint8_t, 64> texels{};
    for (std::uint32_t y = 0; y < 4; ++y) {
        const std::uint32_t row = std::min(by * 4 + y, mip.height - 1);
        for (std::uint32_t x = 0; x < 4; ++x) {
            const std::uint32_t column = std::min(bx * 4 + x, mip.width - 1);
            const std::uint8_t* texel = &mip.pixels[(std::size_t(row) * mip.width + column) * 4];
            std::copy(texel, texel + 4, &texels[(y * 4 + x) * 4]);
        }
    }
    return texels;
}

void compress_block(const std::array<std::uint8_t, 64>& texels, TextureCompression compression, std::uint8_t* out) {
    switch (compression) {
        case TextureCompression::Bc1:
            stb_compress_dxt_block(out, texels.data(), 0, STB_DXT_NORMAL);
            return;
        case TextureCompression::Bc3:
            stb_compress_dxt_block(out, texels.data(), 1, STB_DXT_NORMAL);
            return;
        case TextureCompression::Bc5: {
            std::array<std::uint8_t, 32> red_green{};
            for (std::size_t i = 0; i < 16; ++i) {
                red_green[i * 2] = texels[i * 4];
                red_green[i * 2 + 1] = texels[i * 4 + 1];
            }
            stb_compress_bc5_block(out, red_green.data());
            return;
        }
        case TextureCompression::None:
            break;
    }
}

} // namespace

std::size_t block_bytes(TextureCompression compression) {
    switch (compression) {
        case TextureCompression::Bc1:
            return 8;
        case TextureCompression::Bc3:
        case TextureCompression::Bc5:
            return 16;
        case TextureCompression::None:
            break;
    }
    return 0;
}

std::size_t compressed_bytes(std::uint32_t width, std::uint32_t height, TextureCompression compression) {
    return std::size_t((width + 3) / 4) * ((height + 3) / 4) * block_bytes(compression);
}

std::vector<std::uint8_t> compress_mip(const RgbaImage& mip, TextureCompression compression) {
    if (compression == TextureCompression::None)
        throw Error("texture compression", "compress_mip asked for no compression");
    if (mip.width == 0 || mip.height == 0 || mip.pixels.size() != std::size_t(mip.width) * mip.height * 4) {
        throw Error("texture compression", "a " + std::to_string(mip.width) + "x" + std::to_string(mip.height) +
                                               " mip holds " + std::to_string(mip.pixels.size()) + " bytes");
    }
    const std::uint32_t blocks_x = (mip.width + 3) / 4, blocks_y = (mip.height + 3) / 4;
    const std::size_t bytes = block_bytes(compression);
    std::vector<std::uint8_t> out(compressed_bytes(mip.width, mip.height, compression));
    // Rows of blocks split between the cores: a 2048x2048 map is 262,144 blocks.
    const auto compress_rows = [&](std::uint32_t first, std::uint32_t end) {
        for (std::uint32_t by = first; by < end; ++by) {
            for (std::uint32_t bx = 0; bx < blocks_x; ++bx) {
                compress_block(block_texels(mip, bx, by), compression, &out[(std::size_t(by) * blocks_x + bx) * bytes]);
            }
        }
    };
    const std::uint32_t workers =
        blocks_y < 64 ? 1u : std::clamp(std::thread::hardware_concurrency(), 1u, std::min(blocks_y, 8u));
    std::vector<std::thread> threads;
    for (std::uint32_t w = 1; w < workers; ++w) {
        threads.emplace_back(compress_rows, blocks_y * w / workers, blocks_y * (w + 1) / workers);
    }
    compress_rows(0, blocks_y / workers);
    for (std::thread& thread : threads) thread.join();
    return out;
}

TextureCompression compression_for(const RgbaImage& image, bool normal_map) {
    if (normal_map) return TextureCompression::Bc5;
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) {
        if (image.pixels[i] != 255) return TextureCompression::Bc3;
    }
    return TextureCompression::Bc1;
}

} // namespace engine::assets
