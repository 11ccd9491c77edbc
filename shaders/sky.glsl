#ifndef SKY_GLSL
#define SKY_GLSL
// The procedural sky's colour in a direction: the zenith-to-horizon gradient above, the ground
// colour below (without the sun's disc, which the direct light's specular draws on surfaces). The
// skybox pass draws it; the sky's environment map is captured from it (sky_cube.frag).
vec3 sky_gradient(vec3 direction, vec3 zenith, vec3 horizon, vec3 ground) {
    float up = direction.y;
    vec3 sky = mix(horizon, zenith, pow(clamp(up, 0.0, 1.0), 0.5));
    return up >= 0.0 ? sky : mix(horizon, ground, clamp(-up * 8.0, 0.0, 1.0));
}
#endif
