#version 460
#extension GL_GOOGLE_include_directive : require
// A deferred decal (features/decals.cpp): where its box holds the G-buffer's surface, the
// decal's albedo (and with a normal map, its normal) is blended over RT0's diffuse colour and
// RT2's normal by the decal's coverage: colour alpha x texture alpha x opacity x angle fade. The
// ambient light the G-buffer pass put in RT3 for the surface's own colour is blended the same
// way towards the decal's colour's ambient, so a decal in shadow shows as much as its
// surroundings do. RT0's occlusion, RT2's receive-shadows bit (the pipeline writes rgb only) and
// RT1 stay: the decal changes what the lights see of the surface's diffuse colour and normal.
#include "frame.glsl"
#include "ldr_light_buffer.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_NORMAL_MAP) const bool NORMAL_MAP = false;
// LDR: RT3 holds exp2(-light). Blending in that domain is exact where the coverage is 0 or 1
// (most of an opaque decal) and keeps between the two elsewhere.
layout(constant_id = SPEC_LDR_ENCODED) const bool LDR_ENCODED = false;

layout(set = 1, binding = 0) uniform sampler2D albedo_map; // the decal's material's maps
layout(set = 1, binding = 1) uniform sampler2D normal_map;
layout(set = 2, binding = 0) uniform sampler2D scene_depth; // the G-buffer's depth

layout(location = 0) flat in vec4 in_world_to_box[3];
layout(location = 3) flat in uint in_material;
layout(location = 4) flat in vec3 in_axis_x;
layout(location = 5) flat in vec3 in_axis_y;
layout(location = 6) flat in vec3 in_axis_z;

layout(location = 0) out vec4 out_albedo; // RT0 rgb
layout(location = 1) out vec4 out_normal; // RT2 rgb (world normal * 0.5 + 0.5)
layout(location = 2) out vec4 out_light;  // RT3 rgb: the ambient on the decal's colour

// scene::decal_angle_fade: full strength up to `start` degrees from the box's +Y, none from `end`.
float angle_fade(float angle, float start, float end) {
    if (angle <= start || start >= 180.0) return 1.0;
    if (angle >= end) return 0.0;
    return (end - angle) / (end - start);
}

void main() {
    float depth = texelFetch(scene_depth, ivec2(gl_FragCoord.xy), 0).r;
    vec2 ndc = gl_FragCoord.xy / vec2(textureSize(scene_depth, 0)) * 2.0 - 1.0;
    vec4 clip_to_world = view.inverse_view_projection * vec4(ndc, depth, 1.0);
    vec3 world = clip_to_world.xyz / clip_to_world.w;
    // The surface's facing from its positions' screen derivatives (RT2 is being drawn into, so
    // it cannot be read), taken before any fragment is discarded; turned towards the eye.
    vec3 facing = cross(dFdx(world), dFdy(world));
    facing = dot(facing, view.eye_position.xyz - world) < 0.0 ? -facing : facing;

    vec4 p = vec4(world, 1.0);
    vec3 local = vec3(dot(in_world_to_box[0], p), dot(in_world_to_box[1], p), dot(in_world_to_box[2], p));
    if (any(greaterThan(abs(local), vec3(0.5)))) discard;

    // The push constant: the angle fade's start and end, in 1/256 degrees (16 bits each).
    float start = float(draw.light_index & 0xFFFFu) / 256.0;
    float end = float(draw.light_index >> 16) / 256.0;
    float cos_angle = dot(normalize(facing), in_axis_y);
    float fade = angle_fade(degrees(acos(clamp(cos_angle, -1.0, 1.0))), start, end);

    vec2 uv = local.xz + 0.5;
    MaterialData material = materials[in_material];
    vec4 color = material.albedo * texture(albedo_map, uv);
    float coverage = color.a * fade;
    out_albedo = vec4(color.rgb, coverage);
    out_normal = vec4(0.5, 0.5, 1.0, 0.0);
    vec3 normal = normalize(facing);
    if (NORMAL_MAP) {
        // Tangent space along the box: u is +X, the map's green points to v = 0 (glTF's image
        // top), which is -Z, and the map's blue is +Y.
        vec3 t = unpack_normal(texture(normal_map, uv));
        t.xy *= material.emission.a;
        vec3 n = normalize(in_axis_x * t.x - in_axis_z * t.y + in_axis_y * t.z);
        out_normal = vec4(n * 0.5 + 0.5, coverage);
        normal = n;
    }
    vec3 ambient = color.rgb * frame_ambient(normal);
    out_light = vec4(LDR_ENCODED ? ldr_light_encode(ambient) : ambient, coverage);
}
