#version 460
#extension GL_GOOGLE_include_directive : require
// Tiled deferred lighting into the light-overdraw count (R16F): tiled_lighting.glsl.
#define LIGHT_TARGET_FORMAT r16f
#define OUTPUT 2
#include "tiled_lighting.glsl"
