/* egl_linear_mode: the llvmpipe behaviour behind scene-runner-egl's stand-in depth buffer
 * (scenes/runner/egl_osmesa_shim.cpp, depth_stencil_sizes).
 *
 * llvmpipe (Mesa 22.3, lp_state_derived.c check_linear_rasterizer) runs its "linear" mode when the
 * framebuffer has no depth/stencil buffer and one single-sampled PIPE_TEXTURE_2D B8G8R8A8 colour
 * buffer, which an EGL pbuffer without depth is; linear mode gives the draw module a guard band
 * (draw_set_driver_clipping), so primitives are not clipped at the viewport.  OSMesa's colour buffer
 * is a PIPE_TEXTURE_RECT and never runs it.  The same primitives are drawn into a 128x128 pbuffer
 * without depth and with a Z16 depth buffer (depth test off), and the test checks:
 *   - a size-9 point whose centre lies outside the viewport: drawn without depth, dropped whole (GL's
 *     point clipping, what OSMesa does) with Z16;
 *   - a stippled line leaving the viewport: the stipple pattern differs (it restarts at the clipped
 *     end point only when the line is clipped);
 *   - a rotated LINEAR-textured quad crossing the viewport edges: some pixels differ (the clipped
 *     polygon's attribute planes);
 *   - the same quad entirely inside the viewport: identical (linear mode changes only clipping here).
 * If a later Mesa stops differing, the stand-in depth buffer may no longer be needed.
 * Exit 0: all hold; 1: one does not, or there is no llvmpipe EGL context (printed). */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { SIZE = 128, NPIX = SIZE * SIZE };

enum primitive { OUTSIDE_POINTS, STIPPLED_LINE, QUAD_CROSSING, QUAD_INSIDE, PRIMITIVE_COUNT };

static const char *const kNames[PRIMITIVE_COUNT] = {
    "size-9 points centred outside the viewport",
    "stippled line leaving the viewport",
    "rotated LINEAR-textured quad crossing the viewport edges",
    "rotated LINEAR-textured quad inside the viewport",
};

static void draw_textured_quad(float scale)
{
    static unsigned char texels[8 * 8 * 3];
    for (int i = 0; i < 8 * 8 * 3; i++)
        texels[i] = (unsigned char)(i * 37 + 11);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glRotatef(17, 0, 0, 1);
    glScalef(scale, scale, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0.03f, 0.07f); glVertex2f(-1, -1);
    glTexCoord2f(0.91f, 0.07f); glVertex2f(1, -1);
    glTexCoord2f(0.91f, 0.97f); glVertex2f(1, 1);
    glTexCoord2f(0.03f, 0.97f); glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);
}

static void draw(enum primitive p)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (p == OUTSIDE_POINTS || p == STIPPLED_LINE)
        glOrtho(0, SIZE, 0, SIZE, -1, 1);
    switch (p) {
    case OUTSIDE_POINTS:
        glPointSize(9);
        glBegin(GL_POINTS);
        glVertex2f(-0.5f, 64);
        glVertex2f(128.2f, 30);
        glEnd();
        break;
    case STIPPLED_LINE:
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(3, 0x0f0f);
        glBegin(GL_LINES);
        glVertex2f(-20.3f, 10.2f);
        glVertex2f(140.7f, 100.9f);
        glEnd();
        glDisable(GL_LINE_STIPPLE);
        break;
    case QUAD_CROSSING:
        draw_textured_quad(1.3f);
        break;
    default:
        draw_textured_quad(0.6f);
        break;
    }
}

static EGLint config_attrib(EGLDisplay d, EGLConfig config, EGLint name)
{
    EGLint value = -1;
    eglGetConfigAttrib(d, config, name, &value);
    return value;
}

/* An RGBA8 pbuffer config without stencil and with the given depth size. */
static EGLConfig find_config(EGLDisplay d, EGLint depth)
{
    const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    const EGLint wanted[][2] = {{EGL_RED_SIZE, 8},   {EGL_GREEN_SIZE, 8}, {EGL_BLUE_SIZE, 8},
                                {EGL_ALPHA_SIZE, 8}, {EGL_DEPTH_SIZE, depth}, {EGL_STENCIL_SIZE, 0}};
    EGLConfig configs[256];
    EGLint n = 0;
    if (!eglChooseConfig(d, attrs, configs, 256, &n))
        return NULL;
    for (EGLint i = 0; i < n; i++) {
        int match = 1;
        for (unsigned k = 0; k < sizeof wanted / sizeof wanted[0]; k++)
            match &= config_attrib(d, configs[i], wanted[k][0]) == wanted[k][1];
        if (match)
            return configs[i];
    }
    return NULL;
}

/* Renders p into out (RGBA); 0 when there is no llvmpipe context of that kind. */
static int render(EGLDisplay d, EGLint depth, enum primitive p, unsigned char *out)
{
    EGLConfig config = find_config(d, depth);
    if (!config)
        return 0;
    const EGLint pb[] = {EGL_WIDTH, SIZE, EGL_HEIGHT, SIZE, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(d, config, pb);
    EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, NULL);
    int ok = surface != EGL_NO_SURFACE && ctx != EGL_NO_CONTEXT && eglMakeCurrent(d, surface, surface, ctx);
    if (ok) {
        const char *renderer = (const char *)glGetString(GL_RENDERER);
        ok = renderer && strstr(renderer, "llvmpipe");
    }
    if (ok) {
        draw(p);
        glFinish();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, out);
    }
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (ctx != EGL_NO_CONTEXT)
        eglDestroyContext(d, ctx);
    if (surface != EGL_NO_SURFACE)
        eglDestroySurface(d, surface);
    return ok;
}

static int count_differing(const unsigned char *a, const unsigned char *b)
{
    int n = 0;
    for (int i = 0; i < NPIX; i++)
        n += memcmp(a + i * 4, b + i * 4, 4) != 0;
    return n;
}

static int count_lit(const unsigned char *img)
{
    int n = 0;
    for (int i = 0; i < NPIX; i++)
        n += (img[i * 4] | img[i * 4 + 1] | img[i * 4 + 2]) != 0;
    return n;
}

int main(void)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLDisplay d = get_platform_display
                       ? get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL)
                       : EGL_NO_DISPLAY;
    EGLint major, minor;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor) || !eglBindAPI(EGL_OPENGL_API)) {
        printf("egl_linear_mode: FAIL: no surfaceless EGL display\n");
        return 1;
    }
    static unsigned char no_depth[NPIX * 4], z16[NPIX * 4];
    int failures = 0;
    for (int p = 0; p < PRIMITIVE_COUNT; p++) {
        if (!render(d, 0, (enum primitive)p, no_depth) || !render(d, 16, (enum primitive)p, z16)) {
            printf("egl_linear_mode: FAIL: no llvmpipe pbuffer context (RGBA8, depth 0 and 16)\n");
            return 1;
        }
        const int differ = count_differing(no_depth, z16);
        int ok;
        if (p == OUTSIDE_POINTS) {
            printf("%s: %d px lit without depth, %d px with Z16\n", kNames[p], count_lit(no_depth), count_lit(z16));
            ok = count_lit(no_depth) > 0 && count_lit(z16) == 0;
        } else if (p == QUAD_INSIDE) {
            printf("%s: %d px differ (expected 0)\n", kNames[p], differ);
            ok = differ == 0 && count_lit(z16) > 0;
        } else {
            printf("%s: %d px differ between no depth and Z16 (expected some)\n", kNames[p], differ);
            ok = differ > 0;
        }
        if (!ok) {
            printf("egl_linear_mode: FAIL: %s\n", kNames[p]);
            failures++;
        }
    }
    /* The display is left to the process exit, as the scene runner leaves it: eglTerminate unloads the
     * dri driver, and LeakSanitizer can then no longer name the module of Mesa's own leaks, so
     * tests/lsan.supp (swrast_dri.so, libEGL_mesa.so) no longer matches them. */
    return failures ? 1 : 0;
}
