/* glut_png.c — a minimal PNG writer (8-bit RGBA, no filtering, zlib stream of stored deflate blocks), so
 * that libmyglut needs no image library.  Readers (OpenImageIO, libpng) accept stored blocks. */
#include "glut_internal.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t crc_table[256];

static void crc_init(void)
{
    for (uint32_t n = 0; n < 256; n++) {
        uint32_t c = n;
        for (int k = 0; k < 8; k++)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        crc_table[n] = c;
    }
}

static uint32_t crc_update(uint32_t crc, const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        crc = crc_table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
    return crc;
}

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static int write_chunk(FILE *f, const char type[4], const unsigned char *data, size_t len)
{
    unsigned char head[8];
    put32(head, (uint32_t)len);
    memcpy(head + 4, type, 4);
    uint32_t crc = crc_update(0xFFFFFFFFu, head + 4, 4);
    crc = crc_update(crc, data, len) ^ 0xFFFFFFFFu;
    unsigned char tail[4];
    put32(tail, crc);
    return fwrite(head, 1, 8, f) == 8 && (len == 0 || fwrite(data, 1, len, f) == len) &&
           fwrite(tail, 1, 4, f) == 4 ? 0 : -1;
}

int myglut_write_png(const char *path, const unsigned char *rgba, int w, int h)
{
    static int crc_ready;
    if (!crc_ready) {
        crc_init();
        crc_ready = 1;
    }
    size_t row = (size_t)w * 4 + 1;
    size_t raw_len = row * (size_t)h;
    unsigned char *raw = malloc(raw_len ? raw_len : 1);
    size_t blocks = raw_len / 65535 + 1;
    size_t z_len = 2 + raw_len + blocks * 5 + 4;
    unsigned char *z = malloc(z_len);
    if (!raw || !z) {
        free(raw);
        free(z);
        return -1;
    }
    for (int y = 0; y < h; y++) { /* PNG rows top first; the buffer's row 0 is the bottom one */
        unsigned char *dst = raw + row * (size_t)y;
        dst[0] = 0;
        memcpy(dst + 1, rgba + (size_t)(h - 1 - y) * (size_t)w * 4, (size_t)w * 4);
    }
    size_t o = 0;
    z[o++] = 0x78;
    z[o++] = 0x01;
    size_t left = raw_len, pos = 0;
    do {
        size_t n = left > 65535 ? 65535 : left;
        z[o++] = left == n ? 1 : 0; /* BFINAL on the last block, BTYPE 00 (stored) */
        z[o++] = (unsigned char)n;
        z[o++] = (unsigned char)(n >> 8);
        z[o++] = (unsigned char)~n;
        z[o++] = (unsigned char)(~n >> 8);
        memcpy(z + o, raw + pos, n);
        o += n;
        pos += n;
        left -= n;
    } while (left);
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < raw_len; i++) {
        a = (a + raw[i]) % 65521u;
        b = (b + a) % 65521u;
    }
    put32(z + o, (b << 16) | a);
    o += 4;

    unsigned char ihdr[13];
    put32(ihdr, (uint32_t)w);
    put32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8;  /* bit depth */
    ihdr[9] = 6;  /* colour type RGBA */
    ihdr[10] = 0; /* deflate */
    ihdr[11] = 0; /* adaptive filtering (every row uses filter 0) */
    ihdr[12] = 0; /* no interlace */
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    FILE *f = fopen(path, "wb");
    int rc = -1;
    if (f) {
        rc = fwrite(sig, 1, 8, f) == 8 ? 0 : -1;
        if (!rc) rc = write_chunk(f, "IHDR", ihdr, sizeof ihdr);
        if (!rc) rc = write_chunk(f, "IDAT", z, o);
        if (!rc) rc = write_chunk(f, "IEND", NULL, 0);
        if (fclose(f) != 0)
            rc = -1;
    }
    free(raw);
    free(z);
    return rc;
}
