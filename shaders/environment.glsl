#ifndef ENVIRONMENT_GLSL
#define ENVIRONMENT_GLSL
// The procedural sky (the skybox pass draws it) and its specular reflection on surfaces: Unity's
// environment reflections with the skybox as their source, through BRDF1's indirect specular.
// Used alike by the forward base pass, the G-buffer pass ("no support" deferred reflections) and
// the deferred reflections pass, so both paths reflect the same sky. Needs frame.glsl and
// lighting.glsl. Reflection probes are not captured yet: every probe reflects this sky.

// Zenith-to-horizon gradient above, the ground colour below (without the sun's disc, which the
// direct light's specular already draws on surfaces).
vec3 sky_radiance(vec3 direction) {
    float up = direction.y;
    vec3 sky = mix(frame.sky_horizon.rgb, frame.sky_zenith.rgb, pow(clamp(up, 0.0, 1.0), 0.5));
    return up >= 0.0 ? sky : mix(frame.sky_horizon.rgb, frame.ground.rgb, clamp(-up * 8.0, 0.0, 1.0));
}

// The sky seen in a rough mirror: the sharp sky blurred toward the hemisphere's mean by the
// prefiltered-cubemap mip Unity picks for the roughness, r * (1.7 - 0.7 r) of the 6 mips.
vec3 sky_reflection(vec3 direction, float perceptual_roughness) {
    vec3 upper = mix(frame.sky_horizon.rgb, frame.sky_zenith.rgb, 0.6);
    vec3 lower = mix(frame.sky_horizon.rgb, frame.ground.rgb, 0.8);
    vec3 hemisphere = mix(lower, upper, clamp(direction.y * 0.5 + 0.5, 0.0, 1.0));
    float blur = perceptual_roughness * (1.7 - 0.7 * perceptual_roughness);
    return mix(sky_radiance(direction), hemisphere, clamp(blur, 0.0, 1.0));
}

// BRDF1's indirect specular (Unity's UNITY_BRDF_PBS): the reflected sky, reduced for rough
// surfaces, with Fresnel towards the grazing term; occluded like the ambient light.
vec3 environment_specular(Surface s, vec3 to_view) {
    if (frame.reflections.x <= 0.0) return vec3(0.0);
    float perceptual_roughness = 1.0 - s.smoothness;
    float roughness = perceptual_roughness * perceptual_roughness;
    float surface_reduction = 1.0 / (roughness * roughness + 1.0);
    float reflectivity = max(max(s.specular.r, s.specular.g), s.specular.b);
    float grazing = clamp(s.smoothness + reflectivity, 0.0, 1.0);
    float nv = clamp(dot(s.normal, to_view), 0.0, 1.0);
    float t = 1.0 - nv;
    vec3 fresnel = mix(s.specular, vec3(grazing), t * t * t * t * t);
    vec3 reflected = sky_reflection(reflect(-to_view, s.normal), perceptual_roughness);
    return reflected * frame.reflections.x * surface_reduction * fresnel * s.occlusion;
}

#endif
