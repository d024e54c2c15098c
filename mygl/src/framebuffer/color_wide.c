/*
 * color_wide.c — loads and stores of the wide colour buffers, with the conversions of color_formats.h,
 * and the 8-bit view kept in fb->color.
 */
#include "framebuffer/color_wide.h"
#include "framebuffer/color_formats.h"

#include <string.h>

void color_wide_load_raw(const struct framebuffer *fb, size_t index, uint32_t raw[4])
{
    switch (fb->color_type) {
    case FB_COLOR_UNORM16: {
        const uint16_t *p = (const uint16_t *)fb->wide + index * 4;
        for (int k = 0; k < 4; k++)
            raw[k] = p[k];
        break;
    }
    case FB_COLOR_FLOAT32:
        memcpy(raw, (const float *)fb->wide + index * 4, 16);
        break;
    case FB_COLOR_B5G6R5: {
        const uint16_t v = ((const uint16_t *)fb->wide)[index];
        raw[0] = v >> 11;
        raw[1] = (v >> 5) & 63u;
        raw[2] = v & 31u;
        raw[3] = 0;
        break;
    }
    default:
        raw[0] = raw[1] = raw[2] = raw[3] = 0;
        break;
    }
}

void color_wide_load(const struct framebuffer *fb, size_t index, float rgba[4])
{
    uint32_t raw[4];
    color_wide_load_raw(fb, index, raw);
    switch (fb->color_type) {
    case FB_COLOR_UNORM16:
        for (int k = 0; k < 4; k++)
            rgba[k] = unorm16_to_float((uint16_t)raw[k]);
        break;
    case FB_COLOR_FLOAT32:
        memcpy(rgba, raw, 16);
        break;
    case FB_COLOR_B5G6R5:
        b5g6r5_unpack(((const uint16_t *)fb->wide)[index], rgba);
        break;
    default:
        rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
        break;
    }
}

/* 5/6-bit channels widen to 8 bits by replicating their top bits, as Mesa reads them back (measured). */
static void b5g6r5_view(uint16_t p, uint8_t *v)
{
    const unsigned r = p >> 11, g = (p >> 5) & 63u, b = p & 31u;
    v[0] = (uint8_t)((r << 3) | (r >> 2));
    v[1] = (uint8_t)((g << 2) | (g >> 4));
    v[2] = (uint8_t)((b << 3) | (b >> 2));
    v[3] = 255;
}

void color_wide_b5g6r5_from_view(struct framebuffer *fb, size_t index, int count, const uint8_t *live)
{
    uint16_t *p = (uint16_t *)fb->wide + index;
    uint8_t *v = fb->color + index * 4;
    for (int i = 0; i < count; i++, v += 4) {
        if (!live[i])
            continue;
        p[i] = (uint16_t)(((unsigned)(v[0] >> 3) << 11) | ((unsigned)(v[1] >> 2) << 5) | (unsigned)(v[2] >> 3));
        b5g6r5_view(p[i], v);
    }
}

static void update_view(struct framebuffer *fb, size_t index)
{
    uint8_t *v = fb->color + index * 4;
    if (fb->color_type == FB_COLOR_B5G6R5) {
        b5g6r5_view(((const uint16_t *)fb->wide)[index], v);
        return;
    }
    if (fb->color_type == FB_COLOR_UNORM16) {
        const uint16_t *p = (const uint16_t *)fb->wide + index * 4;
        for (int k = 0; k < 4; k++)
            v[k] = unorm16_to_unorm8(p[k]);
        return;
    }
    float rgba[4];
    color_wide_load(fb, index, rgba);
    for (int k = 0; k < 4; k++)
        v[k] = float_to_unorm8_clamped(rgba[k]);
}

void color_wide_store_raw(struct framebuffer *fb, size_t index, const uint32_t raw[4], const unsigned char mask[4])
{
    switch (fb->color_type) {
    case FB_COLOR_UNORM16: {
        uint16_t *p = (uint16_t *)fb->wide + index * 4;
        for (int k = 0; k < 4; k++)
            if (mask[k])
                p[k] = (uint16_t)raw[k];
        if (fb->no_alpha)
            p[3] = 65535;
        break;
    }
    case FB_COLOR_FLOAT32: {
        uint32_t *p = (uint32_t *)fb->wide + index * 4;
        for (int k = 0; k < 4; k++)
            if (mask[k])
                p[k] = raw[k];
        if (fb->no_alpha)
            p[3] = 0x3f800000u;   /* R32G32B32_FLOAT: alpha reads 1 */
        break;
    }
    case FB_COLOR_B5G6R5: {
        uint16_t *p = (uint16_t *)fb->wide + index;
        uint32_t old[4];
        color_wide_load_raw(fb, index, old);
        for (int k = 0; k < 3; k++)
            if (mask[k])
                old[k] = raw[k];
        *p = (uint16_t)((old[0] << 11) | (old[1] << 5) | old[2]);
        break;
    }
    default:
        return;
    }
    update_view(fb, index);
}

void color_wide_fragment_raw(const struct framebuffer *fb, const float rgba[4], uint32_t raw[4])
{
    switch (fb->color_type) {
    case FB_COLOR_UNORM16:
        for (int k = 0; k < 4; k++)
            raw[k] = unorm16_from_fragment(rgba[k]);
        break;
    case FB_COLOR_FLOAT32:
        memcpy(raw, rgba, 16);
        break;
    case FB_COLOR_B5G6R5:
        raw[0] = unorm_bits_from_float(rgba[0], 31);
        raw[1] = unorm_bits_from_float(rgba[1], 63);
        raw[2] = unorm_bits_from_float(rgba[2], 31);
        raw[3] = 0;
        break;
    default:
        raw[0] = raw[1] = raw[2] = raw[3] = 0;
        break;
    }
}

void color_wide_clear_raw(const struct framebuffer *fb, const float rgba[4], uint32_t raw[4])
{
    if (fb->color_type == FB_COLOR_UNORM16) {
        for (int k = 0; k < 4; k++)
            raw[k] = unorm16_from_clear(rgba[k]);
        return;
    }
    /* float buffers keep the clear colour unclamped (measured, OSMesaColorClamp on or off) */
    color_wide_fragment_raw(fb, rgba, raw);
}
