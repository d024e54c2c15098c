/* test_pixel_unpack.c — layouts, validation and conversions of pixel_unpack.c against GL 1.5 §3.6.4
 * and Mesa's integer rules. */
#include "context/context.h"
#include "framebuffer/pixel_unpack.h"

#include <stdio.h>
#include <string.h>

static int failures;
#define CHECK(cond) do { if (!(cond)) { printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond); failures++; } } while (0)

int main(void)
{
    struct pixel_store ps;
    memset(&ps, 0, sizeof(ps));
    ps.alignment = 4;

    CHECK(pixel_unpack_check(GL_RGBA, GL_UNSIGNED_BYTE) == GL_NO_ERROR);
    CHECK(pixel_unpack_check(GL_RGBA, 0x1234) == GL_INVALID_ENUM);
    CHECK(pixel_unpack_check(0x1234, GL_UNSIGNED_BYTE) == GL_INVALID_ENUM);
    CHECK(pixel_unpack_check(GL_RGBA, GL_BITMAP) == GL_INVALID_ENUM);
    CHECK(pixel_unpack_check(GL_STENCIL_INDEX, GL_BITMAP) == GL_NO_ERROR);
    CHECK(pixel_unpack_check(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5) == GL_INVALID_OPERATION);
    CHECK(pixel_unpack_check(GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4) == GL_INVALID_OPERATION);
    CHECK(pixel_unpack_check(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV) == GL_NO_ERROR);
    CHECK(pixel_unpack_check(GL_COLOR_INDEX, GL_UNSIGNED_BYTE) == GL_INVALID_ENUM);

    /* RGB ubyte, 3x2, alignment 4: rows of 9 bytes padded to 12. */
    GLubyte img[24];
    for (int i = 0; i < 24; i++) img[i] = (GLubyte)(i * 10);
    struct pixel_unpack u;
    CHECK(pixel_unpack_init(&u, &ps, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, img) == GL_NO_ERROR);
    CHECK(u.row_stride == 12);
    CHECK(pixel_unpack_extent(&u) == 21);
    GLubyte b[12];
    pixel_unpack_row_rgba8(&u, 1, b);
    CHECK(b[0] == 120 && b[1] == 130 && b[2] == 140 && b[3] == 255);
    CHECK(pixel_unpack_row_bytes(&u, 1) == img + 12);
    float f[12];
    pixel_unpack_row_rgba(&u, 0, f);
    CHECK(f[4] == 30.0f / 255.0f && f[7] == 1.0f);

    /* Skip pixels/rows and row length. */
    ps.row_length = 5; ps.skip_pixels = 1; ps.skip_rows = 1; ps.alignment = 1;
    GLubyte lum[15];
    for (int i = 0; i < 15; i++) lum[i] = (GLubyte)i;
    CHECK(pixel_unpack_init(&u, &ps, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum) == GL_NO_ERROR);
    pixel_unpack_row_rgba8(&u, 1, b);
    CHECK(b[0] == 11 && b[1] == 11 && b[2] == 11 && b[3] == 255 && b[4] == 12);
    memset(&ps, 0, sizeof(ps)); ps.alignment = 4;

    /* 5_6_5: 0xF800 is red 31 -> 255; 6-bit green 1 -> 4 (replication 1*4 + 0). */
    GLushort px565[2] = { 0xF800, 0x0020 };
    CHECK(pixel_unpack_init(&u, &ps, 2, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px565) == GL_NO_ERROR);
    pixel_unpack_row_rgba8(&u, 0, b);
    CHECK(b[0] == 255 && b[1] == 0 && b[4] == 0 && b[5] == 4);
    /* Swap bytes. */
    ps.swap_bytes = 1;
    GLushort sw[1] = { 0x00F8 };
    CHECK(pixel_unpack_init(&u, &ps, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, sw) == GL_NO_ERROR);
    pixel_unpack_row_rgba8(&u, 0, b);
    CHECK(b[0] == 255 && b[1] == 0 && b[2] == 0);
    ps.swap_bytes = 0;

    /* ushort -> 8 bits with rounding; signed byte; float. */
    GLushort us[4] = { 0, 128, 32767, 65535 };
    CHECK(pixel_unpack_init(&u, &ps, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us) == GL_NO_ERROR);
    pixel_unpack_row_rgba8(&u, 0, b);
    CHECK(b[0] == 0 && b[1] == 0 && b[2] == 127 && b[3] == 255);
    GLbyte sb[4] = { -5, 0, 64, 127 };
    CHECK(pixel_unpack_init(&u, &ps, 1, 1, GL_RGBA, GL_BYTE, sb) == GL_NO_ERROR);
    pixel_unpack_row_rgba8(&u, 0, b);
    CHECK(b[0] == 0 && b[1] == 0 && b[2] == 129 && b[3] == 255);
    GLfloat fl[4] = { -1.0f, 0.5f, 2.0f, 0.25f };
    CHECK(pixel_unpack_init(&u, &ps, 1, 1, GL_BGRA, GL_FLOAT, fl) == GL_NO_ERROR);
    pixel_unpack_row_rgba8(&u, 0, b);
    CHECK(b[2] == 0 && b[1] == 128 && b[0] == 255 && b[3] == 64);

    /* Bitmap, MSB first and LSB first, with skip pixels. */
    GLubyte bits[4] = { 0xA0, 0, 0, 0 };
    ps.skip_pixels = 1;
    CHECK(pixel_unpack_init(&u, &ps, 3, 1, GL_STENCIL_INDEX, GL_BITMAP, bits) == GL_NO_ERROR);
    GLuint idx[3];
    pixel_unpack_row_index(&u, 0, idx);
    CHECK(idx[0] == 0 && idx[1] == 1 && idx[2] == 0);
    ps.lsb_first = 1; ps.skip_pixels = 5;
    CHECK(pixel_unpack_init(&u, &ps, 3, 1, GL_STENCIL_INDEX, GL_BITMAP, bits) == GL_NO_ERROR);
    pixel_unpack_row_index(&u, 0, idx);
    CHECK(idx[0] == 1 && idx[1] == 0 && idx[2] == 1);

    if (failures == 0)
        printf("pixel_unpack: all checks passed\n");
    return failures ? 1 : 0;
}
