/* bitmap_unpack.c — addressing of GL_BITMAP images under a pixel-store state (GL 1.5 §3.6.4). */
#include "pixel/bitmap_unpack.h"
#include "context/context.h"

static size_t row_bytes(const struct pixel_store *ps, int width)
{
    const size_t len = (size_t)(ps->row_length > 0 ? ps->row_length : width);
    const size_t bytes = (len + 7) / 8;
    const size_t a = (size_t)ps->alignment;
    return (bytes + a - 1) / a * a;
}

static size_t bit_address(const struct pixel_store *ps, int width, int i, int j, int *shift)
{
    const size_t stride = row_bytes(ps, width);
    const size_t bit = (size_t)ps->skip_pixels + (size_t)i;
    const int b = (int)(bit & 7);
    *shift = ps->lsb_first ? b : 7 - b;
    return ((size_t)ps->skip_rows + (size_t)j) * stride + bit / 8;
}

bool bitmap_bit(const struct pixel_store *ps, const GLubyte *data, int width, int i, int j)
{
    int shift;
    const size_t at = bit_address(ps, width, i, j, &shift);
    return (data[at] >> shift) & 1;
}

void bitmap_set_bit(const struct pixel_store *ps, GLubyte *data, int width, int i, int j, bool on)
{
    int shift;
    const size_t at = bit_address(ps, width, i, j, &shift);
    if (on)
        data[at] = (GLubyte)(data[at] | (1u << shift));
    else
        data[at] = (GLubyte)(data[at] & ~(1u << shift));
}
