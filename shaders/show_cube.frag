#version 460
#extension GL_GOOGLE_include_directive : require
// A look at one environment map (a reflection probe's or the sky's, one mip of its prefiltered
// cube): its six faces unfolded as a cross, seen from inside the cube, in a 4 x 3 grid of square
// cells; black around it. Rows: +Y above +Z; -X, +Z, +X, -Z across the middle; -Y below +Z.
layout(set = 0, binding = 0) uniform samplerCubeArray environment_maps;

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_SLOT) const uint SLOT = 0u; // the map's cube in the array
layout(constant_id = SPEC_MIP) const uint MIP = 0u;

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

// The direction through a face's texel at s, t in -1..1 (t down the image), as Vulkan lays out
// cube faces (render::cube_texel_direction, whose s, t run 0..1).
vec3 face_direction(uint face, float s, float t) {
    if (face == 0u) return vec3(1.0, -t, -s);
    if (face == 1u) return vec3(-1.0, -t, s);
    if (face == 2u) return vec3(s, 1.0, t);
    if (face == 3u) return vec3(s, -1.0, -t);
    if (face == 4u) return vec3(s, -t, 1.0);
    return vec3(-s, -t, -1.0);
}

void main() {
    // The output's size from the interpolated NDC's step per pixel (2 / width), so cells are square.
    vec2 extent = 2.0 / abs(vec2(dFdx(in_ndc.x), dFdy(in_ndc.y)));
    float cell = min(extent.x / 4.0, extent.y / 3.0);
    vec2 grid = gl_FragCoord.xy / cell;
    ivec2 at = ivec2(floor(grid));
    vec2 inside = fract(grid) * 2.0 - 1.0;
    // Which face the cell holds (6: none).
    uint face = 6u;
    if (at.y == 1 && at.x >= 0 && at.x <= 3) face = uint[4](1u, 4u, 0u, 5u)[at.x];
    if (at.x == 1 && at.y == 0) face = 2u;
    if (at.x == 1 && at.y == 2) face = 3u;
    vec3 color = vec3(0.0);
    if (face < 6u) {
        vec3 direction = normalize(face_direction(face, inside.x, inside.y));
        color = textureLod(environment_maps, vec4(direction, float(SLOT)), float(MIP)).rgb;
    }
    out_color = vec4(color, 1.0);
}
