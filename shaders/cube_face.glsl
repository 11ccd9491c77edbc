#ifndef CUBE_FACE_GLSL
#define CUBE_FACE_GLSL
// The world direction a cube map texel stands for: Vulkan's face selection inverted (faces +X,
// -X, +Y, -Y, +Z, -Z; s to the right, t down the image), as engine/render/probe_capture.cpp's
// cube_texel_direction. Unnormalised.
vec3 cube_texel_direction(uint face, vec2 st) {
    vec2 c = st * 2.0 - 1.0;
    if (face == 0u) return vec3(1.0, -c.y, -c.x);
    if (face == 1u) return vec3(-1.0, -c.y, c.x);
    if (face == 2u) return vec3(c.x, 1.0, c.y);
    if (face == 3u) return vec3(c.x, -1.0, -c.y);
    if (face == 4u) return vec3(c.x, -c.y, 1.0);
    return vec3(-c.x, -c.y, -1.0);
}

// What the environment map passes get per draw (engine/vulkan/backend_impl.hpp's
// EnvironmentPushConstants, 48 bytes): the face drawn, the sky's colours (sky_cube.frag) or the
// prefilter's roughness and source size (prefilter.frag).
layout(push_constant) uniform EnvironmentBlock {
    vec3 zenith;
    uint face;
    vec3 horizon;
    float roughness; // perceptual
    vec3 ground;
    float source_size; // texels of the source cube's face, mip 0
} environment_draw;
#endif
