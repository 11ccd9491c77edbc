#pragma once
// Writing ObjectGpu (frame_plan.hpp) fast: extraction writes one per renderable per frame, so this is
// inlined into its loop. Internal to engine/render.
#include <cstdint>
#include <type_traits>

#include <glm/mat4x4.hpp>

#include "engine/render/frame_plan.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace engine::render {

static_assert(offsetof(ObjectGpu, material) == 48 && offsetof(ObjectGpu, probe) == 52 &&
              std::is_trivially_default_constructible_v<ObjectGpu>);

// Writes every byte of *dst: the model's three affine rows, the material, no probes
// (kNoObjectProbe, weight 1). Four 16-byte stores with SSE; `streaming` makes them non-temporal,
// for extraction's sequential write of every object: the frontend does not read them back (only
// the backend's upload does), so they need not displace the data the next steps read, and the
// stores skip reading the destination lines first. Call _mm_sfence() after a streaming loop.
template <bool streaming = false>
inline void write_object_gpu(ObjectGpu* dst, const glm::mat4& model, std::uint32_t material) {
#if defined(__SSE2__)
    const float* m = &model[0][0];
    __m128 c0 = _mm_loadu_ps(m);
    __m128 c1 = _mm_loadu_ps(m + 4);
    __m128 c2 = _mm_loadu_ps(m + 8);
    __m128 c3 = _mm_loadu_ps(m + 12);
    _MM_TRANSPOSE4_PS(c0, c1, c2, c3); // columns -> rows
    float* out = &dst->model_rows[0][0];
    // material, probe[0] = probe[1] = kNoObjectProbe, probe_weight = 1.0f (0x3F800000).
    const __m128i tail = _mm_set_epi32(0x3F800000, -1, -1, static_cast<int>(material));
    if constexpr (streaming) {
        _mm_stream_ps(out, c0); // ObjectGpu is 16-byte aligned
        _mm_stream_ps(out + 4, c1);
        _mm_stream_ps(out + 8, c2);
        _mm_stream_si128(reinterpret_cast<__m128i*>(&dst->material), tail);
    } else {
        _mm_storeu_ps(out, c0);
        _mm_storeu_ps(out + 4, c1);
        _mm_storeu_ps(out + 8, c2);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(&dst->material), tail);
    }
#else
    for (int row = 0; row < 3; ++row) {
        dst->model_rows[row] = glm::vec4(model[0][row], model[1][row], model[2][row], model[3][row]);
    }
    dst->material = material;
    dst->probe[0] = dst->probe[1] = kNoObjectProbe;
    dst->probe_weight = 1.0f;
#endif
}

} // namespace engine::render
