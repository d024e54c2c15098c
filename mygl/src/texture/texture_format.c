/*
 * texture_format.c — internal formats to llvmpipe's storage (llvmpipe-texture-facts §5) and the
 * store of texels: client components (unorm 8 or 16 bits) are quantised to the stored depth with
 * Mesa's _mesa_unorm_to_unorm ((v*(2^b-1) + half)/(2^s-1)), swizzled to what the sampler returns,
 * and, for formats of at most 8 bits, widened back to 8 bits by bit replication for the AoS path.
 */
#include "texture/texture_format.h"
#include "texture/texture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct format_entry {
    GLint internal;
    GLenum base;
    int r, g, b, a, l, i;
};

/* Bits as llvmpipe stores (and GL_TEXTURE_*_SIZE reports) them. */
static const struct format_entry formats[] = {
    { GL_RGBA, GL_RGBA, 8, 8, 8, 8, 0, 0 },
    { 4, GL_RGBA, 8, 8, 8, 8, 0, 0 },
    { GL_RGBA8, GL_RGBA, 8, 8, 8, 8, 0, 0 },
    { GL_RGB, GL_RGB, 8, 8, 8, 0, 0, 0 },
    { 3, GL_RGB, 8, 8, 8, 0, 0, 0 },
    { GL_RGB8, GL_RGB, 8, 8, 8, 0, 0, 0 },
    { GL_RGB5, GL_RGB, 5, 5, 5, 0, 0, 0 },
    { GL_RGB5_A1, GL_RGBA, 5, 5, 5, 1, 0, 0 },
    { GL_RGB4, GL_RGB, 4, 4, 4, 0, 0, 0 },
    { GL_RGBA4, GL_RGBA, 4, 4, 4, 4, 0, 0 },
    { GL_RGBA2, GL_RGBA, 4, 4, 4, 4, 0, 0 },
    { GL_R3_G3_B2, GL_RGB, 3, 3, 2, 0, 0, 0 },
    { GL_RGB10, GL_RGB, 10, 10, 10, 0, 0, 0 },
    { GL_RGB10_A2, GL_RGBA, 10, 10, 10, 2, 0, 0 },
    { GL_RGB12, GL_RGB, 16, 16, 16, 0, 0, 0 },
    { GL_RGB16, GL_RGB, 16, 16, 16, 0, 0, 0 },
    { GL_RGBA12, GL_RGBA, 16, 16, 16, 16, 0, 0 },
    { GL_RGBA16, GL_RGBA, 16, 16, 16, 16, 0, 0 },
    { GL_ALPHA, GL_ALPHA, 0, 0, 0, 8, 0, 0 },
    { GL_ALPHA4, GL_ALPHA, 0, 0, 0, 8, 0, 0 },
    { GL_ALPHA8, GL_ALPHA, 0, 0, 0, 8, 0, 0 },
    { GL_ALPHA12, GL_ALPHA, 0, 0, 0, 16, 0, 0 },
    { GL_ALPHA16, GL_ALPHA, 0, 0, 0, 16, 0, 0 },
    { GL_LUMINANCE, GL_LUMINANCE, 0, 0, 0, 0, 8, 0 },
    { 1, GL_LUMINANCE, 0, 0, 0, 0, 8, 0 },
    { GL_LUMINANCE4, GL_LUMINANCE, 0, 0, 0, 0, 8, 0 },
    { GL_LUMINANCE8, GL_LUMINANCE, 0, 0, 0, 0, 8, 0 },
    { GL_LUMINANCE12, GL_LUMINANCE, 0, 0, 0, 0, 16, 0 },
    { GL_LUMINANCE16, GL_LUMINANCE, 0, 0, 0, 0, 16, 0 },
    { GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0 },
    { 2, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0 },
    { GL_LUMINANCE6_ALPHA2, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0 },
    { GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0 },
    { GL_LUMINANCE4_ALPHA4, GL_LUMINANCE_ALPHA, 0, 0, 0, 4, 4, 0 },
    { GL_LUMINANCE12_ALPHA4, GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16, 0 },
    { GL_LUMINANCE12_ALPHA12, GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16, 0 },
    { GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16, 0 },
    { GL_INTENSITY, GL_INTENSITY, 0, 0, 0, 0, 0, 8 },
    { GL_INTENSITY4, GL_INTENSITY, 0, 0, 0, 0, 0, 8 },
    { GL_INTENSITY8, GL_INTENSITY, 0, 0, 0, 0, 0, 8 },
    { GL_INTENSITY12, GL_INTENSITY, 0, 0, 0, 0, 0, 16 },
    { GL_INTENSITY16, GL_INTENSITY, 0, 0, 0, 0, 0, 16 },
};

static const struct format_entry *find(GLint internal)
{
    for (size_t k = 0; k < sizeof(formats) / sizeof(formats[0]); k++)
        if (formats[k].internal == internal)
            return &formats[k];
    return NULL;
}

GLenum texture_base_of_internal(GLint internal)
{
    const struct format_entry *e = find(internal);
    return e ? e->base : 0;
}

bool texture_choose_format(GLint internal, GLenum format, GLenum type, struct texture_format *f)
{
    const struct format_entry *e = find(internal);
    if (!e)
        return false;
    f->base = e->base;
    const int bits[6] = { e->r, e->g, e->b, e->a, e->l, e->i };
    memcpy(f->bits, bits, sizeof(bits));
    /* st_choose_format first looks for a format memcpy-able from the client data when the internal
     * format is unsized and the type unsigned: GL_RGBA and GL_LUMINANCE with unsigned-short data *of
     * the same format* become 16-bit (probe p5d_us; measured: GL_LUMINANCE with GL_LUMINANCE_ALPHA or
     * GL_BGRA ushort data, and GL_ALPHA with GL_LUMINANCE_ALPHA data, stay 8-bit).  GL_ALPHA and
     * GL_LUMINANCE_ALPHA with their own ushort data are assumed to follow the rule (A16, L16A16).
     * GL_RGB, 3, 4 and the sized formats do not change. */
    if (type == GL_UNSIGNED_SHORT && (GLenum)internal == format &&
        (internal == GL_RGBA || internal == GL_LUMINANCE || internal == GL_ALPHA || internal == GL_LUMINANCE_ALPHA)) {
        for (int c = 0; c < 6; c++)
            if (f->bits[c])
                f->bits[c] = 16;
    }
    return true;
}

static uint32_t max_of(int bits)
{
    return bits >= 32 ? 0xffffffffu : (1u << bits) - 1u;
}

uint32_t texture_unorm_to_unorm(uint32_t x, int src_bits, int dst_bits)
{
    if (src_bits < dst_bits) {
        uint32_t v = x * (max_of(dst_bits) / max_of(src_bits));
        if (dst_bits % src_bits)
            v += x >> (src_bits - dst_bits % src_bits);
        return v;
    }
    if (src_bits > dst_bits) {
        const uint64_t half = ((uint64_t)1 << (src_bits - 1)) - 1;
        return (uint32_t)(((uint64_t)x * max_of(dst_bits) + half) / max_of(src_bits));
    }
    return x;
}

/* Per sampled channel: which stored depth it has (0 = constant). */
static void channel_bits(const struct texture_format *f, int cb[4], uint32_t constant[4])
{
    const int *b = f->bits;
    constant[0] = constant[1] = constant[2] = 0;
    constant[3] = 1;
    switch (f->base) {
    case GL_ALPHA:           cb[0] = cb[1] = cb[2] = 0; cb[3] = b[3]; break;
    case GL_LUMINANCE:       cb[0] = cb[1] = cb[2] = b[4]; cb[3] = 0; break;
    case GL_LUMINANCE_ALPHA: cb[0] = cb[1] = cb[2] = b[4]; cb[3] = b[3]; break;
    case GL_INTENSITY:       cb[0] = cb[1] = cb[2] = cb[3] = b[5]; break;
    case GL_RGB:             cb[0] = b[0]; cb[1] = b[1]; cb[2] = b[2]; cb[3] = 0; break;
    default:                 cb[0] = b[0]; cb[1] = b[1]; cb[2] = b[2]; cb[3] = b[3]; break;
    }
}

bool texture_image_alloc(struct texture_image *img, const struct texture_format *f, int width, int height)
{
    texture_image_clear(img);
    img->width = width;
    img->height = height;
    img->base_format = f->base;
    memcpy(img->bits, f->bits, sizeof(img->bits));
    int cb[4];
    uint32_t constant[4];
    channel_bits(f, cb, constant);
    img->wide = false;
    for (int c = 0; c < 4; c++) {
        img->max[c] = (uint16_t)(cb[c] ? max_of(cb[c]) : 1);
        if (cb[c] > 8)
            img->wide = true;
    }
    const size_t n = (size_t)width * (size_t)height;
    img->raw = calloc(n ? n * 4 : 4, sizeof(uint16_t));
    if (!img->wide)
        img->texels8 = calloc(n ? n * 4 : 4, 1);
    if (!img->raw || (!img->wide && !img->texels8)) {
        texture_image_clear(img);
        return false;
    }
    /* Constant channels (alpha of RGB and L, rgb of A) start at their constant. */
    for (size_t k = 0; k < n; k++)
        for (int c = 0; c < 4; c++)
            if (!cb[c]) {
                img->raw[4 * k + c] = (uint16_t)constant[c];
                if (img->texels8)
                    img->texels8[4 * k + c] = (uint8_t)(constant[c] * 255u);
            }
    return true;
}

static int bits_of_max(uint32_t max)
{
    int b = 0;
    while (max) {
        b++;
        max >>= 1;
    }
    return b;
}

/* _mesa_float_to_unorm: clamp, round to nearest even. */
static uint32_t float_to_unorm(float f, int bits)
{
    if (f < 0.0f)
        return 0;
    if (f > 1.0f)
        return max_of(bits);
    if (f != f)
        return 0;
    return (uint32_t)lrintf(f * (float)max_of(bits));
}

/* One client component to `bits` stored bits, through the intermediate Mesa's _mesa_format_convert
 * picks (measured with glGetTexImage and sampling, probe fmt.c):
 *   8 and 16 bits (array formats): straight from the client value (integer rules, or float RNE);
 *   fewer than 8 bits (packed formats): first to an 8-bit intermediate, then (v*max + 127)/255;
 *   10 and 12 bits (packed formats): through float, x / max_src, then RNE(f * max);
 *   but GL_RGBA unsigned-byte or float data ("direct") converts straight to the stored depth
 *   (integer rules, or float RNE), with no intermediate: measured for RGB10_A2 from RGBA bytes and
 *   RGB5 from RGBA floats. */
static uint32_t quantise(uint32_t v, int src_bits, const float *f, int bits, bool direct)
{
    if (direct || bits == 8 || bits == 16)
        return f ? float_to_unorm(*f, bits) : texture_unorm_to_unorm(v, src_bits, bits);
    if (bits < 8) {
        const uint32_t v8 = f ? float_to_unorm(*f, 8) : texture_unorm_to_unorm(v, src_bits, 8);
        return texture_unorm_to_unorm(v8, 8, bits);
    }
    const float x = f ? *f : (float)v / (src_bits == 8 ? 255.0f : 65535.0f);
    return float_to_unorm(x, bits);
}

void texture_store_row(struct texture_image *img, int x, int y, int count, const uint32_t *rgba, int src_bits,
                       const float *rgba_float, bool direct)
{
    int cb[4];
    for (int c = 0; c < 4; c++)
        cb[c] = bits_of_max(img->max[c]);
    /* Which client component feeds each sampled channel: L and I come from red (Mesa's texstore). */
    int from[4] = { 0, 1, 2, 3 };
    bool constant[4] = { false, false, false, false };
    switch (img->base_format) {
    case GL_ALPHA:           constant[0] = constant[1] = constant[2] = true; break;
    case GL_LUMINANCE:       from[1] = from[2] = 0; constant[3] = true; break;
    case GL_LUMINANCE_ALPHA: from[1] = from[2] = 0; break;
    case GL_INTENSITY:       from[1] = from[2] = from[3] = 0; break;
    case GL_RGB:             constant[3] = true; break;
    default: break;
    }
    for (int i = 0; i < count; i++) {
        const size_t k = ((size_t)y * (size_t)img->width + (size_t)(x + i)) * 4;
        for (int c = 0; c < 4; c++) {
            if (constant[c])
                continue;
            const int k4 = 4 * i + from[c];
            const uint32_t q = quantise(rgba ? rgba[k4] : 0, src_bits, rgba_float ? &rgba_float[k4] : NULL, cb[c], direct);
            img->raw[k + c] = (uint16_t)q;
            if (img->texels8)
                img->texels8[k + c] = (uint8_t)texture_unorm_to_unorm(q, cb[c], 8);
        }
    }
}
