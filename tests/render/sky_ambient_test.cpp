// The sky's ambient (Unity's ambient source "Skybox") as spherical harmonics, against the integral
// it stands for: the cosine-weighted sky over the hemisphere around the normal, divided by pi.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/render/sky_ambient.hpp"

namespace {

using engine::render::AmbientSh;
using engine::render::evaluate_ambient;

const glm::vec3 kZenith(0.2f, 0.4f, 0.9f), kHorizon(0.8f, 0.8f, 0.85f), kGround(0.35f, 0.25f, 0.15f);

// The same irradiance by brute force: a Fibonacci sphere of directions, each weighted by its
// cosine to the normal (1 / pi of the sphere's 4 pi per sample).
glm::vec3 irradiance_over_pi(const glm::vec3& normal) {
    constexpr int kSamples = 200000;
    const float golden = 3.14159265f * (3.0f - std::sqrt(5.0f));
    glm::vec3 sum(0.0f);
    for (int i = 0; i < kSamples; ++i) {
        const float y = 1.0f - (float(i) + 0.5f) / kSamples * 2.0f;
        const float r = std::sqrt(1.0f - y * y);
        const glm::vec3 d(r * std::cos(golden * i), y, r * std::sin(golden * i));
        const float cosine = glm::dot(d, normal);
        if (cosine > 0.0f) sum += engine::render::sky_radiance(d, kZenith, kHorizon, kGround) * cosine;
    }
    return sum * (4.0f / kSamples); // 4 pi / N, over pi
}

TEST(SkyAmbient, AUniformSkyGivesItsColourFromEveryDirection) {
    const glm::vec3 colour(0.6f, 0.3f, 0.15f);
    const AmbientSh sky = engine::render::sky_ambient_sh(colour, colour, colour, 1.0f);
    const AmbientSh plain = engine::render::uniform_ambient_sh(colour);
    for (const glm::vec3 n :
         {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, 1, -1))}) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(evaluate_ambient(sky, n)[c], colour[c], 2e-3f);
            EXPECT_NEAR(evaluate_ambient(plain, n)[c], colour[c], 1e-6f);
        }
    }
}

// Second-order harmonics keep the irradiance of a smooth sky within a few percent (the cosine
// lobe filters out the higher bands): up sees the zenith's blue, down the ground, the side both.
TEST(SkyAmbient, TheHarmonicsMatchTheCosineWeightedSky) {
    const AmbientSh sh = engine::render::sky_ambient_sh(kZenith, kHorizon, kGround, 1.0f);
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1),
                              glm::normalize(glm::vec3(1, 2, 0)), glm::normalize(glm::vec3(0, -1, 3))}) {
        const glm::vec3 expected = irradiance_over_pi(n), got = evaluate_ambient(sh, n);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(got[c], expected[c], 0.03f * expected[c] + 0.004f)
                << "normal " << n.x << ", " << n.y << ", " << n.z << " channel " << c;
        }
    }
    const glm::vec3 up = evaluate_ambient(sh, glm::vec3(0, 1, 0)), down = evaluate_ambient(sh, glm::vec3(0, -1, 0));
    EXPECT_GT(up.b, down.b);
    EXPECT_GT(down.r / down.b, up.r / up.b) << "the ground's brown from below";
}

TEST(SkyAmbient, TheIntensityScalesIt) {
    const AmbientSh one = engine::render::sky_ambient_sh(kZenith, kHorizon, kGround, 1.0f);
    const AmbientSh half = engine::render::sky_ambient_sh(kZenith, kHorizon, kGround, 0.5f);
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.8f, 0.2f));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(evaluate_ambient(half, n)[c], 0.5f * evaluate_ambient(one, n)[c], 1e-5f);
}

// The shaders' packed form (Unity's SHA, SHB, SHC) gives what the nine coefficients give.
TEST(SkyAmbient, ThePackedFormEvaluatesTheSame) {
    const AmbientSh sh = engine::render::sky_ambient_sh(kZenith, kHorizon, kGround, 1.0f);
    const std::array<glm::vec4, 7> packed = engine::render::pack_ambient_sh(sh);
    for (const glm::vec3 n :
         {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(1, -2, 3)), glm::normalize(glm::vec3(-1, 0.2f, -0.5f))}) {
        const glm::vec4 n1(n, 1.0f), quadratic(n.x * n.y, n.y * n.z, n.z * n.z, n.z * n.x);
        for (int c = 0; c < 3; ++c) {
            const float value =
                glm::dot(packed[c], n1) + glm::dot(packed[3 + c], quadratic) + packed[6][c] * (n.x * n.x - n.y * n.y);
            EXPECT_NEAR(std::max(value, 0.0f), evaluate_ambient(sh, n)[c], 1e-5f);
        }
    }
}

} // namespace
