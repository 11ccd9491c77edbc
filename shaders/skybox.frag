#version 460
#extension GL_GOOGLE_include_directive : require
// A procedural sky: zenith-to-horizon gradient above, ground colour below, and the main light's disc.
#include "frame.glsl"
#include "sky.glsl"

layout(location = 0) in vec3 in_ray; // skybox.vert: towards the far plane, unnormalised
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(skybox_color(in_ray), 1.0); }
