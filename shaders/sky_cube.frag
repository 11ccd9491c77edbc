#version 460
#extension GL_GOOGLE_include_directive : require
// The sky's environment map, one face a draw: the procedural sky in each texel's direction.
#include "sky.glsl"
#include "cube_face.glsl"

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

void main() {
    vec2 st = in_ndc * 0.5 + 0.5;
    vec3 direction = normalize(cube_texel_direction(environment_draw.face, st));
    out_color = vec4(sky_gradient(direction, environment_draw.zenith, environment_draw.horizon,
                                  environment_draw.ground), 1.0);
}
