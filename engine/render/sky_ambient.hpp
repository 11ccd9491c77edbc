#pragma once
// Ambient light as Unity's ambient source "Skybox" makes it: the sky's radiance projected on
// second-order spherical harmonics and convolved with the cosine lobe, so a surface facing n
// receives ambient(n) = sum of c_i Y_i(n), the sky's irradiance over pi (a white diffuse surface
// under a uniform sky of colour k shows k). The sky is the procedural one the skybox pass draws and
// the sky's environment map is rendered from (shaders/sky.glsl), so this is the same as projecting
// that map, without reading it back. A plain ambient colour is the constant term alone, so the
// shaders evaluate one function whatever the source (shaders/forward_surface.glsl).
#include <array>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace engine::render {

inline constexpr std::size_t kAmbientShCoefficients = 9;

struct AmbientSh {
    // Per coefficient, RGB, already convolved (times 1, 2/3, 1/4 by band): Y00, Y1-1 (y), Y10 (z),
    // Y11 (x), Y2-2 (xy), Y2-1 (yz), Y20 (3z^2 - 1), Y21 (xz), Y22 (x^2 - y^2).
    std::array<glm::vec3, kAmbientShCoefficients> coefficients{};
};

// The procedural sky's radiance along a direction: shaders/sky.glsl's sky_gradient.
glm::vec3 sky_radiance(const glm::vec3& direction, const glm::vec3& zenith, const glm::vec3& horizon,
                       const glm::vec3& ground);

// A uniform ambient colour (Unity's "Color" source).
AmbientSh uniform_ambient_sh(const glm::vec3& colour);
// The sky's ambient (Unity's "Skybox" source) times `intensity`.
AmbientSh sky_ambient_sh(const glm::vec3& zenith, const glm::vec3& horizon, const glm::vec3& ground, float intensity);

// The ambient light on a surface facing `normal` (unit length).
glm::vec3 evaluate_ambient(const AmbientSh& sh, const glm::vec3& normal);

// The harmonics as the shaders read them, in Unity's layout (its unity_SHAr/g/b, SHBr/g/b, SHC):
// per channel c, A_c . (n, 1) + B_c . (xy, yz, zz, zx), plus C_c (x^2 - y^2). The basis constants
// are folded in, so the evaluation is seven dot products (shaders/frame.glsl's frame_ambient).
std::array<glm::vec4, 7> pack_ambient_sh(const AmbientSh& sh);

} // namespace engine::render
