#ifndef ENVIRONMENT_GLSL
#define ENVIRONMENT_GLSL
// Environment reflections (Unity's, through BRDF1's indirect specular) from prefiltered cube maps:
// the sky's (slot 0) and each reflection probe's (FramePlan::probes names its slot), read at the
// mip for the surface's roughness, box-projected where the probe and the tier ask for it. Used
// alike by the forward base pass and the G-buffer pass under "no support" (an object's two probes,
// blended by its weights) and by the deferred reflections pass (the sky, then one probe a box), so
// every path reflects the same maps. Needs frame.glsl and lighting.glsl.
#include "sky.glsl"
#include "probes.glsl"

// Every map is a cube of one array (slot s: layers 6 s .. 6 s + 5), so any object may read any
// map without indexing descriptors (which lavapipe cannot do by a run-time index).
layout(set = 0, binding = 7) uniform samplerCubeArray environment_maps; // render::kEnvironmentMaps cubes

const uint SKY_MAP = 0u;

// The procedural sky the skybox pass draws.
vec3 sky_radiance(vec3 direction) {
    return sky_gradient(direction, frame.sky_zenith.rgb, frame.sky_horizon.rgb, frame.ground.rgb);
}

// Unity's mip for a perceptual roughness: r * (1.7 - 0.7 r) * 6 (probe_capture.hpp).
float environment_mip(float perceptual_roughness) {
    return perceptual_roughness * (1.7 - 0.7 * perceptual_roughness) * 6.0;
}

vec3 sample_environment(uint map, vec3 direction, float mip) {
    return textureLod(environment_maps, vec4(direction, float(map)), mip).rgb;
}

// Box projection (Unity's BoxProjectedCubemapDirection): the ray from `position` along
// `direction` meets the box somewhere; the map is read toward that point as seen from where it
// was captured, so nearby walls land where they are instead of at infinity.
vec3 box_projected(vec3 direction, vec3 position, vec3 capture_position, vec3 box_min, vec3 box_max) {
    vec3 d = normalize(direction);
    vec3 to_max = (box_max - position) / d;
    vec3 to_min = (box_min - position) / d;
    vec3 exits = mix(to_min, to_max, greaterThan(d, vec3(0.0)));
    float t = min(min(exits.x, exits.y), exits.z);
    return position + d * t - capture_position;
}

// A probe's reflection along `direction` from `position`. `grow`: the blend distance grows the
// box that is projected on (the deferred boxes); forward projects on the influence box. A probe
// without a map (too many probes) reflects the sky. One texture read whatever the case: lavapipe
// runs both sides of a branch, so a read on each side would cost two.
vec3 probe_reflection(ProbeData probe, vec3 direction, vec3 position, float mip, bool grow) {
    bool has_map = probe.position_map.w >= 0.0;
    if (has_map && frame.reflections.z > 0.5 && probe.box_max_projection.w > 0.5) {
        float margin = grow ? max(probe.box_min_blend.w, 0.0) : 0.0;
        direction = box_projected(direction, position, probe.position_map.xyz, probe.box_min_blend.xyz - margin,
                                  probe.box_max_projection.xyz + margin);
    }
    return sample_environment(has_map ? uint(probe.position_map.w) : SKY_MAP, direction, mip);
}

// The probe's data, or the sky as a probe without a map (NO_PROBE).
ProbeData probe_data(uint probe) {
    if (probe == NO_PROBE) return ProbeData(vec4(0.0), vec4(0.0), vec4(0.0, 0.0, 0.0, -1.0));
    return probes[probe];
}

// BRDF1's indirect specular (Unity's UNITY_BRDF_PBS) as the factor on the reflected radiance:
// reduced for rough surfaces, with Fresnel towards the grazing term, occluded like the ambient
// light. The same for every probe, so the deferred path blends radiance and applies it once.
vec3 indirect_specular_factor(Surface s, vec3 to_view) {
    float perceptual_roughness = 1.0 - s.smoothness;
    float roughness = perceptual_roughness * perceptual_roughness;
    float reflectivity = max(max(s.specular.r, s.specular.g), s.specular.b);
    float grazing = clamp(s.smoothness + reflectivity, 0.0, 1.0);
    float nv = clamp(dot(s.normal, to_view), 0.0, 1.0);
    float t = 1.0 - nv;
    // BRDF1: 1 / (r^2 + 1) and Fresnel to the fifth; BRDF2: Unity's polynomial reduction and
    // FresnelLerpFast (to the fourth); BRDF3: no reduction, Fresnel to the fourth.
    float surface_reduction = BRDF == 1   ? 1.0 / (roughness * roughness + 1.0)
                              : BRDF == 2 ? 1.0 - roughness * perceptual_roughness * (0.6 - 0.08 * perceptual_roughness)
                                          : 1.0;
    float t4 = t * t * t * t;
    vec3 fresnel = mix(s.specular, vec3(grazing), BRDF == 1 ? t4 * t : t4);
    return frame.reflections.x * surface_reduction * fresnel * s.occlusion;
}

// The reflected radiance of one probe (or the sky) at a surface point of the given normal and
// smoothness.
vec3 environment_radiance(vec3 normal, float smoothness, vec3 to_view, vec3 position, ProbeData probe, bool grow) {
    vec3 direction = reflect(-to_view, normal);
    return probe_reflection(probe, direction, position, environment_mip(1.0 - smoothness), grow);
}

// Forward (and the G-buffer pass under "no support"): the object's two probes blended by its
// weight (Unity's rule: the second only when the tier blends and the first has not all of it).
vec3 environment_specular(Surface s, vec3 to_view, vec3 position, uint probe0, uint probe1, float weight0) {
    if (frame.reflections.x <= 0.0) return vec3(0.0);
    vec3 radiance = environment_radiance(s.normal, s.smoothness, to_view, position, probe_data(probe0), false);
    if (frame.reflections.w > 0.5 && weight0 < 0.99999) {
        vec3 second = environment_radiance(s.normal, s.smoothness, to_view, position, probe_data(probe1), false);
        radiance = mix(second, radiance, weight0);
    }
    return radiance * indirect_specular_factor(s, to_view);
}

#endif
