#version 460
#extension GL_GOOGLE_include_directive : require
// Tiled deferred lighting into the HDR light buffer (RGBA16F RT3): tiled_lighting.glsl.
#define LIGHT_TARGET_FORMAT rgba16f
#define OUTPUT 0
#include "tiled_lighting.glsl"
