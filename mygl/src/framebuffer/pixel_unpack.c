/*
 * pixel_unpack.c — client pixel images read through the GL_UNPACK_* state (see pixel_unpack.h).
 *
 * Each pixel is first fetched "raw": its components in client format order, each tagged with how it
 * is stored (unsigned or signed normalised integer of some width, or float).  The public row readers
 * then convert raw components to floats (GL 1.5 table 3.8) or to 8/16-bit unorm with the integer
 * rules of Mesa's util/format_utils.h (_mesa_unorm_to_unorm, _mesa_snorm_to_unorm,
 * _mesa_float_to_unorm), which is how Mesa stores client data into textures.
 */
#include "framebuffer/pixel_unpack.h"
#include "context/context.h"

#include <math.h>
#include <string.h>

#ifndef GL_HALF_FLOAT_ARB
#define GL_HALF_FLOAT_ARB 0x140B   /* ARB_half_float_pixel (glext.h) */
#endif

enum raw_kind { RAW_UNORM, RAW_SNORM, RAW_FLOAT };

struct raw_pixel {
    enum raw_kind kind;
    int n;
    int bits[4];          /* width of each integer component */
    uint32_t u[4];        /* RAW_UNORM */
    int32_t i[4];         /* RAW_SNORM */
    float f[4];           /* RAW_FLOAT */
};

/* A GL 1.2 packed type: element size, fields from the first component on, and whether the first
 * component sits in the most significant bits (plain) or the least (REV). */
struct packed_layout {
    GLenum type;
    int size;
    int nfields;
    int bits[4];
    bool rev;
};

static const struct packed_layout packed_layouts[] = {
    { GL_UNSIGNED_BYTE_3_3_2,           1, 3, { 3, 3, 2, 0 },     false },
    { GL_UNSIGNED_BYTE_2_3_3_REV,       1, 3, { 3, 3, 2, 0 },     true },
    { GL_UNSIGNED_SHORT_5_6_5,          2, 3, { 5, 6, 5, 0 },     false },
    { GL_UNSIGNED_SHORT_5_6_5_REV,      2, 3, { 5, 6, 5, 0 },     true },
    { GL_UNSIGNED_SHORT_4_4_4_4,        2, 4, { 4, 4, 4, 4 },     false },
    { GL_UNSIGNED_SHORT_4_4_4_4_REV,    2, 4, { 4, 4, 4, 4 },     true },
    { GL_UNSIGNED_SHORT_5_5_5_1,        2, 4, { 5, 5, 5, 1 },     false },
    { GL_UNSIGNED_SHORT_1_5_5_5_REV,    2, 4, { 5, 5, 5, 1 },     true },
    { GL_UNSIGNED_INT_8_8_8_8,          4, 4, { 8, 8, 8, 8 },     false },
    { GL_UNSIGNED_INT_8_8_8_8_REV,      4, 4, { 8, 8, 8, 8 },     true },
    { GL_UNSIGNED_INT_10_10_10_2,       4, 4, { 10, 10, 10, 2 },  false },
    { GL_UNSIGNED_INT_2_10_10_10_REV,   4, 4, { 10, 10, 10, 2 },  true },
};

static const struct packed_layout *packed_layout(GLenum type)
{
    for (size_t k = 0; k < sizeof(packed_layouts) / sizeof(packed_layouts[0]); k++)
        if (packed_layouts[k].type == type)
            return &packed_layouts[k];
    return NULL;
}

int pixel_format_components(GLenum format)
{
    switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX:
        return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
    }
}

bool pixel_format_is_color(GLenum format)
{
    return pixel_format_components(format) > 0 && format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX;
}

static int type_size(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT_ARB: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    default: {
        const struct packed_layout *p = packed_layout(type);
        return p ? p->size : 0;
    }
    }
}

GLenum pixel_unpack_check(GLenum format, GLenum type)
{
    if (type != GL_BITMAP && type_size(type) == 0)
        return GL_INVALID_ENUM;
    if (pixel_format_components(format) == 0)
        return GL_INVALID_ENUM;
    if (type == GL_BITMAP)
        return format == GL_STENCIL_INDEX ? GL_NO_ERROR : GL_INVALID_ENUM;
    const struct packed_layout *p = packed_layout(type);
    if (p) {
        if (p->nfields == 3 && format != GL_RGB)
            return GL_INVALID_OPERATION;
        if (p->nfields == 4 && format != GL_RGBA && format != GL_BGRA)
            return GL_INVALID_OPERATION;
    }
    return GL_NO_ERROR;
}

GLenum pixel_unpack_init(struct pixel_unpack *u, const struct pixel_store *store, int width, int height,
                         GLenum format, GLenum type, const void *pixels)
{
    const GLenum err = pixel_unpack_check(format, type);
    if (err != GL_NO_ERROR)
        return err;
    if (width < 0 || height < 0)
        return GL_INVALID_VALUE;
    memset(u, 0, sizeof(*u));
    u->width = width;
    u->height = height;
    u->format = format;
    u->type = type;
    u->components = pixel_format_components(format);
    u->packed = packed_layout(type) != NULL;
    u->swap_bytes = store->swap_bytes;
    u->lsb_first = store->lsb_first;
    const size_t a = (size_t)store->alignment;
    const size_t l = (size_t)(store->row_length > 0 ? store->row_length : width);
    const GLubyte *base = pixels;
    if (type == GL_BITMAP) {
        u->element_size = 0;
        u->row_stride = ((l + 7) / 8 + a - 1) / a * a;
        u->bit_offset = store->skip_pixels;
        u->first = base ? base + (size_t)store->skip_rows * u->row_stride : NULL;
        return GL_NO_ERROR;
    }
    u->element_size = type_size(type);
    const size_t pixel_bytes = (size_t)u->element_size * (u->packed ? 1 : (size_t)u->components);
    /* GL 1.5 §3.6.4: k = n*l when s >= a, else (a/s)*ceil(s*n*l/a); in bytes both are s*n*l rounded
     * up to a multiple of a. */
    u->row_stride = (pixel_bytes * l + a - 1) / a * a;
    u->first = base ? base + (size_t)store->skip_rows * u->row_stride + (size_t)store->skip_pixels * pixel_bytes
                    : NULL;
    return GL_NO_ERROR;
}

size_t pixel_unpack_extent(const struct pixel_unpack *u)
{
    if (u->width == 0 || u->height == 0)
        return 0;
    size_t last;
    if (u->type == GL_BITMAP)
        last = ((size_t)u->bit_offset + (size_t)u->width + 7) / 8;
    else
        last = (size_t)u->width * (size_t)u->element_size * (u->packed ? 1 : (size_t)u->components);
    return (size_t)(u->height - 1) * u->row_stride + last;
}

/* ---- raw fetch ------------------------------------------------------------------------------- */

static uint32_t load_element(const GLubyte *p, int size, bool swap)
{
    GLubyte b[4];
    memcpy(b, p, (size_t)size);
    if (swap) {
        for (int k = 0; k < size / 2; k++) {
            const GLubyte t = b[k];
            b[k] = b[size - 1 - k];
            b[size - 1 - k] = t;
        }
    }
    switch (size) {
    case 1: return b[0];
    case 2: { uint16_t v; memcpy(&v, b, 2); return v; }
    default: { uint32_t v; memcpy(&v, b, 4); return v; }
    }
}

static float half_to_float(uint16_t h)
{
    const uint32_t sign = (uint32_t)(h >> 15) << 31;
    const int e = (h >> 10) & 31;
    const uint32_t m = h & 1023;
    uint32_t bits;
    if (e == 0) {
        if (m == 0) {
            bits = sign;
        } else {
            float f = (float)m * (1.0f / 16777216.0f);   /* m * 2^-24 */
            memcpy(&bits, &f, 4);
            bits |= sign;
        }
    } else if (e == 31) {
        bits = sign | 0x7f800000u | (m << 13);
    } else {
        bits = sign | ((uint32_t)(e - 15 + 127) << 23) | (m << 13);
    }
    float f;
    memcpy(&f, &bits, 4);
    return f;
}

static void fetch_raw(const struct pixel_unpack *u, const GLubyte *row, int x, struct raw_pixel *r)
{
    r->n = u->components;
    const struct packed_layout *p = u->packed ? packed_layout(u->type) : NULL;
    if (p) {
        const uint32_t v = load_element(row + (size_t)x * (size_t)p->size, p->size, u->swap_bytes);
        const int total = p->size * 8;
        int shift = p->rev ? 0 : total;
        r->kind = RAW_UNORM;
        for (int k = 0; k < p->nfields; k++) {
            const int bits = p->bits[k];
            if (!p->rev)
                shift -= bits;
            r->bits[k] = bits;
            r->u[k] = (v >> shift) & ((1u << bits) - 1u);
            if (p->rev)
                shift += bits;
        }
        return;
    }
    const int s = u->element_size;
    const GLubyte *px = row + (size_t)x * (size_t)s * (size_t)u->components;
    for (int k = 0; k < u->components; k++) {
        const uint32_t v = load_element(px + (size_t)k * (size_t)s, s, u->swap_bytes);
        switch (u->type) {
        case GL_UNSIGNED_BYTE:  r->kind = RAW_UNORM; r->bits[k] = 8;  r->u[k] = v; break;
        case GL_UNSIGNED_SHORT: r->kind = RAW_UNORM; r->bits[k] = 16; r->u[k] = v; break;
        case GL_UNSIGNED_INT:   r->kind = RAW_UNORM; r->bits[k] = 32; r->u[k] = v; break;
        case GL_BYTE:           r->kind = RAW_SNORM; r->bits[k] = 8;  r->i[k] = (int8_t)v; break;
        case GL_SHORT:          r->kind = RAW_SNORM; r->bits[k] = 16; r->i[k] = (int16_t)v; break;
        case GL_INT:            r->kind = RAW_SNORM; r->bits[k] = 32; r->i[k] = (int32_t)v; break;
        case GL_HALF_FLOAT_ARB:     r->kind = RAW_FLOAT; r->f[k] = half_to_float((uint16_t)v); break;
        default:                r->kind = RAW_FLOAT; memcpy(&r->f[k], &v, 4); break;   /* GL_FLOAT */
        }
    }
}

static const GLubyte *row_pointer(const struct pixel_unpack *u, int row)
{
    return u->first + (size_t)row * u->row_stride;
}

/* ---- conversions --------------------------------------------------------------------------- */

/* GL 1.5 table 3.8. */
static float raw_to_float(const struct raw_pixel *r, int k)
{
    switch (r->kind) {
    case RAW_UNORM:
        switch (r->bits[k]) {
        case 8:  return (float)r->u[k] / 255.0f;
        case 16: return (float)r->u[k] * (1.0f / 65535.0f);
        case 32: return (float)((double)r->u[k] / 4294967295.0);
        default: return (float)r->u[k] / (float)((1u << r->bits[k]) - 1u);
        }
    case RAW_SNORM:
        switch (r->bits[k]) {
        case 8:  return (2.0f * (float)r->i[k] + 1.0f) * (1.0f / 255.0f);
        case 16: return (2.0f * (float)r->i[k] + 1.0f) * (1.0f / 65535.0f);
        default: return (float)((2.0 * (double)r->i[k] + 1.0) / 4294967295.0);
        }
    default:
        return r->f[k];
    }
}

static uint32_t max_uint(int bits)
{
    return bits >= 32 ? 0xffffffffu : (1u << bits) - 1u;
}

/* _mesa_unorm_to_unorm: widen by replication (EXTEND_NORMALIZED_INT), narrow with rounding. */
static uint32_t unorm_to_unorm(uint32_t x, int src_bits, int dst_bits)
{
    if (src_bits < dst_bits) {
        uint32_t v = x * (max_uint(dst_bits) / max_uint(src_bits));
        if (dst_bits % src_bits)
            v += x >> (src_bits - dst_bits % src_bits);
        return v;
    }
    if (src_bits > dst_bits) {
        const uint64_t half = ((uint64_t)1 << (src_bits - 1)) - 1;
        return (uint32_t)(((uint64_t)x * max_uint(dst_bits) + half) / max_uint(src_bits));
    }
    return x;
}

/* _mesa_float_to_unorm: clamp, then round to nearest even. */
static uint32_t float_to_unorm(float f, int bits)
{
    if (f < 0.0f)
        return 0;
    if (f > 1.0f)
        return max_uint(bits);
    if (f != f)
        return 0;
    return (uint32_t)lrintf(f * (float)max_uint(bits));
}

static uint32_t raw_to_unorm(const struct raw_pixel *r, int k, int bits)
{
    switch (r->kind) {
    case RAW_UNORM:
        return unorm_to_unorm(r->u[k], r->bits[k], bits);
    case RAW_SNORM:   /* _mesa_snorm_to_unorm */
        return r->i[k] < 0 ? 0 : unorm_to_unorm((uint32_t)r->i[k], r->bits[k] - 1, bits);
    default:
        return float_to_unorm(r->f[k], bits);
    }
}

/* Where each client component goes in RGBA; 4 means luminance (R, G and B). */
static void format_targets(GLenum format, int t[4])
{
    switch (format) {
    case GL_RED:             t[0] = 0; break;
    case GL_GREEN:           t[0] = 1; break;
    case GL_BLUE:            t[0] = 2; break;
    case GL_ALPHA:           t[0] = 3; break;
    case GL_LUMINANCE:       t[0] = 4; break;
    case GL_LUMINANCE_ALPHA: t[0] = 4; t[1] = 3; break;
    case GL_RGB:             t[0] = 0; t[1] = 1; t[2] = 2; break;
    case GL_BGR:             t[0] = 2; t[1] = 1; t[2] = 0; break;
    case GL_RGBA:            t[0] = 0; t[1] = 1; t[2] = 2; t[3] = 3; break;
    case GL_BGRA:            t[0] = 2; t[1] = 1; t[2] = 0; t[3] = 3; break;
    default:                 t[0] = 0; break;
    }
}

void pixel_unpack_row_rgba(const struct pixel_unpack *u, int row, float *rgba)
{
    int t[4] = { 0, 0, 0, 0 };
    format_targets(u->format, t);
    const GLubyte *src = row_pointer(u, row);
    for (int x = 0; x < u->width; x++) {
        struct raw_pixel r;
        fetch_raw(u, src, x, &r);
        float *o = rgba + 4 * x;
        o[0] = o[1] = o[2] = 0.0f;
        o[3] = 1.0f;
        for (int k = 0; k < r.n; k++) {
            const float v = raw_to_float(&r, k);
            if (t[k] == 4)
                o[0] = o[1] = o[2] = v;
            else
                o[t[k]] = v;
        }
    }
}

static void row_unorm(const struct pixel_unpack *u, int row, int bits, uint32_t *out)
{
    int t[4] = { 0, 0, 0, 0 };
    format_targets(u->format, t);
    const GLubyte *src = row_pointer(u, row);
    for (int x = 0; x < u->width; x++) {
        struct raw_pixel r;
        fetch_raw(u, src, x, &r);
        uint32_t *o = out + 4 * x;
        o[0] = o[1] = o[2] = 0;
        o[3] = max_uint(bits);
        for (int k = 0; k < r.n; k++) {
            const uint32_t v = raw_to_unorm(&r, k, bits);
            if (t[k] == 4)
                o[0] = o[1] = o[2] = v;
            else
                o[t[k]] = v;
        }
    }
}

void pixel_unpack_row_rgba8(const struct pixel_unpack *u, int row, GLubyte *rgba)
{
    uint32_t tmp[4 * 64];
    for (int x0 = 0; x0 < u->width; x0 += 64) {
        struct pixel_unpack part = *u;
        part.width = u->width - x0 < 64 ? u->width - x0 : 64;
        const size_t px_bytes = (size_t)u->element_size * (u->packed ? 1 : (size_t)u->components);
        part.first = u->first + (size_t)x0 * px_bytes;
        row_unorm(&part, row, 8, tmp);
        for (int i = 0; i < 4 * part.width; i++)
            rgba[4 * x0 + i] = (GLubyte)tmp[i];
    }
}

void pixel_unpack_row_rgba16(const struct pixel_unpack *u, int row, GLushort *rgba)
{
    uint32_t tmp[4 * 64];
    for (int x0 = 0; x0 < u->width; x0 += 64) {
        struct pixel_unpack part = *u;
        part.width = u->width - x0 < 64 ? u->width - x0 : 64;
        const size_t px_bytes = (size_t)u->element_size * (u->packed ? 1 : (size_t)u->components);
        part.first = u->first + (size_t)x0 * px_bytes;
        row_unorm(&part, row, 16, tmp);
        for (int i = 0; i < 4 * part.width; i++)
            rgba[4 * x0 + i] = (GLushort)tmp[i];
    }
}

const GLubyte *pixel_unpack_row_bytes(const struct pixel_unpack *u, int row)
{
    if (u->type != GL_UNSIGNED_BYTE)
        return NULL;
    return row_pointer(u, row);
}

void pixel_unpack_row_depth(const struct pixel_unpack *u, int row, float *depth)
{
    const GLubyte *src = row_pointer(u, row);
    for (int x = 0; x < u->width; x++) {
        struct raw_pixel r;
        fetch_raw(u, src, x, &r);
        const float d = raw_to_float(&r, 0);
        depth[x] = d < 0.0f ? 0.0f : (d > 1.0f ? 1.0f : d);
    }
}

void pixel_unpack_row_index(const struct pixel_unpack *u, int row, GLuint *index)
{
    const GLubyte *src = row_pointer(u, row);
    if (u->type == GL_BITMAP) {
        for (int x = 0; x < u->width; x++) {
            const int bit = u->bit_offset + x;
            const GLubyte byte = src[bit / 8];
            const int b = bit % 8;
            index[x] = (byte >> (u->lsb_first ? b : 7 - b)) & 1u;
        }
        return;
    }
    for (int x = 0; x < u->width; x++) {
        struct raw_pixel r;
        fetch_raw(u, src, x, &r);
        switch (r.kind) {
        case RAW_UNORM: index[x] = r.u[0]; break;
        case RAW_SNORM: index[x] = (GLuint)r.i[0]; break;
        default: {
            const float f = r.f[0];
            index[x] = (f > -2147483648.0f && f < 2147483648.0f) ? (GLuint)(GLint)f : 0u;
            break;
        }
        }
    }
}
