#version 460
#extension GL_GOOGLE_include_directive : require
// A procedural sky: zenith-to-horizon gradient above, ground colour below, and the main light's disc.
#include "frame.glsl"
#include "sky.glsl"

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

void main() {
    vec4 far_point = view.inverse_view_projection * vec4(in_ndc, 1.0, 1.0);
    vec3 direction = normalize(far_point.xyz / far_point.w - view.eye_position.xyz);
    vec3 color = sky_gradient(direction, frame.sky_zenith.rgb, frame.sky_horizon.rgb, frame.ground.rgb);
    if (frame.main_light_direction.w > 0.0) {
        float sun = dot(direction, normalize(frame.main_light_direction.xyz));
        color += frame.main_light_color.rgb * smoothstep(0.9990, 0.9995, sun);
    }
    out_color = vec4(color, 1.0);
}
