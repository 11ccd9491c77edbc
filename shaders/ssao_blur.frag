#version 460
#extension GL_GOOGLE_include_directive : require
// Ambient occlusion's depth-aware blur (features/ambient_occlusion.cpp): each pixel of the full
// size result averages the 3x3 raw texels around it, each weighed by how near its surface's depth
// is to the pixel's own, so occlusion does not bleed across silhouettes; from a half-size raw
// target this is the upsampling too. (4x4 taps cost 28 ms at 1280x720 on lavapipe, 3x3 about half.)
#include "frame.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_HALF_RESOLUTION) const bool HALF_RESOLUTION = false; // the raw target is half this size

layout(set = 1, binding = 0) uniform sampler2D depth_map;
layout(set = 1, binding = 7) uniform sampler2D raw_ao;
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out float out_ao;

float view_z(float depth) { return -view.projection[3][2] / (depth + view.projection[2][2]); }

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 depth_size = textureSize(depth_map, 0);
    ivec2 raw_size = textureSize(raw_ao, 0);
    float depth = texelFetch(depth_map, pixel, 0).r;
    if (depth >= 1.0) {
        out_ao = 1.0;
        return;
    }
    float own_z = view_z(depth);
    int scale = HALF_RESOLUTION ? 2 : 1;
    ivec2 base = pixel / scale - 1;
    float sum = 0.0, weights = 0.0;
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 3; ++x) {
            ivec2 texel = clamp(base + ivec2(x, y), ivec2(0), raw_size - 1);
            float tap_z = view_z(texelFetch(depth_map, min(texel * scale, depth_size - 1), 0).r);
            float weight = exp(-abs(own_z - tap_z) * 8.0 / max(abs(own_z), 1e-3)) + 1e-4;
            sum += texelFetch(raw_ao, texel, 0).r * weight;
            weights += weight;
        }
    }
    out_ao = sum / weights;
}
