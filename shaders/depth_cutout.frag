#version 460
#extension GL_GOOGLE_include_directive : require
// Depth views (shadow casters) of cutout materials: the alpha test of forward_surface.glsl and
// nothing else, so a leaf casts the shape it shows. Opaque casters draw with no fragment stage.
#include "frame.glsl"

layout(set = 1, binding = 0) uniform sampler2D albedo_map;

layout(location = 2) in vec2 in_uv;
layout(location = 3) flat in uint in_material;

void main() {
    MaterialData material = materials[in_material];
    if (material.albedo.a * texture(albedo_map, in_uv).a < material.alpha_cutoff) discard;
}
