#ifndef SKY_GLSL
#define SKY_GLSL
// The procedural sky's colour in a direction: the zenith-to-horizon gradient above, the ground
// colour below (without the sun's disc, which the direct light's specular draws on surfaces). The
// skybox pass draws it; the sky's environment map is captured from it (sky_cube.frag).
vec3 sky_gradient(vec3 direction, vec3 zenith, vec3 horizon, vec3 ground) {
    float up = direction.y;
    vec3 sky = mix(horizon, zenith, sqrt(clamp(up, 0.0, 1.0)));
    return up >= 0.0 ? sky : mix(horizon, ground, clamp(-up * 8.0, 0.0, 1.0));
}
#ifdef FRAME_GLSL
// The skybox as the camera sees it, along an unnormalised view ray: the gradient and the main
// light's disc (the frame's main light colour is 0 without one, and its direction is a unit
// vector, so neither needs a test or a normalisation per pixel; every instruction here runs at
// every sky pixel of a software rasterizer).
vec3 skybox_color(vec3 ray) {
    float inverse_length = inversesqrt(dot(ray, ray));
    float up = ray.y * inverse_length;
    vec3 above = mix(frame.sky_horizon.rgb, frame.sky_zenith.rgb, sqrt(max(up, 0.0)));
    vec3 below = mix(frame.sky_horizon.rgb, frame.ground.rgb, min(-up * 8.0, 1.0));
    float sun = dot(ray, frame.main_light_direction.xyz) * inverse_length;
    return (up >= 0.0 ? above : below) + frame.main_light_color.rgb * smoothstep(0.9990, 0.9995, sun);
}
#endif

#endif
