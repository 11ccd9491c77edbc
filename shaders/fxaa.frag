#version 460
// FXAA, the deferred path's anti-aliasing (a G-buffer has no per-sample data for MSAA): find the
// local edge from luma contrast, walk along it to both ends, and resample the colour across the
// edge by how far this pixel sits from the nearer end; plus a subpixel blend for thin features.
// The input is the LDR colour or the HDR scene colour; samples are clamped to [0, 1], so in HDR
// this is also the post pass's resolve.
layout(set = 0, binding = 0) uniform sampler2D source;

// fullscreen.vert's output, unread here but declared so the interfaces match (no validation
// performance warning about a vertex output nothing consumes).
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

const float kEdgeThreshold = 0.125;     // contrast relative to the brightest neighbour
const float kEdgeThresholdMin = 0.0312; // ignore contrast below this in dark areas
const float kSubpixelQuality = 0.75;
const int kSearchSteps = 10;
const float kStepScale[kSearchSteps] = float[](1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 4.0, 4.0, 8.0);

vec3 fetch(vec2 uv) { return clamp(textureLod(source, uv, 0.0).rgb, 0.0, 1.0); }

// Perceptual luma from linear colour (close to the luma of the sRGB-encoded colour).
float luma(vec3 linear) { return sqrt(dot(linear, vec3(0.299, 0.587, 0.114))); }
float luma_at(vec2 uv) { return luma(fetch(uv)); }

void main() {
    vec2 texel = 1.0 / vec2(textureSize(source, 0));
    vec2 uv = gl_FragCoord.xy * texel;
    vec3 centre = fetch(uv);
    float l_m = luma(centre);
    float l_n = luma_at(uv + vec2(0.0, -texel.y));
    float l_s = luma_at(uv + vec2(0.0, texel.y));
    float l_w = luma_at(uv + vec2(-texel.x, 0.0));
    float l_e = luma_at(uv + vec2(texel.x, 0.0));
    float l_min = min(l_m, min(min(l_n, l_s), min(l_w, l_e)));
    float l_max = max(l_m, max(max(l_n, l_s), max(l_w, l_e)));
    float range = l_max - l_min;
    if (range < max(kEdgeThresholdMin, l_max * kEdgeThreshold)) {
        out_color = vec4(centre, 1.0);
        return;
    }
    float l_nw = luma_at(uv + vec2(-texel.x, -texel.y));
    float l_ne = luma_at(uv + vec2(texel.x, -texel.y));
    float l_sw = luma_at(uv + vec2(-texel.x, texel.y));
    float l_se = luma_at(uv + vec2(texel.x, texel.y));

    // Which way the edge runs: compare the horizontal and vertical second differences.
    float edge_horizontal = abs(l_nw + l_ne - 2.0 * l_n) + 2.0 * abs(l_w + l_e - 2.0 * l_m) +
                            abs(l_sw + l_se - 2.0 * l_s);
    float edge_vertical = abs(l_nw + l_sw - 2.0 * l_w) + 2.0 * abs(l_n + l_s - 2.0 * l_m) +
                          abs(l_ne + l_se - 2.0 * l_e);
    bool horizontal = edge_horizontal >= edge_vertical;

    // The side of the edge with the steeper gradient, and a half step onto the edge itself.
    float l_1 = horizontal ? l_n : l_w;
    float l_2 = horizontal ? l_s : l_e;
    float gradient_1 = abs(l_1 - l_m);
    float gradient_2 = abs(l_2 - l_m);
    bool side_1 = gradient_1 >= gradient_2;
    float gradient_scaled = 0.25 * max(gradient_1, gradient_2);
    float step_length = horizontal ? texel.y : texel.x;
    float l_local = 0.5 * ((side_1 ? l_1 : l_2) + l_m);
    if (side_1) step_length = -step_length;
    vec2 on_edge = uv;
    if (horizontal) {
        on_edge.y += 0.5 * step_length;
    } else {
        on_edge.x += 0.5 * step_length;
    }

    // Walk both ways along the edge until the luma leaves the edge's average.
    vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    vec2 uv_1 = on_edge - along;
    vec2 uv_2 = on_edge + along;
    float end_1 = luma_at(uv_1) - l_local;
    float end_2 = luma_at(uv_2) - l_local;
    bool done_1 = abs(end_1) >= gradient_scaled;
    bool done_2 = abs(end_2) >= gradient_scaled;
    for (int i = 1; i < kSearchSteps && !(done_1 && done_2); ++i) {
        if (!done_1) {
            uv_1 -= along * kStepScale[i];
            end_1 = luma_at(uv_1) - l_local;
            done_1 = abs(end_1) >= gradient_scaled;
        }
        if (!done_2) {
            uv_2 += along * kStepScale[i];
            end_2 = luma_at(uv_2) - l_local;
            done_2 = abs(end_2) >= gradient_scaled;
        }
    }
    float distance_1 = horizontal ? uv.x - uv_1.x : uv.y - uv_1.y;
    float distance_2 = horizontal ? uv_2.x - uv.x : uv_2.y - uv.y;
    bool nearer_1 = distance_1 < distance_2;
    float edge_offset = 0.5 - min(distance_1, distance_2) / (distance_1 + distance_2);
    // Only blend when the nearer end's luma moves the way the centre differs from the edge average.
    bool centre_darker = l_m < l_local;
    if (((nearer_1 ? end_1 : end_2) < 0.0) == centre_darker) edge_offset = 0.0;

    float l_average = (2.0 * (l_n + l_s + l_w + l_e) + l_nw + l_ne + l_sw + l_se) / 12.0;
    float subpixel = clamp(abs(l_average - l_m) / range, 0.0, 1.0);
    subpixel = (-2.0 * subpixel + 3.0) * subpixel * subpixel;
    float offset = max(edge_offset, subpixel * subpixel * kSubpixelQuality);

    vec2 resampled = uv;
    if (horizontal) {
        resampled.y += offset * step_length;
    } else {
        resampled.x += offset * step_length;
    }
    out_color = vec4(fetch(resampled), 1.0);
}
