#version 460
#extension GL_GOOGLE_include_directive : require
// Depth views (shadow casters) that need a fragment stage: cutout materials run the alpha test of
// forward_surface.glsl, so a leaf casts the shape it shows; a point light's cube faces store the
// distance to the light over its range (view.depth_params.y) instead of depth, which the lighting
// compares against the receiver's own distance (shadows.glsl). Opaque casters of the other views
// draw with no fragment stage.
#include "frame.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
layout(constant_id = SPEC_CUTOUT) const bool CUTOUT = false;
layout(constant_id = SPEC_STORES_DISTANCE) const bool STORES_DISTANCE = false;

layout(set = 1, binding = 0) uniform sampler2D albedo_map;

layout(location = 0) in vec3 in_world_position;
layout(location = 2) in vec2 in_uv;
layout(location = 3) flat in uint in_material;

void main() {
    if (CUTOUT) {
        MaterialData material = materials[in_material];
        if (material.albedo.a * texture(albedo_map, in_uv).a < material.alpha_cutoff) discard;
    }
    if (STORES_DISTANCE) gl_FragDepth = distance(in_world_position, view.eye_position.xyz) * view.depth_params.y;
}
