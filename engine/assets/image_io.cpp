#include "engine/assets/image_io.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <system_error>

// The stb implementations live in this one translation unit only (the glTF loader decodes its
// textures through decode_image rather than compiling stb a second time). Only the two formats
// glTF allows are compiled in, which keeps stb's rarely exercised decoders out of reach of files.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
// stb_image leaves its JPEG decoder's Huffman tables uninitialised until a DHT segment defines them,
// and a file may use a table it never defines: stb then decodes from whatever the heap held before
// (a failed internal assert under the fuzzer, after some earlier input; a different image each
// run otherwise). Zeroed allocations make such a file decode the same way every time.
#include <cstdlib>
#define STBI_MALLOC(size) std::calloc(1, size)
#define STBI_REALLOC(pointer, size) std::realloc(pointer, size)
#define STBI_FREE(pointer) std::free(pointer)
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb/stb_image.h>

#include "engine/core/error.hpp"

namespace engine::assets {

namespace {

// Debian 12's stb_image (a 2022 snapshot) writes past its 257-entry Huffman size table when a JPEG's
// DHT segment declares more than 256 codes (later stb versions refuse such a table; our fuzzing
// found it). This walks the file's segments the way stb reads them, from the start and on through
// the entropy-coded data (where a marker is 0xFF followed by anything but 0x00, a restart or a fill
// byte), and names the first such table, before any of stb runs. Not a JPEG: nothing to say.
std::optional<std::string> oversized_jpeg_huffman_table(std::span<const std::uint8_t> bytes) {
    // SOI, after any number of 0xFF fill bytes (stb takes those too).
    std::size_t i = 0;
    while (i < bytes.size() && bytes[i] == 0xFF) ++i;
    if (i == 0 || i >= bytes.size() || bytes[i] != 0xD8) return std::nullopt;
    ++i;
    const auto byte_at = [&](std::size_t at) -> std::size_t {
        return at < bytes.size() ? bytes[at] : 0;
    }; // stb reads 0 past the end
    while (i + 1 < bytes.size()) {
        const std::size_t marker = bytes[i + 1];
        if (bytes[i] != 0xFF || marker == 0xFF) { // entropy-coded data, or a fill byte before a marker
            ++i;
            continue;
        }
        if (marker == 0x00 || marker == 0x01 || marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7)) {
            i += 2; // a stuffed 0xFF, TEM, SOI or a restart: no length follows
            continue;
        }
        if (marker == 0xD9) return std::nullopt; // end of image
        const std::size_t length = byte_at(i + 2) << 8 | byte_at(i + 3);
        if (marker == 0xC4) {
            // DHT: tables of a class/id byte, 16 code counts and that many symbols, read (as stb
            // does) while the segment's length says there is more.
            const std::size_t end = i + 2 + length;
            for (std::size_t table = i + 4; table < end && table < bytes.size();) {
                std::size_t codes = 0;
                for (std::size_t k = 0; k < 16; ++k) codes += byte_at(table + 1 + k);
                if (codes > 256) {
                    return "JPEG Huffman table at byte " + std::to_string(table) + " declares " +
                           std::to_string(codes) + " codes (at most 256)";
                }
                table += 17 + codes;
            }
        }
        i += 2 + std::max<std::size_t>(length, 2);
    }
    return std::nullopt;
}

bool has_png_signature(std::span<const std::uint8_t> bytes) {
    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    return bytes.size() >= 8 && std::equal(kSignature, kSignature + 8, bytes.begin());
}

// stb_image grows its buffer for a PNG's IDAT chunk to the length the chunk declares before it
// reads a byte of it, so a 60-byte file could make it ask for 2 GiB. Every chunk must fit in the
// bytes there are; the first that does not is named. Not a PNG: nothing to say.
std::optional<std::string> png_chunk_past_the_end(std::span<const std::uint8_t> bytes) {
    if (!has_png_signature(bytes)) return std::nullopt;
    std::size_t at = 8;
    while (at + 8 <= bytes.size()) {
        const std::uint64_t length = std::uint64_t{bytes[at]} << 24 | std::uint64_t{bytes[at + 1]} << 16 |
                                     std::uint64_t{bytes[at + 2]} << 8 | bytes[at + 3];
        const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
        const std::uint64_t left = bytes.size() - at - 8;
        if (length + 4 > left) { // the data and its CRC
            return "PNG chunk '" + type + "' at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                   " bytes, the file has " + std::to_string(left < 4 ? 0 : left - 4) + " left";
        }
        if (type == "IEND") break;
        at += 12 + static_cast<std::size_t>(length);
    }
    return std::nullopt;
}

} // namespace

void write_png(const std::string& path, const RgbaImage& image) {
    const std::size_t expected = static_cast<std::size_t>(image.width) * image.height * 4;
    if (image.width == 0 || image.height == 0 || image.pixels.size() != expected) {
        throw Error("png: refusing to write " + path + ": image is " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " with " + std::to_string(image.pixels.size()) + " bytes");
    }
    const std::string temporary = path + ".tmp";
    const int ok = stbi_write_png(temporary.c_str(), static_cast<int>(image.width), static_cast<int>(image.height), 4,
                                  image.pixels.data(), static_cast<int>(image.width * 4));
    if (!ok) {
        std::remove(temporary.c_str());
        throw Error("png: cannot write " + path + " (is the folder there and writable?)");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::remove(temporary.c_str());
        throw Error("png: cannot move the finished image to " + path + ": " + error.message());
    }
}

RgbaImage read_png(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) throw Error("png: cannot read " + path + ": " + stbi_failure_reason());
    RgbaImage image;
    image.width = static_cast<std::uint32_t>(w);
    image.height = static_cast<std::uint32_t>(h);
    image.pixels.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    stbi_image_free(data);
    return image;
}

RgbaImage decode_image(std::span<const std::uint8_t> bytes, const std::string& what, std::uint64_t max_bytes) {
    if (bytes.empty()) throw Error(what, "the image data is empty");
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw Error(what, "the encoded image is larger than 2 GiB");
    for (const auto check : {oversized_jpeg_huffman_table, png_chunk_past_the_end}) {
        if (const std::optional<std::string> problem = check(bytes)) throw Error(what, "corrupt image: " + *problem);
    }
    const int size = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    // The header alone says how big the image is: check that before stb allocates for the pixels.
    if (!stbi_info_from_memory(bytes.data(), size, &w, &h, &channels)) {
        throw Error(what, std::string("not a PNG or JPEG image stb can read (") + stbi_failure_reason() + ")");
    }
    const std::uint64_t decoded = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) * 4;
    if (w <= 0 || h <= 0 || static_cast<std::uint32_t>(w) > kMaxImageDimension ||
        static_cast<std::uint32_t>(h) > kMaxImageDimension || decoded > max_bytes) {
        throw Error(what, "the image is " + std::to_string(w) + "x" + std::to_string(h) + ", more than the " +
                              std::to_string(kMaxImageDimension) + " pixels a side or " +
                              std::to_string(max_bytes >> 20) + " MiB this loader accepts");
    }
    const bool jpeg = !has_png_signature(bytes); // stb reads these two formats only
    if (jpeg && decoded / 4 > bytes.size() * kMaxJpegPixelsPerByte) {
        throw Error(what, "the JPEG claims " + std::to_string(w) + "x" + std::to_string(h) + " pixels from " +
                              std::to_string(bytes.size()) + " bytes: it is truncated or corrupt");
    }
    stbi_uc* data = stbi_load_from_memory(bytes.data(), size, &w, &h, &channels, 4);
    if (!data) throw Error(what, std::string("cannot decode the image: ") + stbi_failure_reason());
    RgbaImage image;
    image.width = static_cast<std::uint32_t>(w);
    image.height = static_cast<std::uint32_t>(h);
    image.pixels.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    stbi_image_free(data);
    return image;
}

} // namespace engine::assets
