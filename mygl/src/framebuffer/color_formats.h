/*
 * color_formats.h — conversions between float colours and the channels of OSMesa's wide colour
 * buffers (framebuffer.h), as measured on Mesa 22.3.6 (docs/llvmpipe-measured.md, "Buffer types"):
 *   unorm16 from a fragment  RNE(clamp01(c) * 65535)          (llvmpipe's shader conversion)
 *   unorm16 from a clear     (int)(clamp01(c) * 65535 + 0.5)  (util's CPU pack: ties go up)
 *   unorm16 to float         s * (1.0f / 65535)
 *   unorm16 to unorm8        (s * 255 + 32767) / 65535
 *   5/6-bit channels         RNE(clamp01(c) * (2^n - 1)), back as v * (1.0f / (2^n - 1))
 */
#ifndef MYGL_COLOR_FORMATS_H
#define MYGL_COLOR_FORMATS_H

#include <stdint.h>

static inline float color_clamp01(float c)
{
    return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;   /* NaN gives 0 */
}

static inline uint16_t unorm16_from_fragment(float c)
{
    return (uint16_t)__builtin_lrintf(color_clamp01(c) * 65535.0f);
}

static inline uint16_t unorm16_from_clear(float c)
{
    return (uint16_t)(int)(color_clamp01(c) * 65535.0f + 0.5f);
}

static inline float unorm16_to_float(uint16_t s)
{
    return (float)s * (1.0f / 65535.0f);
}

static inline uint8_t unorm16_to_unorm8(uint16_t s)
{
    return (uint8_t)(((uint32_t)s * 255u + 32767u) / 65535u);
}

static inline uint8_t float_to_unorm8_clamped(float c)
{
    return (uint8_t)__builtin_lrintf(color_clamp01(c) * 255.0f);
}

static inline unsigned unorm_bits_from_float(float c, unsigned max)
{
    return (unsigned)__builtin_lrintf(color_clamp01(c) * (float)max);
}

/* B5G6R5: red in bits 11..15, green 5..10, blue 0..4. */
static inline uint16_t b5g6r5_pack(float r, float g, float b)
{
    return (uint16_t)((unorm_bits_from_float(r, 31) << 11) | (unorm_bits_from_float(g, 63) << 5) |
                      unorm_bits_from_float(b, 31));
}

static inline void b5g6r5_unpack(uint16_t v, float rgba[4])
{
    rgba[0] = (float)(v >> 11) * (1.0f / 31.0f);
    rgba[1] = (float)((v >> 5) & 63u) * (1.0f / 63.0f);
    rgba[2] = (float)(v & 31u) * (1.0f / 31.0f);
    rgba[3] = 1.0f;
}

#endif
