/* scene_textures.h — procedural texture images for the texturing scenes: plain C, deterministic (the
 * noise comes from scene_rand_u32 with the caller's seed).  Every function fills a caller-provided
 * buffer tightly packed (use GL_UNPACK_ALIGNMENT 1 or widths that keep rows 4-byte aligned). */
#ifndef MYGL_SCENE_TEXTURES_H
#define MYGL_SCENE_TEXTURES_H

#include "scene.h"

/* RGBA checkerboard of `cells` x `cells` squares in two colours, with a little seeded noise. */
static inline void tex_checker(GLubyte *out, int w, int h, int cells, const GLubyte a[4], const GLubyte b[4],
                               uint32_t seed)
{
    uint32_t s = seed;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const int odd = ((x * cells / w) + (y * cells / h)) & 1;
            const GLubyte *c = odd ? b : a;
            const int n = (int)(scene_rand_u32(&s) & 15) - 8;
            for (int k = 0; k < 4; k++) {
                int v = c[k] + (k < 3 ? n : 0);
                out[(y * w + x) * 4 + k] = (GLubyte)(v < 0 ? 0 : v > 255 ? 255 : v);
            }
        }
}

/* RGBA noise with `comps` components per texel (1..4), values uniform in [0, 255]. */
static inline void tex_noise(GLubyte *out, int w, int h, int comps, uint32_t seed)
{
    uint32_t s = seed;
    for (int i = 0; i < w * h * comps; i++)
        out[i] = (GLubyte)(scene_rand_u32(&s) >> 24);
}

/* A smooth RGBA pattern: red and green ramps with blue rings and an alpha ramp. */
static inline void tex_rings(GLubyte *out, int w, int h)
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const int dx = 2 * x - w, dy = 2 * y - h;
            const int r2 = (dx * dx + dy * dy) * 64 / (w * w + h * h);
            GLubyte *p = out + (y * w + x) * 4;
            p[0] = (GLubyte)(x * 255 / (w > 1 ? w - 1 : 1));
            p[1] = (GLubyte)(y * 255 / (h > 1 ? h - 1 : 1));
            p[2] = (GLubyte)((r2 & 4) ? 230 : 40);
            p[3] = (GLubyte)((x + y) * 255 / (w + h > 2 ? w + h - 2 : 1));
        }
}

/* Fill a mipmap chain level by level with a distinct flat-ish colour per level (plus noise), so the
 * chosen level is visible; uploads levels 0..log2(max(w,h)) of the bound 2D texture. */
static inline void tex_upload_level_colours(int w, int h, uint32_t seed)
{
    static const GLubyte colours[8][4] = {
        {230, 40, 40, 255}, {40, 200, 40, 255}, {40, 60, 230, 255}, {230, 220, 40, 255},
        {220, 40, 220, 255}, {40, 220, 220, 255}, {250, 250, 250, 255}, {120, 120, 120, 255},
    };
    static GLubyte buf[256 * 256 * 4];
    uint32_t s = seed;
    for (int level = 0;; level++) {
        const GLubyte *c = colours[level % 8];
        for (int i = 0; i < w * h; i++) {
            const int n = (int)(scene_rand_u32(&s) & 31) - 16;
            for (int k = 0; k < 4; k++) {
                int v = c[k] + (k < 3 ? n : 0);
                buf[i * 4 + k] = (GLubyte)(v < 0 ? 0 : v > 255 ? 255 : v);
            }
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        if (w == 1 && h == 1)
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

/* A unit quad [x0,x1]x[y0,y1] at depth z as two triangles, texcoords [s0,s1]x[t0,t1]. */
static inline void tex_quad(float x0, float y0, float x1, float y1, float z, float s0, float t0, float s1, float t1)
{
    glBegin(GL_TRIANGLES);
    glTexCoord2f(s0, t0); glVertex3f(x0, y0, z);
    glTexCoord2f(s1, t0); glVertex3f(x1, y0, z);
    glTexCoord2f(s1, t1); glVertex3f(x1, y1, z);
    glTexCoord2f(s0, t0); glVertex3f(x0, y0, z);
    glTexCoord2f(s1, t1); glVertex3f(x1, y1, z);
    glTexCoord2f(s0, t1); glVertex3f(x0, y1, z);
    glEnd();
}

#endif
