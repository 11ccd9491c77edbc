#pragma once
// Helpers for the glTF loader tests: hand-made files written under build/test-output/gltf/<case>/,
// a tiny GLB writer, and the loader's error message as a string.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "engine/core/error.hpp"
#include "golden_image.hpp"

namespace engine::testing::gltf {

using Json = nlohmann::json;

inline std::string base64(std::span<const std::uint8_t> bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                            b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t bits = b0 << 16 | b1 << 8 | b2;
        out += kAlphabet[bits >> 18];
        out += kAlphabet[(bits >> 12) & 63];
        out += i + 1 < bytes.size() ? kAlphabet[(bits >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kAlphabet[bits & 63] : '=';
    }
    return out;
}

inline std::string data_uri(std::span<const std::uint8_t> bytes) {
    return "data:application/octet-stream;base64," + base64(bytes);
}

// Appends the bytes of `values` to `bytes` (little-endian, as on every machine we build for).
template <class T>
void append(std::vector<std::uint8_t>& bytes, std::initializer_list<T> values) {
    for (const T& value : values) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
}

// The folder of one test case, emptied first so an earlier run leaves nothing behind.
inline std::filesystem::path case_folder(const std::string& name) {
    const std::filesystem::path folder = std::filesystem::path(output_path("gltf")) / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline void write_bytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Writes build/test-output/gltf/<name>/<name>.gltf and returns its path.
inline std::string write_gltf_case(const std::string& name, const Json& document) {
    const std::filesystem::path path = case_folder(name) / (name + ".gltf");
    std::ofstream(path) << document.dump(2);
    return path.string();
}

// A GLB: header, the JSON chunk padded with spaces, and a BIN chunk padded with zeros when `bin` is
// not empty.
inline std::vector<std::uint8_t> glb_bytes(const std::string& json, std::span<const std::uint8_t> bin) {
    std::vector<std::uint8_t> out;
    auto u32 = [&](std::uint32_t v) { append<std::uint32_t>(out, {v}); };
    std::string text = json;
    while (text.size() % 4 != 0) text += ' ';
    std::vector<std::uint8_t> data(bin.begin(), bin.end());
    while (data.size() % 4 != 0) data.push_back(0);
    const std::uint32_t length =
        static_cast<std::uint32_t>(12 + 8 + text.size() + (data.empty() ? 0 : 8 + data.size()));
    u32(0x46546C67);
    u32(2);
    u32(length);
    u32(static_cast<std::uint32_t>(text.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    if (!data.empty()) {
        u32(static_cast<std::uint32_t>(data.size()));
        u32(0x004E4942);
        out.insert(out.end(), data.begin(), data.end());
    }
    return out;
}

// The JSON and BIN chunks of a well-formed GLB (for tests that edit a real file).
inline std::pair<Json, std::vector<std::uint8_t>> read_glb(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto u32 = [&](std::size_t at) {
        return std::uint32_t(bytes[at]) | std::uint32_t(bytes[at + 1]) << 8 | std::uint32_t(bytes[at + 2]) << 16 |
               std::uint32_t(bytes[at + 3]) << 24;
    };
    const std::uint32_t json_length = u32(12);
    Json json = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
    std::vector<std::uint8_t> bin;
    const std::size_t bin_at = 20 + json_length;
    if (bin_at + 8 <= bytes.size()) {
        const std::uint32_t bin_length = u32(bin_at);
        bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(bin_at + 8),
                   bytes.begin() + static_cast<std::ptrdiff_t>(bin_at + 8 + bin_length));
    }
    return {std::move(json), std::move(bin)};
}

// The loader's message for a file it must refuse; "" (and a test failure) when it loads.
inline std::string load_error(const std::string& path, const assets::GltfLimits& limits = {}) {
    try {
        assets::load_gltf(path, limits);
    } catch (const Error& error) {
        return error.what();
    }
    ADD_FAILURE() << path << " loaded, but it should have been refused";
    return "";
}

} // namespace engine::testing::gltf
