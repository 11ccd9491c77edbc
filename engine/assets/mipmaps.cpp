#include "engine/assets/mipmaps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace engine::assets {
namespace {

const std::array<float, 256>& srgb_to_linear_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const float c = float(i) / 255.0f;
            t[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        return t;
    }();
    return table;
}

// Linear light back to sRGB codes through a 4096-entry table (no pow per texel).
std::uint8_t linear_to_srgb(float linear) {
    static const std::array<std::uint8_t, 4096> table = [] {
        std::array<std::uint8_t, 4096> t{};
        for (int i = 0; i < 4096; ++i) {
            const float l = float(i) / 4095.0f;
            const float c = l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
            t[i] = static_cast<std::uint8_t>(std::clamp(c * 255.0f + 0.5f, 0.0f, 255.0f));
        }
        return t;
    }();
    return table[static_cast<std::size_t>(std::clamp(linear, 0.0f, 1.0f) * 4095.0f + 0.5f)];
}

// The source texels a destination texel covers along one axis, with the share of each inside it:
// destination i of n covers [i * size / n, (i + 1) * size / n) of a source `size` texels long.
struct Tap {
    std::uint32_t index;
    float weight;
};
std::vector<std::vector<Tap>> axis_taps(std::uint32_t size, std::uint32_t n) {
    std::vector<std::vector<Tap>> taps(n);
    const double scale = double(size) / double(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double begin = i * scale, end = (i + 1) * scale;
        for (auto s = static_cast<std::uint32_t>(begin); s < size && double(s) < end; ++s) {
            const double covered = std::min(end, double(s + 1)) - std::max(begin, double(s));
            if (covered > 0.0) taps[i].push_back({s, static_cast<float>(covered / scale)});
        }
    }
    return taps;
}

} // namespace

std::vector<RgbaImage> build_mips(RgbaImage base, bool srgb) {
    const auto& to_linear = srgb_to_linear_table();
    std::vector<RgbaImage> mips;
    mips.push_back(std::move(base));
    while (mips.back().width > 1 || mips.back().height > 1) {
        const RgbaImage& src = mips.back();
        RgbaImage dst;
        dst.width = std::max(1u, src.width / 2);
        dst.height = std::max(1u, src.height / 2);
        dst.pixels.resize(std::size_t(dst.width) * dst.height * 4);
        const std::vector<std::vector<Tap>> columns = axis_taps(src.width, dst.width);
        const std::vector<std::vector<Tap>> rows = axis_taps(src.height, dst.height);
        for (std::uint32_t y = 0; y < dst.height; ++y) {
            for (std::uint32_t x = 0; x < dst.width; ++x) {
                float sum[4] = {0.0f, 0.0f, 0.0f, 0.0f};
                for (const Tap& row : rows[y]) {
                    for (const Tap& column : columns[x]) {
                        const std::uint8_t* texel =
                            &src.pixels[(std::size_t(row.index) * src.width + column.index) * 4];
                        const float weight = row.weight * column.weight;
                        for (int c = 0; c < 4; ++c) {
                            sum[c] += weight * (srgb && c < 3 ? to_linear[texel[c]] : float(texel[c]));
                        }
                    }
                }
                std::uint8_t* out = &dst.pixels[(std::size_t(y) * dst.width + x) * 4];
                for (int c = 0; c < 4; ++c) {
                    out[c] = srgb && c < 3 ? linear_to_srgb(sum[c])
                                           : static_cast<std::uint8_t>(std::clamp(sum[c] + 0.5f, 0.0f, 255.0f));
                }
            }
        }
        mips.push_back(std::move(dst));
    }
    return mips;
}

} // namespace engine::assets
