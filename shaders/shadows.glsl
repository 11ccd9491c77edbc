// Shadow sampling, one include for both paths (the deferred light and screen-space shadow passes,
// the forward base and additive passes), so forward and deferred shadows agree texel for texel,
// and the screen-space pass and the passes that sample the cascades themselves agree too.
// Include it after frame.glsl (the camera's view).
// Mirrors engine/render/gpu_layouts.hpp's ShadowGpu; the planner fills it (shadow_plan.cpp).
//   directional  the cascade whose slice of the camera's view holds the point, blended into the
//                next one over the slice's far band, faded out toward the shadow distance
//   spot         its one perspective map
//   point        the cube face the direction from the light leans on most, storing distance / range
// Biases: casters moved in along their normals when drawn (forward.vert); here receivers move
// toward the light by `bias` texels. Filtering: hard is one comparison tap (bilinear where the
// depth format filters linearly); soft a tent over 3x3 texels (four taps half a texel off centre)
// or 5x5 (nine bilinear taps a texel apart, weighted 1 2 1 each way, done as four gathers).
#ifndef SHADOWS_GLSL
#define SHADOWS_GLSL

struct ShadowData {
    mat4 world_to_map[6];
    vec4 cascade_far;        // the camera view depth where each cascade ends
    vec4 cascade_texel;      // world texel per cascade; spot / point: x per unit distance
    vec4 params;             // x strength, y map kind (0 cascades, 1 spot, 2 point), z first layer, w cascades
    vec4 filter_params;      // x 1 / map size, y kernel (1, 3, 5), z bias (texels), w blend band
    vec4 fade;               // x fade start, y fade end (distance from the camera), z 1 / range (point)
    vec4 position;           // xyz light position
};
layout(set = 0, binding = 6, std430) readonly buffer ShadowBlock { ShadowData shadows[]; };
// The shading passes' set 2, which the render graph binds from their declarations
// (engine/vulkan/features/shadow_maps.cpp, add_shadow_reads): the depth arrays, one per map kind
// (ShadowMapKind), each with its own size, and the screen-space shadow texture, one layer per
// shadowed directional light (LightData::screen_layer). Dummies (lit) where the frame has none.
layout(set = 2, binding = 0) uniform sampler2DArrayShadow shadow_maps[3];
layout(set = 2, binding = 1) uniform sampler2DArray screen_shadows;

// Explicit zero gradients: the maps have one level, and the taps run in non-uniform control flow
// (per cascade, per light), where implicit derivatives are undefined (lavapipe then returns lit).
// Constant indices: indexing the array with a variable needs shaderSampledImageArrayDynamicIndexing.
float shadow_tap(uint kind, vec2 uv, float layer, float depth) {
    vec4 coord = vec4(uv, layer, depth);
    if (kind == 0u) return textureGrad(shadow_maps[0], coord, vec2(0.0), vec2(0.0));
    if (kind == 1u) return textureGrad(shadow_maps[1], coord, vec2(0.0), vec2(0.0));
    return textureGrad(shadow_maps[2], coord, vec2(0.0), vec2(0.0));
}

// The four comparisons of the 2x2 texels around `corner` (a point between texel centres).
vec4 shadow_gather(uint kind, vec2 corner, float layer, float depth) {
    vec3 coord = vec3(corner, layer);
    if (kind == 0u) return textureGather(shadow_maps[0], coord, depth);
    if (kind == 1u) return textureGather(shadow_maps[1], coord, depth);
    return textureGather(shadow_maps[2], coord, depth);
}

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// The filter kernel when the pipeline knows it (1, 3 or 5; 0: the shadow's own, read at run time):
// lavapipe runs every kernel's taps when it must choose at run time.
layout(constant_id = SPEC_SHADOW_KERNEL) const uint SHADOW_KERNEL = 0u;

// One map's comparison at uv (texel = 1 / map size), filtered by the kernel. Outside the map: lit.
// The taps run whatever the position and the result is chosen after: lavapipe returned "lit" from
// comparison taps in lanes that a branch on the position had split (LLVM 15).

float shadow_filtered(uint kind, vec3 uv_depth, float layer, float texel, float kernel) {
    if (SHADOW_KERNEL != 0u) kernel = float(SHADOW_KERNEL);
    vec2 uv = uv_depth.xy;
    float depth = uv_depth.z;
    bool outside = uv.x < 0.0 || uv.x > 1.0 || uv.y < 0.0 || uv.y > 1.0 || depth >= 1.0;
    float shadow;
    if (kernel < 2.0) {
        shadow = shadow_tap(kind, uv, layer, depth);
    } else if (kernel < 4.0) {
        float h = 0.5 * texel;
        shadow = 0.25 * (shadow_tap(kind, uv + vec2(-h, -h), layer, depth) + shadow_tap(kind, uv + vec2(h, -h), layer, depth) +
                         shadow_tap(kind, uv + vec2(-h, h), layer, depth) + shadow_tap(kind, uv + vec2(h, h), layer, depth));
    } else {
        // Nine bilinear taps a texel apart weighted 1 2 1 each way cover 4x4 texels with the
        // separable weights (1 - f, 2 - f, 1 + f, f) / 4 (f: the bilinear fraction): the same
        // result from four gathers of 2x2 comparisons each.
        vec2 position = uv / texel - 0.5;
        vec2 base = floor(position);
        vec2 f = position - base;
        vec4 wx = vec4(1.0 - f.x, 2.0 - f.x, 1.0 + f.x, f.x) * 0.25;
        vec4 wy = vec4(1.0 - f.y, 2.0 - f.y, 1.0 + f.y, f.y) * 0.25;
        // A gather at the corner between texels t and t + 1 returns them as (t, t+1 below), (t+1, t+1
        // below), (t+1, t), (t, t): x y z w = lower-left, lower-right, upper-right, upper-left.
        vec4 g00 = shadow_gather(kind, (base + vec2(0.0, 0.0)) * texel, layer, depth); // texels -1, 0
        vec4 g10 = shadow_gather(kind, (base + vec2(2.0, 0.0)) * texel, layer, depth); // texels 1, 2
        vec4 g01 = shadow_gather(kind, (base + vec2(0.0, 2.0)) * texel, layer, depth);
        vec4 g11 = shadow_gather(kind, (base + vec2(2.0, 2.0)) * texel, layer, depth);
        shadow = wy.x * (wx.x * g00.w + wx.y * g00.z + wx.z * g10.w + wx.w * g10.z) +
                 wy.y * (wx.x * g00.x + wx.y * g00.y + wx.z * g10.x + wx.w * g10.y) +
                 wy.z * (wx.x * g01.w + wx.y * g01.z + wx.z * g11.w + wx.w * g11.z) +
                 wy.w * (wx.x * g01.x + wx.y * g01.y + wx.z * g11.x + wx.w * g11.y);
    }
    return outside ? 1.0 : shadow;
}

// Each field is read where it is needed, not the whole ShadowData copied: on a CPU rasteriser a
// buffer read per fragment is a gather per lane, and the six matrices are most of the struct.

// Shadows fade to none toward the shadow distance (`distance_from_camera` along the fade's axis);
// strength mixes toward lit.
float shadow_finish(uint index, float shadow, float distance_from_camera) {
    vec4 fade = shadows[index].fade;
    float faded = clamp((distance_from_camera - fade.x) / max(fade.y - fade.x, 1e-4), 0.0, 1.0);
    return mix(1.0, mix(shadow, 1.0, faded), shadows[index].params.x);
}

float cascade_shadow(uint index, int cascade, vec3 world_position, vec3 to_light) {
    vec4 filter_params = shadows[index].filter_params;
    vec3 p = world_position + to_light * (filter_params.z * shadows[index].cascade_texel[cascade]);
    vec3 uv_depth = (shadows[index].world_to_map[cascade] * vec4(p, 1.0)).xyz; // orthographic: w = 1
    return shadow_filtered(0u, uv_depth, shadows[index].params.z + float(cascade), filter_params.x, filter_params.y);
}

// A directional light's shadow at a world position (1 = lit), `to_light` its unit direction,
// `view_depth` the position's depth along the camera's view.
float directional_shadow(uint index, vec3 world_position, vec3 to_light, float view_depth) {
    int count = int(shadows[index].params.w);
    vec4 cascade_far = shadows[index].cascade_far;
    float slice_near = 0.0;
    for (int c = 0; c < count; ++c) {
        float slice_far = cascade_far[c];
        if (view_depth >= slice_far) {
            slice_near = slice_far;
            continue;
        }
        float shadow = cascade_shadow(index, c, world_position, to_light);
        // The far band blends into the next cascade, so the change of texel size does not show.
        float band = shadows[index].filter_params.w * (slice_far - slice_near);
        if (c + 1 < count && view_depth > slice_far - band) {
            float toward_next = (view_depth - (slice_far - band)) / max(band, 1e-4);
            shadow = mix(shadow, cascade_shadow(index, c + 1, world_position, to_light), toward_next);
        }
        return shadow_finish(index, shadow, view_depth);
    }
    return 1.0;
}

// The same at a point the camera (frame.glsl's view) sees, at its depth along the view: what the
// screen-space pass stores per pixel, and what the shading passes sample themselves where the
// tier has no screen-space pass (FramePlan::screen_space_shadows).
float directional_shadow_seen(uint index, vec3 world_position, vec3 to_light) {
    float view_depth = -(view.view * vec4(world_position, 1.0)).z;
    return directional_shadow(index, world_position, to_light, view_depth);
}

// Whether a surface of this normal receives any of the light: every BRDF (lighting.glsl) scales the
// light by the clamped N.L, so where it is 0 the shadow cannot change a pixel. The passes that
// sample the cascades themselves skip the taps there (lavapipe skips a branch no lane takes); the
// screen-space pass knows no normal and filters every pixel.
bool faces_light(vec3 normal, vec3 to_light) { return dot(normal, to_light) > 0.0; }

// A spot or point light's shadow at a world position (1 = lit), `to_light` the unit direction to it.
float punctual_shadow(uint index, vec3 world_position, vec3 to_light, vec3 eye) {
    vec3 light_position = shadows[index].position.xyz;
    vec4 params = shadows[index].params;
    vec4 filter_params = shadows[index].filter_params;
    float distance_to_light = distance(world_position, light_position);
    vec3 p = world_position + to_light * (filter_params.z * shadows[index].cascade_texel.x * distance_to_light);
    float from_camera = distance(world_position, eye);
    if (params.y < 1.5) { // spot
        vec4 clip = shadows[index].world_to_map[0] * vec4(p, 1.0);
        if (clip.w <= 0.0) return 1.0;
        float shadow = shadow_filtered(1u, clip.xyz / clip.w, params.z, filter_params.x, filter_params.y);
        return shadow_finish(index, shadow, from_camera);
    }
    // Point: the face the direction leans on most (Vulkan's order +X -X +Y -Y +Z -Z), compared
    // by distance / range.
    vec3 d = p - light_position;
    vec3 a = abs(d);
    int face = a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0 : 1) : a.y >= a.z ? (d.y >= 0.0 ? 2 : 3) : (d.z >= 0.0 ? 4 : 5);
    vec4 clip = shadows[index].world_to_map[face] * vec4(p, 1.0);
    vec3 uv_depth = vec3(clip.xy / clip.w, length(d) * shadows[index].fade.z);
    // Taps just past a face's edge stay on it (clamped): the faces' seams show no cracks of light.
    uv_depth.xy = clamp(uv_depth.xy, vec2(0.0), vec2(1.0));
    float shadow = shadow_filtered(2u, uv_depth, params.z + float(face), filter_params.x, filter_params.y);
    return shadow_finish(index, shadow, from_camera);
}

// A directional light's shadow term where the screen-space pass made it for this pixel.
float screen_shadow(uint layer, ivec2 pixel) { return texelFetch(screen_shadows, ivec3(pixel, int(layer)), 0).r; }

#endif
