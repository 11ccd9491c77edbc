#version 460
#extension GL_GOOGLE_include_directive : require
// Tiled deferred lighting into the LDR light buffer (A2B10G10R10 RT3, exp2-encoded): tiled_lighting.glsl.
#define LIGHT_TARGET_FORMAT rgb10_a2
#define OUTPUT 1
#include "tiled_lighting.glsl"
