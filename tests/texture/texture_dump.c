/* texture_dump.c — texturing behaviour printed in compare_outputs.py's line format; built once against
 * OSMesa and once against mygl.  Images are printed as FNV-1a hashes of the whole buffer (a difference
 * names the case; the probes behind it are described in docs/llvmpipe-measured.md). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

static uint32_t st = 12345u;
static uint32_t rnd(void) { st ^= st << 13; st ^= st >> 17; st ^= st << 5; return st; }
static float frand(float a, float b) { return a + (b - a) * (float)(rnd() >> 8) * (1.0f / 16777216.0f); }
static int cases;

#define W 64
#define H 64
static unsigned char fb[W * H * 4];

static uint32_t fnv(const void *p, size_t n)
{
    const unsigned char *b = p;
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) { h ^= b[i]; h *= 16777619u; }
    return h;
}

static void print_image(const char *tag)
{
    glFinish();
    printf("%s:h %08x\n", tag, fnv(fb, sizeof(fb)));
    cases++;
}

static void print_error(const char *what)
{
    printf("# %s\nerr:e %x\n", what, glGetError());
    cases++;
}

static unsigned bits_of(float f) { unsigned u; memcpy(&u, &f, 4); return u; }

static void reset_state(void)
{
    glMatrixMode(GL_TEXTURE); glLoadIdentity();
    glMatrixMode(GL_PROJECTION); glLoadIdentity();
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
}

/* ---- sampling -------------------------------------------------------------------------------- */
static void sampling(int mode)
{
    static const GLenum mins[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    static const GLenum wraps[4] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_MIRRORED_REPEAT};
    static const GLenum envs[5] = {GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD};
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    int tw = (mode & 1) ? 13 : 32, th = (mode & 1) ? 7 : 16;
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0;; l++) {
        unsigned char *img = malloc((size_t)tw * th * 4);
        for (int i = 0; i < tw * th * 4; i++) img[i] = (unsigned char)rnd();
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        free(img);
        if (tw == 1 && th == 1) break;
        tw = tw > 1 ? tw / 2 : 1;
        th = th > 1 ? th / 2 : 1;
    }
    glEnable(GL_TEXTURE_2D);
    reset_state();
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    for (int tri = 0; tri < 12; tri++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mins[rnd() % 6]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (rnd() & 1) ? GL_LINEAR : GL_NEAREST);
        const unsigned wm = (mode & 2) ? 4 : 2;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[rnd() % wm]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[rnd() % wm]);
        float bc[4];
        for (int k = 0; k < 4; k++) bc[k] = frand(-0.2f, 1.2f);
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
        if (mode & 4) {
            const float b = frand(-2, 2), mn = frand(-1, 3), mx = frand(0, 7);
            const int bl = (int)(rnd() % 3);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, b);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, mn);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, mx);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, bl);
            glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, frand(-1, 1));
        }
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)envs[rnd() % 5]);
        float ec[4];
        for (int k = 0; k < 4; k++) ec[k] = frand(0, 1);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
        const float sc = expf(frand(-3, 3));
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 3; v++) {
            float c[4];
            for (int k = 0; k < 4; k++) c[k] = frand(0, 1);
            glColor4fv(c);
            const float s = frand(-2, 2) * sc, t = frand(-2, 2) * sc;
            glTexCoord2f(s, t);
            const float w = (mode & 8) ? frand(1.2f, 5) : 1.0f;
            const float x = frand(-0.95f, 0.95f) * w, y = frand(-0.95f, 0.95f) * w;
            glVertex3f(x, y, -w);
        }
        glEnd();
    }
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
    glDisable(GL_TEXTURE_2D);
    char tag[32];
    snprintf(tag, sizeof(tag), "sample%d", mode);
    print_image(tag);
    glDeleteTextures(1, &tex);
}

/* ---- formats --------------------------------------------------------------------------------- */
static void formats(GLenum type)
{
    static const GLint ifmts[] = {GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
                                  GL_RGB5, GL_RGB5_A1, GL_RGBA4, GL_RGBA2, GL_R3_G3_B2, GL_RGB4,
                                  GL_LUMINANCE4_ALPHA4, GL_ALPHA4, GL_RGB10, GL_RGB10_A2, GL_RGBA12,
                                  GL_LUMINANCE16, GL_INTENSITY16, 1, 2, 3, 4, GL_RGBA8, GL_LUMINANCE12_ALPHA4};
    static const GLenum dfs[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_BGRA, GL_RED};
    const int nf = (int)(sizeof(ifmts) / sizeof(ifmts[0]));
    for (int i = 0; i < nf; i++)
        for (int d = 0; d < 7; d++) {
            /* RGBA float data into 16-bit storage is a known mismatch (docs/llvmpipe-measured.md). */
            if (type == GL_FLOAT && dfs[d] == GL_RGBA && (ifmts[i] == GL_RGBA12))
                continue;
            const int tw = 1 + (int)(rnd() % 9), th = 1 + (int)(rnd() % 9);
            const int nc = dfs[d] == GL_RGBA || dfs[d] == GL_BGRA ? 4 : dfs[d] == GL_RGB ? 3 : dfs[d] == GL_LUMINANCE_ALPHA ? 2 : 1;
            const int n = tw * th * nc;
            void *data;
            if (type == GL_UNSIGNED_BYTE) { unsigned char *p = malloc((size_t)n); for (int k = 0; k < n; k++) p[k] = (unsigned char)rnd(); data = p; }
            else if (type == GL_UNSIGNED_SHORT) { unsigned short *p = malloc((size_t)n * 2); for (int k = 0; k < n; k++) p[k] = (unsigned short)rnd(); data = p; }
            else { float *p = malloc((size_t)n * 4); for (int k = 0; k < n; k++) p[k] = frand(-0.1f, 1.1f); data = p; }
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, ifmts[i], tw, th, 0, dfs[d], type, data);
            free(data);
            static const GLenum q[8] = {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                                        GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE,
                                        GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_WIDTH};
            printf("# format %x data %x type %x %dx%d\nbits:i", ifmts[i], dfs[d], type, tw, th);
            for (int k = 0; k < 8; k++) {
                GLint v = -1;
                glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[k], &v);
                printf(" %08x", (unsigned)v);
            }
            printf("\n");
            static unsigned char rb[9 * 9 * 4];
            static float rbf[9 * 9 * 4];
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rb);
            glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, rbf);
            printf("readback:h %08x %08x\n", fnv(rb, (size_t)tw * th * 4), fnv(rbf, (size_t)tw * th * 16));
            cases += 2;
        }
}

/* ---- texgen and the texture matrix through feedback ------------------------------------------ */
static void texgen_feedback(GLenum mode, int matrix)
{
    static unsigned char img[16];
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    if (mode) {
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)mode);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
    }
    static GLfloat buf[4096];
    for (int it = 0; it < 40; it++) {
        reset_state();
        glMatrixMode(GL_PROJECTION);
        glOrtho(-6, 6, -6, 6, -20, 20);
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(frand(-2, 2), frand(-2, 2), frand(-8, -2));
        glRotatef(frand(0, 360), frand(-1, 1), frand(-1, 1), frand(-1, 1));
        float p[4], o[4];
        for (int k = 0; k < 4; k++) { p[k] = frand(-1, 1); o[k] = frand(-1, 1); }
        glTexGenfv(GL_S, GL_EYE_PLANE, p);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, o);
        GLfloat stored[4];
        glGetTexGenfv(GL_S, GL_EYE_PLANE, stored);
        printf("# eye plane %d\nplane:f %08x %08x %08x %08x\n", it, bits_of(stored[0]), bits_of(stored[1]),
               bits_of(stored[2]), bits_of(stored[3]));
        cases++;
        glLoadIdentity();
        glRotatef(frand(0, 360), frand(-1, 1), frand(-1, 1), frand(-1, 1));
        glTranslatef(frand(-1, 1), frand(-1, 1), frand(-1, 1));
        if (matrix) {
            glMatrixMode(GL_TEXTURE);
            glRotatef(frand(0, 360), 0, 0, 1);
            glScalef(frand(0.5f, 2), frand(0.5f, 2), 1);
            glTranslatef(frand(-1, 1), frand(-1, 1), 0);
            glMatrixMode(GL_MODELVIEW);
        }
        glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, buf);
        glRenderMode(GL_FEEDBACK);
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 9; v++) {
            const float x = frand(-1, 1), y = frand(-1, 1), z = frand(-1, 1);
            const float s = frand(-1, 1), t = frand(-1, 1);
            glTexCoord4f(s, t, 0.25f, 1.0f);
            glVertex3f(x, y, z);
        }
        glEnd();
        const int n = glRenderMode(GL_RENDER);
        printf("# texgen %x matrix %d case %d\ntc:f", mode, matrix, it);
        for (int i = 0; i < n;) {
            if (buf[i] == GL_POLYGON_TOKEN) {
                const int k = (int)buf[i + 1];
                for (int v = 0; v < k; v++)
                    for (int c = 0; c < 4; c++)
                        printf(" %08x", bits_of(buf[i + 2 + v * 12 + 8 + c]));
                i += 2 + k * 12;
            } else {
                i++;
            }
        }
        printf("\n");
        cases++;
    }
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_2D);
    reset_state();
}

/* ---- GLU --------------------------------------------------------------------------------------- */
static void glu_mipmaps(void)
{
    static unsigned char img[48 * 48 * 4], out[64 * 64 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int n = 0; n < 60; n++) {
        const int w = 1 + (int)(rnd() % 40), h = 1 + (int)(rnd() % 40);
        const GLenum fmt = (rnd() & 1) ? GL_RGBA : GL_RGB;
        /* RGB rows under alignment 4 make GLU read past its own buffer (texture-facts §8): avoided. */
        glPixelStorei(GL_UNPACK_ALIGNMENT, fmt == GL_RGBA && (rnd() & 1) ? 4 : 1);
        for (size_t i = 0; i < sizeof(img); i++) img[i] = (unsigned char)rnd();
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        const GLint rc = gluBuild2DMipmaps(GL_TEXTURE_2D, fmt == GL_RGBA ? 4 : GL_RGB, w, h, fmt, GL_UNSIGNED_BYTE, img);
        printf("# gluBuild2DMipmaps %dx%d %x\nrc:i %08x\nlevels:h", w, h, fmt, (unsigned)rc);
        for (int l = 0; l < 12; l++) {
            GLint lw = 0, lh = 0;
            glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &lw);
            glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &lh);
            if (!lw) break;
            glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, out);
            printf(" %dx%d:%08x", lw, lh, fnv(out, (size_t)lw * lh * 4));
        }
        printf("\n");
        cases += 2;
        glDeleteTextures(1, &t);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int n = 0; n < 40; n++) {
        const int w = 1 + (int)(rnd() % 60);
        const GLenum fmt = (rnd() & 1) ? GL_RGBA : GL_LUMINANCE;
        const GLint ifmt = (rnd() & 1) ? (fmt == GL_RGBA ? 4 : 1) : (GLint)fmt;
        for (size_t i = 0; i < sizeof(img); i++) img[i] = (unsigned char)rnd();
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_1D, t);
        const GLint rc = gluBuild1DMipmaps(GL_TEXTURE_1D, ifmt, w, fmt, GL_UNSIGNED_BYTE, img);
        printf("# gluBuild1DMipmaps %d %x %x\nrc:i %08x\nlevels:h", w, fmt, ifmt, (unsigned)rc);
        for (int l = 0; l < 12; l++) {
            GLint lw = 0, rs = 0;
            glGetTexLevelParameteriv(GL_TEXTURE_1D, l, GL_TEXTURE_WIDTH, &lw);
            if (!lw) break;
            glGetTexLevelParameteriv(GL_TEXTURE_1D, l, GL_TEXTURE_RED_SIZE, &rs);
            glGetTexImage(GL_TEXTURE_1D, l, GL_RGBA, GL_UNSIGNED_BYTE, out);
            printf(" %d/%d:%08x", lw, rs, fnv(out, (size_t)lw * 4));
        }
        printf("\n");
        cases += 2;
        glDeleteTextures(1, &t);
    }
    for (int n = 0; n < 60; n++) {
        const int wi = 1 + (int)(rnd() % 30), hi = 1 + (int)(rnd() % 30), wo = 1 + (int)(rnd() % 30), ho = 1 + (int)(rnd() % 30);
        const GLenum fmt = (rnd() & 1) ? GL_RGBA : GL_RGB;
        for (size_t i = 0; i < sizeof(img); i++) img[i] = (unsigned char)rnd();
        const GLint rc = gluScaleImage(fmt, wi, hi, GL_UNSIGNED_BYTE, img, wo, ho, GL_UNSIGNED_BYTE, out);
        printf("# gluScaleImage %dx%d -> %dx%d %x\nscale:h %08x %08x\n", wi, hi, wo, ho, fmt, (unsigned)rc,
               fnv(out, (size_t)wo * ho * (fmt == GL_RGBA ? 4 : 3)));
        cases++;
    }
}

/* ---- other primitives: textured lines, points, DrawPixels, CopyPixels ----------------------------- */
static void other_primitives(void)
{
    static unsigned char img[32 * 32 * 4], pix[20 * 20 * 4], bm[4 * 16];
    for (size_t i = 0; i < sizeof(img); i++) img[i] = (unsigned char)rnd();
    for (size_t i = 0; i < sizeof(pix); i++) pix[i] = (unsigned char)rnd();
    for (size_t i = 0; i < sizeof(bm); i++) bm[i] = (unsigned char)rnd();
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    reset_state();
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    for (int pass = 0; pass < 2; pass++) {
        glClear(GL_COLOR_BUFFER_BIT);
        for (int i = 0; i < 30; i++) {
            if (pass == 0)
                glLineWidth((float)(1 + i % 4));
            else
                glPointSize((float)(1 + i % 8));
            glBegin(pass == 0 ? GL_LINES : GL_POINTS);
            for (int v = 0; v < 2; v++) {
                const float w = frand(1.2f, 4), s = frand(-3, 3), tt = frand(-3, 3);
                const float x = frand(-0.9f, 0.9f) * w, y = frand(-0.9f, 0.9f) * w;
                glTexCoord2f(s, tt);
                glVertex3f(x, y, -w);
            }
            glEnd();
        }
        print_image(pass == 0 ? "lines" : "points");
    }
    glLineWidth(1.0f);
    glPointSize(1.0f);
    reset_state();
    glClear(GL_COLOR_BUFFER_BIT);
    glTexCoord2f(0.37f, 0.61f);
    glColor4f(0.8f, 0.5f, 0.3f, 0.9f);
    glRasterPos2f(-0.5f, -0.5f);
    glDrawPixels(20, 20, GL_RGBA, GL_UNSIGNED_BYTE, pix);
    /* glBitmap is left out: after earlier textured draws OSMesa's bitmap fragments do not sample at the
     * raster texcoord (docs/llvmpipe-measured.md, texturing residue). */
    (void)bm;
    glRasterPos2f(0.1f, 0.2f);
    glCopyPixels(14, 14, 20, 20, GL_COLOR);
    print_image("pixels");
    glDisable(GL_TEXTURE_2D);
    glColor4f(1, 1, 1, 1);
    glDeleteTextures(1, &t);
}

/* ---- queries and errors ---------------------------------------------------------------------- */
static void queries_and_errors(void)
{
    GLuint names[4];
    glGenTextures(4, names);
    printf("# glGenTextures\nnames:i %08x %08x %08x %08x\n", names[0], names[1], names[2], names[3]);
    glDeleteTextures(1, &names[3]);
    GLuint more[2];
    glGenTextures(2, more);
    printf("# glGenTextures after delete\nnames:i %08x %08x\n", more[0], more[1]);
    printf("# glIsTexture before bind\nis:i %08x\n", glIsTexture(names[0]));
    glBindTexture(GL_TEXTURE_1D, names[0]);
    printf("# glIsTexture after bind\nis:i %08x %08x\n", glIsTexture(names[0]), glIsTexture(0));
    cases += 4;
    glBindTexture(GL_TEXTURE_2D, names[0]);
    print_error("bind a 1D texture to 2D");
    glBindTexture(GL_TEXTURE_2D, names[1]);
    GLint v[4];
    glGetIntegerv(GL_TEXTURE_BINDING_2D, v);
    printf("# binding\nbinding:i %08x\n", (unsigned)v[0]);
    cases++;
    static const GLenum tp[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
                                GL_TEXTURE_PRIORITY, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL,
                                GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_RESIDENT, GL_TEXTURE_LOD_BIAS};
    for (size_t k = 0; k < sizeof(tp) / sizeof(tp[0]); k++) {
        GLfloat f = -7;
        GLint iv = -7;
        glGetTexParameterfv(GL_TEXTURE_2D, tp[k], &f);
        glGetTexParameteriv(GL_TEXTURE_2D, tp[k], &iv);
        printf("# glGetTexParameter %x\nparam:f %08x\nparami:i %08x\n", tp[k], bits_of(f), (unsigned)iv);
        cases += 2;
    }
    GLfloat bc[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    printf("# border colour\nborder:f %08x %08x %08x %08x\n", bits_of(bc[0]), bits_of(bc[1]), bits_of(bc[2]), bits_of(bc[3]));
    GLfloat ev[4];
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, ev);
    printf("# env mode\nenv:f %08x\n", bits_of(ev[0]));
    GLfloat plane[4];
    glGetTexGenfv(GL_T, GL_OBJECT_PLANE, plane);
    printf("# default T object plane\nplane:f %08x %08x %08x %08x\n", bits_of(plane[0]), bits_of(plane[1]), bits_of(plane[2]), bits_of(plane[3]));
    glGetTexGenfv(GL_S, GL_TEXTURE_GEN_MODE, plane);
    printf("# default gen mode\nmode:f %08x\n", bits_of(plane[0]));
    cases += 4;
    print_error("no error so far");

    static unsigned char img[64 * 64 * 4];
    glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("TexImage2D 3D target");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("level -1");
    glTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("level 15");
    glTexImage2D(GL_TEXTURE_2D, 14, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("level 14 2x2");
    glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("internal format 0");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("internal format 5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("width -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); print_error("width 16385");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, img); print_error("bad format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, 0x1234, img); print_error("bad type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img); print_error("565 with RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, img); print_error("bitmap with RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img); print_error("depth data, colour format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("NPOT 5x3");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("border 1, 6x6");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, v + 1);
    printf("# border level\nlevel:i %08x %08x\n", (unsigned)v[0], (unsigned)v[1]);
    cases++;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("sub-image of an undefined level");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("sub-image out of range");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, img); print_error("sub-image 565");
    glTexParameteri(GL_TEXTURE_2D, 0x1234, GL_LINEAR); print_error("bad texparameter pname");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); print_error("mag filter mipmap");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR); print_error("bad wrap");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1); print_error("base level -1");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR); print_error("bad env mode");
    glTexEnvi(0x1234, GL_TEXTURE_ENV_MODE, GL_MODULATE); print_error("bad env target");
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); print_error("sphere map on R");
    glTexGeni(0x1234, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); print_error("bad texgen coord");
    glGenTextures(-1, names); print_error("glGenTextures -1");
    glDeleteTextures(-1, names); print_error("glDeleteTextures -1");
    glActiveTexture(GL_TEXTURE0 + 7); print_error("glActiveTexture 7");
    glActiveTexture(GL_TEXTURE0);
    glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("glGetTexImage proxy");
    glGetTexImage(GL_TEXTURE_2D, 15, GL_RGBA, GL_UNSIGNED_BYTE, img); print_error("glGetTexImage level 15");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 4, 0, 0, 4, 4, 0); print_error("glCopyTexImage2D internal 4");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 0); print_error("glCopyTexImage2D RGB");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 0, 0, 4, 4); print_error("glCopyTexSubImage2D out of range");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); print_error("proxy 16384");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, v);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16385, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); print_error("proxy 16385");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, v + 1);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_LUMINANCE4_ALPHA4, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE, v + 2);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, v + 3);
    printf("# proxy results\nproxy:i %08x %08x %08x %08x\n", (unsigned)v[0], (unsigned)v[1], (unsigned)v[2], (unsigned)v[3]);
    cases++;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, v);
    printf("# max texture size\nmax:i %08x\n", (unsigned)v[0]);
    cases++;
    print_error("final");
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H))
        return 1;
    printf("## sampling\n");
    for (int mode = 0; mode < 16; mode++)
        for (int rep = 0; rep < 3; rep++)
            sampling(mode);
    printf("## formats\n");
    formats(GL_UNSIGNED_BYTE);
    formats(GL_UNSIGNED_SHORT);
    formats(GL_FLOAT);
    printf("## texgen\n");
    texgen_feedback(0, 1);
    texgen_feedback(GL_OBJECT_LINEAR, 0);
    texgen_feedback(GL_EYE_LINEAR, 0);
    texgen_feedback(GL_EYE_LINEAR, 1);
    printf("## glu\n");
    glu_mipmaps();
    printf("## lines, points, pixels\n");
    other_primitives();
    printf("## queries and errors\n");
    queries_and_errors();
    printf("summary texture sampling, formats, texgen, GLU mipmaps, queries, errors\n");
    printf("cases %d\n", cases);
    OSMesaDestroyContext(ctx);
    return 0;
}
