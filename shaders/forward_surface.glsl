// What the forward fragment shaders share: the material's surface at this fragment, and the
// output for the material's rendering mode (Unity's Standard shader: fade multiplies everything by
// alpha through the blend; transparent premultiplies only the diffuse, so highlights stay).
#ifndef FORWARD_SURFACE_GLSL
#define FORWARD_SURFACE_GLSL

const uint MODE_OPAQUE = 0u;
const uint MODE_CUTOUT = 1u;
const uint MODE_FADE = 2u;
const uint MODE_TRANSPARENT = 3u;

Surface forward_surface(MaterialData material, vec3 world_normal, out float alpha) {
    alpha = material.albedo.a;
    if (material.mode == MODE_CUTOUT && alpha < material.alpha_cutoff) discard;
    Surface s = surface_from_metallic(material.albedo.rgb, material.metallic, material.smoothness, 1.0,
                                      normalize(world_normal));
    if (material.mode == MODE_TRANSPARENT) s.diffuse *= alpha;
    return s;
}

vec4 forward_output(MaterialData material, vec3 color, float alpha) {
    if (material.mode == MODE_FADE || material.mode == MODE_TRANSPARENT) return vec4(color, alpha);
    return vec4(color, 1.0);
}

#endif
