#pragma once
// 8-bit RGBA images on disk (PNG via stb): screenshots, goldens and their diff images.
#include <cstdint>
#include <string>
#include <vector>

namespace engine::assets {

// Tightly packed 8-bit RGBA, top row first. Screenshots hold sRGB-encoded values.
struct RgbaImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels;
};

// Writes atomically (a temporary file renamed into place), so a failed write never leaves a
// half-written file. Throws engine::Error naming the path and the problem.
void write_png(const std::string& path, const RgbaImage& image);

// Throws engine::Error naming the path when it can't be read or decoded.
RgbaImage read_png(const std::string& path);

} // namespace engine::assets
