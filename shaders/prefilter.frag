#version 460
#extension GL_GOOGLE_include_directive : require
// A prefiltered environment map's mip, one face a draw: the captured cube convolved with GGX for
// the mip's roughness (Karis' split sum, normal = view = reflection), by importance sampling the
// GGX lobe and reading each sample from the source's mip whose texel covers the sample's solid
// angle (filtered importance sampling, Krivanek and Colbert), so a few dozen samples give a
// smooth result. Weights are normalised: a uniformly coloured cube stays that colour at every mip.
#include "cube_face.glsl"

layout(set = 0, binding = 0) uniform samplerCube source;

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// GGX samples per texel (engine/vulkan/pipeline_library.hpp's kPrefilterSamples).
layout(constant_id = SPEC_SAMPLES) const uint SAMPLES = 32u;

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

const float PI = 3.14159265359;

vec2 hammersley(uint i, uint n) {
    uint bits = bitfieldReverse(i);
    return vec2(float(i) / float(n), float(bits) * 2.3283064365386963e-10);
}

void main() {
    vec2 st = in_ndc * 0.5 + 0.5;
    vec3 n = normalize(cube_texel_direction(environment_draw.face, st));
    float alpha = environment_draw.roughness * environment_draw.roughness;
    float a2 = alpha * alpha;
    vec3 up = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 tangent = normalize(cross(up, n));
    vec3 bitangent = cross(n, tangent);
    // The solid angle of one source texel at mip 0.
    float texel_solid_angle = 4.0 * PI / (6.0 * environment_draw.source_size * environment_draw.source_size);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < SAMPLES; ++i) {
        vec2 xi = hammersley(i, SAMPLES);
        float phi = 2.0 * PI * xi.x;
        float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
        float sin_theta = sqrt(1.0 - cos_theta * cos_theta);
        vec3 h = tangent * (cos(phi) * sin_theta) + bitangent * (sin(phi) * sin_theta) + n * cos_theta;
        vec3 l = 2.0 * dot(n, h) * h - n;
        float nl = dot(n, l);
        if (nl <= 0.0) continue;
        // pdf of l with n = v: D(h) / 4.
        float d_denominator = cos_theta * cos_theta * (a2 - 1.0) + 1.0;
        float d = a2 / (PI * d_denominator * d_denominator);
        float sample_solid_angle = 1.0 / (float(SAMPLES) * d * 0.25 + 1e-6);
        float lod = max(0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0, 0.0);
        sum += textureLod(source, l, lod).rgb * nl;
        weight += nl;
    }
    out_color = vec4(sum / max(weight, 1e-6), 1.0);
}
