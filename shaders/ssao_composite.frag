#version 460
#extension GL_GOOGLE_include_directive : require
// Ambient occlusion applied (features/ambient_occlusion.cpp). MODE 0, deferred HDR: multiplies
// RT0's occlusion (alpha; the reflections read it) and RT3, which holds the emission and ambient
// before any light (blends: out0.a and out1.rgb multiply), Unity's "ambient only". MODE 1,
// deferred LDR: RT3 holds exp2(-light), so a new light buffer takes exp2(-light * ao) from the
// old one (binding 4) and RT0's alpha multiplies as in HDR. (The forward path: ssao_apply.frag.)
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_MODE) const uint MODE = 0u;

layout(set = 1, binding = 7) uniform sampler2D ambient_occlusion;
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_0;
layout(location = 1) out vec4 out_1;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float ao = texelFetch(ambient_occlusion, pixel, 0).r;
    out_0 = vec4(0.0, 0.0, 0.0, ao);
    if (MODE == 0u) {
        out_1 = vec4(ao, ao, ao, 1.0);
    } else {
        vec3 light = ldr_light_decode(texelFetch(light_buffer, pixel, 0).rgb);
        out_1 = vec4(ldr_light_encode(light * ao), 1.0);
    }
}
