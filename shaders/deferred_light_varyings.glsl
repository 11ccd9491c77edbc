// What the deferred light vertex shaders hand the light shader (deferred_light.frag): the light
// itself as flat inputs and a camera-to-volume ray for rebuilding the world position.
// Why flat inputs and not an index into `lights`: a flat input is one value per triangle, while an
// indexed buffer read is a per-fragment gather on a CPU rasteriser (lavapipe runs fragments in
// SIMD lanes that may come from different instances); read per vertex instead, it cost a deferred
// light ~20% less on lavapipe (manylights, 128 point lights, one thread: 299 -> 258 ms a frame).
#ifndef DEFERRED_LIGHT_VARYINGS_GLSL
#define DEFERRED_LIGHT_VARYINGS_GLSL

#ifdef DEFERRED_LIGHT_FRAGMENT
#define LIGHT_VARYING in
#else
#define LIGHT_VARYING out
#endif

layout(location = 0) flat LIGHT_VARYING vec4 light_position_range;
layout(location = 1) flat LIGHT_VARYING vec4 light_direction_spot;
layout(location = 2) flat LIGHT_VARYING vec4 light_color_type;
// World-space vector from the camera to the volume's surface (or the far plane) at this fragment.
layout(location = 3) LIGHT_VARYING vec3 view_ray;

#ifndef DEFERRED_LIGHT_FRAGMENT
void write_light_varyings(LightData light, vec3 ray) {
    light_position_range = light.position_range;
    light_direction_spot = light.direction_spot;
    light_color_type = light.color_type;
    view_ray = ray;
}
#endif

#endif
