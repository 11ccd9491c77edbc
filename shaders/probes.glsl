#ifndef PROBES_GLSL
#define PROBES_GLSL
// The frame's reflection probes (FramePlan::probes, render::ProbeGpu), for the shaders that shade
// with them (environment.glsl) and the deferred probe boxes' vertex shader.
struct ProbeData {
    vec4 box_min_blend;      // xyz influence box min, w blend distance
    vec4 box_max_projection; // xyz influence box max, w 1 = box projection
    vec4 position_map;       // xyz capture position, w environment map slot (-1: none)
};
layout(set = 0, binding = 8, std430) readonly buffer ProbeBlock { ProbeData probes[]; };
const uint NO_PROBE = 0xFFFFFFFFu;

#endif
