// Set 1 of the deferred passes: what the G-buffer pass left. The render graph writes every
// binding each pass declares (engine/vulkan/frame_features.cpp, add_gbuffer_inputs); a binding a
// pass does not read gets a 1x1 dummy.
// Everything is read texel for texel at the fragment's own pixel.
#ifndef GBUFFER_INPUTS_GLSL
#define GBUFFER_INPUTS_GLSL

layout(set = 1, binding = 0) uniform sampler2D gbuffer_depth;    // the depth aspect of the depth/stencil
layout(set = 1, binding = 1) uniform sampler2D gbuffer_albedo;   // RT0
layout(set = 1, binding = 2) uniform sampler2D gbuffer_specular; // RT1
layout(set = 1, binding = 3) uniform sampler2D gbuffer_normal;   // RT2
layout(set = 1, binding = 4) uniform sampler2D light_buffer;     // RT3
layout(set = 1, binding = 5) uniform sampler2D light_overdraw;   // lights per pixel (a debug view)
layout(set = 1, binding = 6) uniform sampler2D reflection_buffer; // the deferred reflections, before RT3

// The world position of the geometry at a pixel, from its depth: no position target is stored.
vec3 world_position_at(vec2 frag_coord, float depth) {
    vec2 ndc = frag_coord / vec2(textureSize(gbuffer_depth, 0)) * 2.0 - 1.0;
    vec4 world = view.inverse_view_projection * vec4(ndc, depth, 1.0);
    return world.xyz / world.w;
}

// The same from a world-space ray from the camera through the pixel (any length), as the light
// volumes interpolate it: the stored depth gives the geometry's view-space z (a perspective
// projection, whose clip w is -z: the deferred path is never orthographic), and the ray's own
// view z scales the ray to it. A dot product and a division instead of a 4x4 transform.
vec3 world_position_along(vec3 view_ray, float depth) {
    float ray_view_z = dot(vec3(view.view[0][2], view.view[1][2], view.view[2][2]), view_ray);
    float geometry_view_z = -view.projection[3][2] / (depth + view.projection[2][2]);
    return view.eye_position.xyz + view_ray * (geometry_view_z / ray_view_z);
}

// The surface the G-buffer pass stored (lighting.glsl's Surface), and whether it receives shadows
// (RT2's alpha), from the same fetches.
Surface gbuffer_surface(ivec2 pixel, out bool receives_shadows) {
    vec4 albedo = texelFetch(gbuffer_albedo, pixel, 0);
    vec4 specular = texelFetch(gbuffer_specular, pixel, 0);
    vec4 normal = texelFetch(gbuffer_normal, pixel, 0);
    Surface s;
    s.diffuse = albedo.rgb;
    s.occlusion = albedo.a;
    s.specular = specular.rgb;
    s.smoothness = specular.a;
    s.normal = normalize(normal.rgb * 2.0 - 1.0);
    receives_shadows = normal.a > 0.5;
    return s;
}

Surface gbuffer_surface(ivec2 pixel) {
    bool receives_shadows;
    return gbuffer_surface(pixel, receives_shadows);
}

#endif
