// The one BRDF and light falloff, shared by the forward passes and the deferred light passes:
// using the same functions is what makes both paths give the same image.
// Follows Unity's BRDF1 conventions: light colour is not divided by pi for diffuse, the specular
// term is multiplied by pi, metallic workflow with a dielectric specular of 0.04 (linear).
#ifndef LIGHTING_GLSL
#define LIGHTING_GLSL

const float PI = 3.14159265359;
const vec3 DIELECTRIC_SPECULAR = vec3(0.04);

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// The Standard shader's quality (the tier's setting): 1 BRDF1 (GGX, Smith visibility), 2 BRDF2
// (the mobile GGX approximation), 3 BRDF3 (normalized Phong on the reflection vector, no
// Fresnel on direct light). A pipeline constant, the same id in every shader that lights.
layout(constant_id = SPEC_BRDF) const int BRDF = 1;

struct Surface {
    vec3 diffuse;    // albedo * (1 - reflectivity)
    vec3 specular;   // specular colour
    float smoothness;
    float occlusion;
    vec3 normal;     // world space, normalised
};

// Unity's DiffuseAndSpecularFromMetallic.
Surface surface_from_metallic(vec3 albedo, float metallic, float smoothness, float occlusion, vec3 normal) {
    Surface s;
    float one_minus_reflectivity = (1.0 - DIELECTRIC_SPECULAR.r) * (1.0 - metallic);
    s.diffuse = albedo * one_minus_reflectivity;
    s.specular = mix(DIELECTRIC_SPECULAR, albedo, metallic);
    s.smoothness = smoothness;
    s.occlusion = occlusion;
    s.normal = normal;
    return s;
}

vec3 fresnel_schlick(vec3 f0, float cos_theta) {
    float t = pow(1.0 - cos_theta, 5.0);
    return f0 + (1.0 - f0) * t;
}

// Unity's BRDF2_Unity_PBS, direct part: GGX times a joint approximation of visibility and Fresnel
// ("Optimizing PBR for Mobile", SIGGRAPH 2015), no Fresnel on the specular colour.
vec3 brdf2_direct(Surface s, vec3 to_view, vec3 to_light, vec3 radiance) {
    float perceptual_roughness = 1.0 - s.smoothness;
    float roughness = perceptual_roughness * perceptual_roughness;
    vec3 h = normalize(to_light + to_view);
    float nl = clamp(dot(s.normal, to_light), 0.0, 1.0);
    float nh = clamp(dot(s.normal, h), 0.0, 1.0);
    float lh = clamp(dot(to_light, h), 0.0, 1.0);
    float a2 = roughness * roughness;
    float d = nh * nh * (a2 - 1.0) + 1.00001;
    float specular_term = a2 / (max(0.1, lh * lh) * (roughness + 0.5) * (d * d) * 4.0);
    if (dot(s.specular, s.specular) == 0.0) specular_term = 0.0;
    return (s.diffuse + specular_term * s.specular) * radiance * nl;
}

// Unity's BRDF3_Unity_PBS, direct part: a modified normalized Blinn-Phong lobe around the
// reflection vector, which Unity reads from a lookup (unity_NHxRoughness, range 16) at
// ((r.l)^4, perceptual roughness); here its closed form, clamped to the same range.
vec3 brdf3_direct(Surface s, vec3 to_view, vec3 to_light, vec3 radiance) {
    float perceptual_roughness = 1.0 - s.smoothness;
    float m = max(perceptual_roughness * perceptual_roughness, 1e-4);
    float power = max(2.0 / (m * m) - 2.0, 1e-4); // RoughnessToSpecPower
    float nl = clamp(dot(s.normal, to_light), 0.0, 1.0);
    float rl = clamp(dot(reflect(-to_view, s.normal), to_light), 0.0, 1.0);
    float specular = min(pow(rl, power) * (power + 2.0) * 0.5, 16.0);
    return (s.diffuse + specular * s.specular) * radiance * nl;
}

// Direct light from one light: `to_light` is normalised, `radiance` is colour * intensity * attenuation.
// BRDF1 (Unity's BRDF1_Unity_PBS), or the tier's cheaper BRDF2 / BRDF3.
vec3 brdf_direct(Surface s, vec3 to_view, vec3 to_light, vec3 radiance) {
    if (BRDF == 2) return brdf2_direct(s, to_view, to_light, radiance);
    if (BRDF == 3) return brdf3_direct(s, to_view, to_light, radiance);
    float perceptual_roughness = 1.0 - s.smoothness;
    float roughness = max(perceptual_roughness * perceptual_roughness, 0.002);
    vec3 h = normalize(to_light + to_view);
    float nl = clamp(dot(s.normal, to_light), 0.0, 1.0);
    float nv = abs(dot(s.normal, to_view)) + 1e-5;
    float nh = clamp(dot(s.normal, h), 0.0, 1.0);
    float lh = clamp(dot(to_light, h), 0.0, 1.0);

    // Smith-joint GGX visibility and GGX distribution (Unity's SmithJointGGXVisibilityTerm, GGXTerm).
    float a2 = roughness * roughness;
    float lambda_v = nl * (nv * (1.0 - roughness) + roughness);
    float lambda_l = nv * (nl * (1.0 - roughness) + roughness);
    float visibility = 0.5 / (lambda_v + lambda_l + 1e-5);
    float d = nh * nh * (a2 - 1.0) + 1.0;
    float distribution = a2 / (PI * d * d + 1e-7);
    float specular_term = max(0.0, visibility * distribution * PI * nl);
    if (dot(s.specular, s.specular) == 0.0) specular_term = 0.0;

    return s.diffuse * radiance * nl + specular_term * radiance * fresnel_schlick(s.specular, lh);
}

// Range falloff that reaches exactly zero at the range: smooth, and identical in both paths.
float range_attenuation(float distance, float range) {
    float r = clamp(distance / range, 0.0, 1.0);
    float window = clamp(1.0 - r * r * r * r, 0.0, 1.0);
    return window * window / (1.0 + 25.0 * r * r);
}

// Spot cone falloff from the cosine of the angle to the axis (smooth over the outer 20%).
float spot_attenuation(float cos_angle, float cos_outer) {
    float cos_inner = mix(cos_outer, 1.0, 0.2);
    return clamp((cos_angle - cos_outer) / max(cos_inner - cos_outer, 1e-4), 0.0, 1.0);
}

// One punctual light at a world position: direction and radiance (colour * attenuation).
void punctual_light(vec4 position_range, vec4 direction_spot, vec4 color_type, vec3 world_position,
                    out vec3 to_light, out vec3 radiance) {
    int type = int(color_type.w + 0.5);
    if (type == 0) {
        to_light = -normalize(direction_spot.xyz);
        radiance = color_type.rgb;
        return;
    }
    vec3 offset = position_range.xyz - world_position;
    float distance = length(offset);
    to_light = offset / max(distance, 1e-5);
    float attenuation = range_attenuation(distance, position_range.w);
    if (type == 2) attenuation *= spot_attenuation(dot(-to_light, normalize(direction_spot.xyz)), direction_spot.w);
    radiance = color_type.rgb * attenuation;
}

#endif
