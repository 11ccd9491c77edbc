#version 460
// The frame debugger's look at a shadow map layer or a screen-space shadow layer: the stored value
// (depth, distance / range, or the shadow term) as grey, so the PNG holds it as stored.
layout(set = 0, binding = 0) uniform sampler2D source;

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

// The output encodes linear to sRGB; this undoes it, so a stored value v lands in the PNG as v.
float as_stored(float v) { return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4); }

void main() {
    out_color = vec4(vec3(as_stored(texture(source, in_ndc * 0.5 + 0.5).r)), 1.0);
}
