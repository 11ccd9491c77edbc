#version 460
#extension GL_GOOGLE_include_directive : require
// Tiled deferred lighting into the compact HDR light buffer (B10G11R11 RT3): tiled_lighting.glsl.
#define LIGHT_TARGET_FORMAT r11f_g11f_b10f
#define OUTPUT 0
#include "tiled_lighting.glsl"
