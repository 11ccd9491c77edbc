#ifndef LDR_LIGHT_BUFFER_GLSL
#define LDR_LIGHT_BUFFER_GLSL
// The LDR light buffer (RT3, A2B10G10R10 unorm) holds exp2(-light): the G-buffer pass writes the
// ambient + emission that way, each light pass multiplies its own exp2(-light) in, and the final
// pass decodes -log2 (engine/vulkan/README.md, "Unity's deferred path: the facts we follow").

// exp2(-light), rounded to the buffer's nearest 10-bit code here and aimed a quarter code below it.
// Vulkan lets a driver convert a float to either neighbouring code (nearest is only recommended)
// and lavapipe rounds up; near 1, where dark surfaces sit, one code is 2-3/255 of the decoded
// output, and a bias in every light's factor adds up. Aimed like this, rounding to nearest and
// rounding up both store the nearest code.
vec3 ldr_light_encode(vec3 light) {
    vec3 code = round(exp2(-light) * 1023.0);
    return (code - 0.25) / 1023.0;
}

// The light the buffer holds; the smallest 10-bit step already decodes past 1, where the 8-bit
// output clamps.
vec3 ldr_light_decode(vec3 stored) { return -log2(max(stored, vec3(1.0 / 4096.0))); }

#endif
