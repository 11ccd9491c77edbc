#include "engine/assets/image_io.hpp"

#include <climits>
#include <cstdio>
#include <filesystem>
#include <system_error>

// The stb implementations live in this one translation unit only (the glTF loader decodes its
// textures through decode_image rather than compiling stb a second time). Only the two formats
// glTF allows are compiled in, which keeps stb's rarely exercised decoders out of reach of files.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb/stb_image.h>

#include "engine/core/error.hpp"

namespace engine::assets {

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

RgbaImage decode_image(std::span<const std::uint8_t> bytes, const std::string& what) {
    if (bytes.empty()) throw Error(what, "the image data is empty");
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw Error(what, "the encoded image is larger than 2 GiB");
    const int size = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    // The header alone says how big the image is: check that before stb allocates for the pixels.
    if (!stbi_info_from_memory(bytes.data(), size, &w, &h, &channels)) {
        throw Error(what, std::string("not a PNG or JPEG image stb can read (") + stbi_failure_reason() + ")");
    }
    const std::uint64_t decoded = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) * 4;
    if (w <= 0 || h <= 0 || static_cast<std::uint32_t>(w) > kMaxImageDimension ||
        static_cast<std::uint32_t>(h) > kMaxImageDimension || decoded > kMaxImageBytes) {
        throw Error(what, "the image is " + std::to_string(w) + "x" + std::to_string(h) + ", more than the " +
                              std::to_string(kMaxImageDimension) + " pixels a side or " +
                              std::to_string(kMaxImageBytes >> 20) + " MiB this loader accepts");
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
