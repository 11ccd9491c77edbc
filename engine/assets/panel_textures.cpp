#include "engine/assets/panel_textures.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "engine/assets/mipmaps.hpp"

namespace engine::assets {
namespace {

// A panel pattern's height at (u, v) in 0..1 (repeating): flat panels with bevelled seams and a
// rivet near each corner. Its gradient, by finite differences, makes the normal map.
float panel_height(float u, float v, float panels) {
    const float x = u * panels - std::floor(u * panels);
    const float y = v * panels - std::floor(v * panels);
    const float seam = std::min(std::min(x, 1.0f - x), std::min(y, 1.0f - y)); // 0 on a seam
    float height = std::min(seam / 0.06f, 1.0f);
    for (const float cx : {0.15f, 0.85f}) {
        for (const float cy : {0.15f, 0.85f}) {
            const float d = std::hypot(x - cx, y - cy) / 0.05f;
            if (d < 1.0f) height += 0.6f * std::sqrt(1.0f - d * d);
        }
    }
    return height;
}

// Fine grain: a hash of the texel, 0..1 (deterministic, no state).
float grain(std::uint32_t x, std::uint32_t y) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return float(h & 0xFFFFu) / 65535.0f;
}

std::uint8_t unorm8(float value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

float linear_to_srgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

TextureAsset finish(std::string name, RgbaImage image, bool srgb) {
    TextureAsset texture;
    texture.name = std::move(name);
    texture.srgb = srgb;
    texture.mips = engine::assets::build_mips(std::move(image), srgb);
    return texture;
}

} // namespace

TextureAsset make_panel_colour_map(std::uint32_t size, glm::vec3 base, std::uint32_t panels) {
    RgbaImage image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4)};
    const float step = 1.0f / float(size);
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            const float height = panel_height((float(x) + 0.5f) * step, (float(y) + 0.5f) * step, float(panels));
            const float shade = (0.55f + 0.35f * std::min(height, 1.0f)) * (0.9f + 0.2f * grain(x, y));
            std::uint8_t* texel = &image.pixels[(std::size_t(y) * size + x) * 4];
            for (int c = 0; c < 3; ++c) texel[c] = unorm8(linear_to_srgb(base[c] * shade));
            texel[3] = 255;
        }
    }
    return finish("stand-in colour map " + std::to_string(size), std::move(image), true);
}

TextureAsset make_panel_normal_map(std::uint32_t size, std::uint32_t panels) {
    RgbaImage image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4)};
    const float step = 1.0f / float(size);
    // A bevel rises by 1 over 0.06 of a panel: scaled so its slope is about 45 degrees.
    const float slope = 0.03f * float(size) / float(panels);
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) * step, v = (float(y) + 0.5f) * step;
            const float dx = panel_height(u + step, v, float(panels)) - panel_height(u - step, v, float(panels));
            const float dy = panel_height(u, v + step, float(panels)) - panel_height(u, v - step, float(panels));
            const glm::vec3 n = glm::normalize(glm::vec3(-dx * slope, -dy * slope, 1.0f));
            std::uint8_t* texel = &image.pixels[(std::size_t(y) * size + x) * 4];
            texel[0] = unorm8(n.x * 0.5f + 0.5f);
            texel[1] = unorm8(n.y * 0.5f + 0.5f);
            texel[2] = unorm8(n.z * 0.5f + 0.5f);
            texel[3] = 255;
        }
    }
    return finish("stand-in normal map " + std::to_string(size), std::move(image), false);
}

} // namespace engine::assets
