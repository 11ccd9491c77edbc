// What the forward fragment shaders and the G-buffer pass share: the material's surface at this
// fragment (so both paths read materials identically), and the output for the material's
// rendering mode (Unity's Standard shader: fade multiplies everything by alpha through the blend;
// transparent premultiplies only the diffuse, so highlights stay).
#ifndef FORWARD_SURFACE_GLSL
#define FORWARD_SURFACE_GLSL

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// Set 1: the draw's material textures (white / flat normal when the material has none).
// MATERIAL_MAPS (a pipeline constant, engine/vulkan material_maps): which of them the material
// has; the others are the defaults' constants, not sampled (a software rasterizer pays a 1x1
// texture's sample like any other).
layout(constant_id = SPEC_MATERIAL_MAPS) const uint MATERIAL_MAPS = 15u; // bit 0 albedo, 1 normal, 2 occlusion, 3 emission
layout(set = 1, binding = 0) uniform sampler2D albedo_map;
layout(set = 1, binding = 1) uniform sampler2D normal_map;
layout(set = 1, binding = 2) uniform sampler2D occlusion_map;
layout(set = 1, binding = 3) uniform sampler2D emission_map;

// The draw's material as forward.vert read it (locations 9-11): the same for every vertex of an object.
layout(location = 9) flat in vec4 in_material_albedo;
layout(location = 10) flat in vec4 in_material_emission;
layout(location = 11) flat in vec4 in_material_params;

MaterialData material_from_vertex() {
    MaterialData m;
    m.albedo = in_material_albedo;
    m.emission = in_material_emission;
    m.metallic = in_material_params.x;
    m.smoothness = in_material_params.y;
    m.alpha_cutoff = in_material_params.z;
    m.mode = uint(in_material_params.w);
    m.albedo_texture = 0u; // texture slots are bound as set 1, not read here
    m.normal_texture = 0u;
    m.occlusion_texture = 0u;
    m.emission_texture = 0u;
    return m;
}

const uint MODE_OPAQUE = 0u;
const uint MODE_CUTOUT = 1u;
const uint MODE_FADE = 2u;
const uint MODE_TRANSPARENT = 3u;

// The material at this fragment: textures (sRGB ones decode to linear in the sampler) times factors,
// and the normal map applied in the tangent frame.
Surface forward_surface(MaterialData material, vec3 world_normal, vec4 world_tangent, vec2 uv, out float alpha,
                        out vec3 emission) {
    vec4 albedo = material.albedo * ((MATERIAL_MAPS & 1u) != 0u ? texture(albedo_map, uv) : vec4(1.0));
    alpha = albedo.a;
    if (material.mode == MODE_CUTOUT && alpha < material.alpha_cutoff) discard;
    vec3 n = normalize(world_normal);
    vec3 t = world_tangent.xyz - n * dot(n, world_tangent.xyz);
    if ((MATERIAL_MAPS & 2u) != 0u && dot(t, t) > 1e-12) {
        t = normalize(t);
        vec3 b = cross(n, t) * (world_tangent.w < 0.0 ? -1.0 : 1.0);
        vec3 mapped = unpack_normal(texture(normal_map, uv));
        mapped.xy *= material.emission.a; // normal scale
        n = normalize(t * mapped.x + b * mapped.y + n * mapped.z);
    }
    float occlusion = (MATERIAL_MAPS & 4u) != 0u ? texture(occlusion_map, uv).r : 1.0;
    emission = material.emission.rgb * ((MATERIAL_MAPS & 8u) != 0u ? texture(emission_map, uv).rgb : vec3(1.0));
    Surface s = surface_from_metallic(albedo.rgb, material.metallic, material.smoothness, occlusion, n);
    if (material.mode == MODE_TRANSPARENT) s.diffuse *= alpha;
    return s;
}

// The light a surface has before any direct light: ambient (occluded) and emission. The forward
// base pass starts from it; the G-buffer pass writes it into the light buffer (RT3).
vec3 ambient_and_emission(Surface s, vec3 emission) {
    return s.diffuse * frame_ambient(s.normal) * s.occlusion + emission;
}

vec4 forward_output(MaterialData material, vec3 color, float alpha) {
    if (material.mode == MODE_FADE || material.mode == MODE_TRANSPARENT) return vec4(color, alpha);
    return vec4(color, 1.0);
}

#endif
