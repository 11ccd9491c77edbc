#include "engine/render/sky_ambient.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace engine::render {
namespace {

constexpr float kPi = 3.14159265358979f;

// The real orthonormal SH basis to band 2, in AmbientSh's order.
std::array<float, kAmbientShCoefficients> sh_basis(const glm::vec3& n) {
    return {0.282095f,
            0.488603f * n.y,
            0.488603f * n.z,
            0.488603f * n.x,
            1.092548f * n.x * n.y,
            1.092548f * n.y * n.z,
            0.315392f * (3.0f * n.z * n.z - 1.0f),
            1.092548f * n.x * n.z,
            0.546274f * (n.x * n.x - n.y * n.y)};
}

// The cosine lobe's convolution over pi, by band (Ramamoorthi and Hanrahan's A_l / pi).
constexpr std::array<float, kAmbientShCoefficients> kCosineOverPi = {
    1.0f, 2.0f / 3.0f, 2.0f / 3.0f, 2.0f / 3.0f, 0.25f, 0.25f, 0.25f, 0.25f, 0.25f};

} // namespace

glm::vec3 sky_radiance(const glm::vec3& direction, const glm::vec3& zenith, const glm::vec3& horizon,
                       const glm::vec3& ground) {
    const float up = direction.y;
    if (up >= 0.0f) return glm::mix(horizon, zenith, std::sqrt(std::clamp(up, 0.0f, 1.0f)));
    return glm::mix(horizon, ground, std::clamp(-up * 8.0f, 0.0f, 1.0f));
}

AmbientSh uniform_ambient_sh(const glm::vec3& colour) {
    AmbientSh sh;
    sh.coefficients[0] = colour / 0.282095f;
    return sh;
}

AmbientSh sky_ambient_sh(const glm::vec3& zenith, const glm::vec3& horizon, const glm::vec3& ground, float intensity) {
    // Midpoint quadrature over latitude and longitude, each cell weighted by its solid angle. The
    // sky changes fastest near the horizon (the ground's blend over 1/8 of the way down), which
    // 128 latitude rows resolve to well under 1%.
    constexpr int kRows = 128, kColumns = 64;
    AmbientSh sh;
    for (int row = 0; row < kRows; ++row) {
        const float theta = (float(row) + 0.5f) / kRows * kPi; // from +Y
        const float solid_angle = std::sin(theta) * (kPi / kRows) * (2.0f * kPi / kColumns);
        for (int column = 0; column < kColumns; ++column) {
            const float phi = (float(column) + 0.5f) / kColumns * 2.0f * kPi;
            const glm::vec3 direction(std::sin(theta) * std::cos(phi), std::cos(theta),
                                      std::sin(theta) * std::sin(phi));
            const glm::vec3 radiance = sky_radiance(direction, zenith, horizon, ground) * solid_angle;
            const std::array<float, kAmbientShCoefficients> basis = sh_basis(direction);
            for (std::size_t i = 0; i < kAmbientShCoefficients; ++i) sh.coefficients[i] += radiance * basis[i];
        }
    }
    for (std::size_t i = 0; i < kAmbientShCoefficients; ++i) sh.coefficients[i] *= kCosineOverPi[i] * intensity;
    return sh;
}

glm::vec3 evaluate_ambient(const AmbientSh& sh, const glm::vec3& normal) {
    const std::array<float, kAmbientShCoefficients> basis = sh_basis(normal);
    glm::vec3 sum(0.0f);
    for (std::size_t i = 0; i < kAmbientShCoefficients; ++i) sum += sh.coefficients[i] * basis[i];
    return glm::max(sum, glm::vec3(0.0f));
}

std::array<glm::vec4, 7> pack_ambient_sh(const AmbientSh& sh) {
    const auto& c = sh.coefficients;
    std::array<glm::vec4, 7> packed{};
    for (int ch = 0; ch < 3; ++ch) {
        // 0.315392 (3 z^2 - 1): its constant part joins the first band's, its z^2 part B's.
        packed[ch] = glm::vec4(0.488603f * c[3][ch], 0.488603f * c[1][ch], 0.488603f * c[2][ch],
                               0.282095f * c[0][ch] - 0.315392f * c[6][ch]);
        packed[3 + ch] =
            glm::vec4(1.092548f * c[4][ch], 1.092548f * c[5][ch], 0.946176f * c[6][ch], 1.092548f * c[7][ch]);
        packed[6][ch] = 0.546274f * c[8][ch];
    }
    return packed;
}

} // namespace engine::render
