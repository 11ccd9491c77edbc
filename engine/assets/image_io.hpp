#pragma once
// 8-bit RGBA images: PNG on disk (screenshots, goldens, their diff images) and PNG/JPEG decoding from
// memory for scene textures, all through stb.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace engine::assets {

// Tightly packed 8-bit RGBA, top row first. Screenshots hold sRGB-encoded values.
struct RgbaImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels;
};

// What decode_image accepts: a texture beyond these is refused before any pixel is decoded, so a
// small file cannot claim an image that would take gigabytes to hold.
inline constexpr std::uint32_t kMaxImageDimension = 16384;
inline constexpr std::uint64_t kMaxImageBytes = 256ull << 20; // decoded RGBA8
// A JPEG decodes to at most this many pixels per byte of file: a real one needs a few bits per 8x8
// block even for a flat colour (about 80 pixels a byte), and stb pads missing data with zeros, so a
// few hundred bytes claiming 15624x4096 (or 11581x206, progressive) would otherwise cost seconds.
inline constexpr std::uint64_t kMaxJpegPixelsPerByte = 1024;
// Writes atomically (a temporary file renamed into place), so a failed write never leaves a
// half-written file. Throws engine::Error naming the path and the problem.
void write_png(const std::string& path, const RgbaImage& image);

// Throws engine::Error naming the path when it can't be read or decoded.
RgbaImage read_png(const std::string& path);

// Decodes a PNG or JPEG held in memory to RGBA8. `what` names the image in errors (e.g.
// "Duck.gltf: image 0"); throws engine::Error when the data is not a PNG/JPEG stb can decode, is
// corrupt in a way stb does not check (see image_io.cpp), or when its header claims more than
// kMaxImageDimension per side, `max_bytes` in all, or a JPEG more than kMaxJpegPixelsPerByte.
RgbaImage decode_image(std::span<const std::uint8_t> bytes, const std::string& what,
                       std::uint64_t max_bytes = kMaxImageBytes);

} // namespace engine::assets
