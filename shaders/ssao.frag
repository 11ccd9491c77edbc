#version 460
#extension GL_GOOGLE_include_directive : require
// Screen-space ambient occlusion (features/ambient_occlusion.cpp; Unity's post-processing stack
// calls it Ambient Occlusion): per pixel, SAMPLES points in the hemisphere around the surface
// normal, up to the radius away; a point counts as occluded where the depth buffer holds a surface
// in front of it that is within the radius of the pixel's own. Out: 1 unoccluded .. 0, times the
// intensity. Depth at set 1 binding 0, normals (n * 0.5 + 0.5) at binding 3: the G-buffer's, or
// the forward path's depth-normals pre-pass. The draw's push constant packs radius and intensity
// as two halves.
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_SAMPLES) const uint SAMPLES = 12u;
layout(constant_id = SPEC_HALF_RESOLUTION) const bool HALF_RESOLUTION = false; // this target is half the depth's size

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out float out_ao;

// The view-space z (negative in front of the camera) of a stored depth: a perspective projection.
float view_z(float depth) { return -view.projection[3][2] / (depth + view.projection[2][2]); }

void main() {
    vec2 packed = unpackHalf2x16(draw.light_index);
    float radius = packed.x, intensity = packed.y;
    ivec2 size = textureSize(gbuffer_depth, 0);
    ivec2 pixel = min(ivec2(gl_FragCoord.xy) * (HALF_RESOLUTION ? 2 : 1), size - 1);
    float depth = texelFetch(gbuffer_depth, pixel, 0).r;
    if (depth >= 1.0) {
        out_ao = 1.0; // the sky
        return;
    }
    vec2 centre = vec2(pixel) + 0.5;
    vec3 position = world_position_at(centre, depth);
    vec3 normal = normalize(texelFetch(gbuffer_normal, pixel, 0).rgb * 2.0 - 1.0);
    // A basis around the normal, turned per pixel by interleaved gradient noise (the blur after
    // this pass averages the pattern away).
    float angle = 6.2831853 * fract(52.9829189 * fract(dot(vec2(pixel), vec2(0.06711056, 0.00583715))));
    vec3 helper = abs(normal.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 tangent = normalize(cross(helper, normal));
    vec3 bitangent = cross(normal, tangent);
    float own_z = view_z(depth);
    float occluded = 0.0;
    for (uint i = 0u; i < SAMPLES; ++i) {
        // A spiral over the hemisphere, denser near the surface point.
        float t = (float(i) + 0.5) / float(SAMPLES);
        float phi = angle + float(i) * 2.3999632; // the golden angle
        float cos_theta = sqrt(1.0 - t);
        float sin_theta = sqrt(t);
        vec3 direction = (tangent * cos(phi) + bitangent * sin(phi)) * sin_theta + normal * cos_theta;
        float reach = radius * mix(0.1, 1.0, t * t);
        vec3 point = position + direction * reach;
        vec4 clip = view.view_projection * vec4(point, 1.0);
        if (clip.w <= 0.0) continue;
        vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) continue;
        float scene_z = view_z(texelFetch(gbuffer_depth, ivec2(uv * vec2(size)), 0).r);
        float point_z = dot(vec3(view.view[0][2], view.view[1][2], view.view[2][2]), point) + view.view[3][2];
        // In front of the point by more than a sliver, and near enough to the pixel's own surface.
        float in_front = scene_z > point_z + 0.02 * radius ? 1.0 : 0.0;
        float near_enough = smoothstep(0.0, 1.0, radius / max(abs(own_z - scene_z), 1e-4));
        occluded += in_front * near_enough;
    }
    out_ao = clamp(1.0 - intensity * occluded / float(SAMPLES), 0.0, 1.0);
}
