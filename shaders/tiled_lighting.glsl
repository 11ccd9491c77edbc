// Tiled deferred lighting (beyond Unity's built-in path; render::LightingMode::Tiled): one compute
// dispatch, a workgroup per 16x16 screen tile (render::kLightTileSize). The workgroup finds its
// tile's depth bounds from the depth buffer, bins the dispatch's lights against the tile's
// frustum 256 at a time (each invocation tests one light), and every invocation shades its pixel
// with the tile's lights, reading the G-buffer once. The same BRDF and falloff as the light
// volumes (lighting.glsl), so both modes give the same image; the light buffer keeps its
// encoding: LDR multiplies in each light's exp2(-light) code as the volumes' blend does, HDR adds.
//
// Each tile's lights keep the dispatch's order (the planner lists them in the light volumes' batch
// order), and in LDR each light's factor is stored to the buffer's 10-bit code after it, rounded
// as the device's blend rounds (BLEND_ROUNDS_UP: lavapipe's), so the result is the volumes' own.
//
// The including .comp file defines LIGHT_TARGET_FORMAT (the storage image's format qualifier) and
// OUTPUT: 0 HDR radiance (added), 1 LDR exp2(-radiance) (multiplied), 2 the light count (the
// light-overdraw view: lights per tile).
#define FRAME_OWN_PUSH_CONSTANTS
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"

layout(local_size_x = 16, local_size_y = 16, local_size_z = 1) in;
#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_BLEND_ROUNDS_UP) const bool BLEND_ROUNDS_UP = false;

layout(set = 1, binding = 7, LIGHT_TARGET_FORMAT) uniform image2D light_target;

// The dispatch's lights: objects[instances[first_instance + i]].material, as light volumes name theirs.
layout(push_constant) uniform TileBlock {
    uint first_instance;
    uint light_count;
} tile_lights;

const uint GROUP_SIZE = 256u;
shared uint group_min_depth; // float bits: depths are >= 0, so their bits order as the floats do
shared uint group_max_depth;
shared uint group_mask[GROUP_SIZE / 32u]; // bit i: the chunk's light i reaches the tile
shared uint group_count;                  // how many do, listed in order in group_order
shared uint group_order[GROUP_SIZE];
// The chunk's lights, copied once a workgroup: a per-invocation read of the lights' buffer would be a
// gather per light and pixel on lavapipe.
shared vec4 group_position_range[GROUP_SIZE];
shared vec4 group_direction_spot[GROUP_SIZE];
shared vec4 group_color_type[GROUP_SIZE];

// A view-space ray through a point of the screen (NDC), at view depth 1.
vec3 view_ray(vec2 ndc) {
    return vec3((ndc.x + view.projection[2][0]) / view.projection[0][0],
                (ndc.y + view.projection[2][1]) / view.projection[1][1], -1.0);
}

// The view distance (-view z) of a stored depth (a perspective projection, as the deferred path's).
float view_distance(float depth) { return view.projection[3][2] / (depth + view.projection[2][2]); }

// Whether a light's bounding sphere reaches the tile's frustum: the four planes through the eye
// and the tile's edges (normals facing in), and the tile's depth range.
bool light_touches_tile(vec4 position_range, vec4 color_type, vec4 planes[4], float near_distance,
                        float far_distance) {
    if (color_type.w < 0.5) return true; // directional: everywhere
    vec3 center = (view.view * vec4(position_range.xyz, 1.0)).xyz;
    float radius = position_range.w; // a spot's cone lies inside its range sphere
    for (int p = 0; p < 4; ++p) {
        if (dot(planes[p].xyz, center) < -radius) return false;
    }
    return -center.z + radius >= near_distance && -center.z - radius <= far_distance;
}

void main() {
    ivec2 size = textureSize(gbuffer_depth, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    bool inside = all(lessThan(pixel, size));
    float depth = inside ? texelFetch(gbuffer_depth, pixel, 0).r : 1.0;
    bool surface = depth < 1.0; // the far plane: nothing was drawn there
    if (gl_LocalInvocationIndex == 0u) {
        group_min_depth = floatBitsToUint(1.0);
        group_max_depth = 0u;
    }
    barrier();
    if (surface) {
        atomicMin(group_min_depth, floatBitsToUint(depth));
        atomicMax(group_max_depth, floatBitsToUint(depth));
    }
    barrier();
    float min_depth = uintBitsToFloat(group_min_depth);
    float max_depth = uintBitsToFloat(group_max_depth);
    bool tile_has_surfaces = min_depth <= max_depth;

    // The tile's side planes in view space, from the rays through its corners.
    vec2 tile_min = vec2(gl_WorkGroupID.xy * 16u) / vec2(size) * 2.0 - 1.0;
    vec2 tile_max = vec2(gl_WorkGroupID.xy * 16u + 16u) / vec2(size) * 2.0 - 1.0;
    vec3 corner00 = view_ray(tile_min), corner11 = view_ray(tile_max);
    vec3 corner10 = view_ray(vec2(tile_max.x, tile_min.y)), corner01 = view_ray(vec2(tile_min.x, tile_max.y));
    vec3 middle = view_ray((tile_min + tile_max) * 0.5);
    vec4 planes[4];
    vec3 normals[4] = vec3[4](cross(corner00, corner01), cross(corner01, corner11), cross(corner11, corner10),
                              cross(corner10, corner00));
    for (int p = 0; p < 4; ++p) {
        vec3 n = normalize(normals[p]);
        planes[p] = vec4(dot(n, middle) < 0.0 ? -n : n, 0.0);
    }
    float near_distance = tile_has_surfaces ? view_distance(min_depth) : 0.0;
    float far_distance = tile_has_surfaces ? view_distance(max_depth) : 0.0;

    Surface s;
    vec3 world_position = vec3(0.0);
    vec3 to_view = vec3(0.0, 0.0, 1.0);
    if (surface) {
        s = gbuffer_surface(pixel);
        world_position = world_position_at(vec2(pixel) + 0.5, depth);
        to_view = normalize(view.eye_position.xyz - world_position);
    }
    // What the buffer holds, each light added (HDR) or its exp2(-light) code multiplied in (LDR,
    // rounded to the buffer's codes after each light, as the volumes' blend does).
    vec3 held = OUTPUT != 2 && surface ? imageLoad(light_target, pixel).rgb : vec3(0.0);
    uint count = 0u;
    for (uint first = 0u; first < tile_lights.light_count; first += GROUP_SIZE) {
        if (gl_LocalInvocationIndex < GROUP_SIZE / 32u) group_mask[gl_LocalInvocationIndex] = 0u;
        barrier();
        uint i = first + gl_LocalInvocationIndex;
        uint local = gl_LocalInvocationIndex;
        if (tile_has_surfaces && i < tile_lights.light_count) {
            uint light = objects[instances[tile_lights.first_instance + i]].material;
            group_position_range[local] = lights[light].position_range;
            group_direction_spot[local] = lights[light].direction_spot;
            group_color_type[local] = lights[light].color_type;
            if (light_touches_tile(group_position_range[local], group_color_type[local], planes, near_distance,
                                   far_distance)) {
                atomicOr(group_mask[local / 32u], 1u << (local % 32u));
            }
        }
        barrier();
        if (local == 0u) { // the tile's lights of the chunk, in the dispatch's order
            uint n = 0u;
            for (uint word = 0u; word < GROUP_SIZE / 32u; ++word) {
                for (uint bits = group_mask[word]; bits != 0u; bits &= bits - 1u) {
                    group_order[n++] = word * 32u + uint(findLSB(bits));
                }
            }
            group_count = n;
        }
        barrier();
        uint binned = group_count;
        count += binned;
        if (surface) {
            for (uint k = 0u; k < binned; ++k) {
                uint j = group_order[k];
                vec3 to_light;
                vec3 radiance;
                punctual_light(group_position_range[j], group_direction_spot[j], group_color_type[j], world_position,
                               to_light, radiance);
                vec3 color = brdf_direct(s, to_view, to_light, radiance);
                if (OUTPUT == 1) {
                    vec3 code = held * ldr_light_encode(color) * 1023.0;
                    held = (BLEND_ROUNDS_UP ? ceil(code - 0.001) : round(code)) / 1023.0;
                } else if (OUTPUT == 0) {
                    held += color; // in 32-bit floats, stored to half floats once (no closer to the blend's
                                   // sums when rounded after each light: measured)
                }
            }
        }
        barrier(); // every invocation has read the mask before the next chunk clears it
    }
    if (!inside) return;
    if (OUTPUT == 2) {
        // The overdraw view's count starts here: every pixel is written (the target is not cleared).
        imageStore(light_target, pixel, vec4(surface ? float(count) : 0.0, 0.0, 0.0, 0.0));
        return;
    }
    if (!surface || count == 0u) return;
    imageStore(light_target, pixel, vec4(held, imageLoad(light_target, pixel).a));
}
