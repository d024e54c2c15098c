// egl_osmesa_shim.cpp — the OSMesa context calls of the scene runner on EGL + llvmpipe.
//
// Display: EGL_MESA_platform_surfaceless (no window system, no GPU needed; with
// LIBGL_ALWAYS_SOFTWARE=1 Mesa picks llvmpipe).  Context: desktop OpenGL, compatibility profile (the
// default for eglBindAPI(EGL_OPENGL_API) without a profile attribute), so GL 1.x calls work.
//
// Render target, chosen with SCENE_RUNNER_EGL_TARGET:
//   pbuffer (default)  an EGL pbuffer surface: a window-system framebuffer, which st/mesa renders like
//                      OSMesa's buffer (y flipped, bottom_edge_rule 1) — the pixel-exact reference path.
//   fbo                a framebuffer object on a surfaceless context: a user FBO, not y-flipped and with
//                      bottom_edge_rule 0, so pixel centres exactly on a horizontal edge can go the other way.
//
// Depth/stencil: OSMesa's sizes, plus a stand-in Z16 buffer for a context without either, which keeps
// llvmpipe out of its linear mode (guard-band clipping) as OSMesa's buffer does (depth_stencil_sizes).
//
// The picture is read back at the runner's glFinish by a second context with default state (sharing
// objects with the scene's context), so no state the scene left behind (pixel transfer, pack state, read
// buffer) affects the readback.  OSMesa's buffer layouts (RGBA, BGRA, ARGB, RGB; bottom row first) are
// produced from that RGBA readback.
#define MYGL_EGL_SHIM_IMPLEMENTATION 1
#include "egl_osmesa_shim.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

struct osmesa_context {
    GLenum format;
    int depth, stencil, accum;
    EGLContext scene = EGL_NO_CONTEXT, reader = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    GLuint fbo = 0, color_rb = 0, depth_rb = 0, reader_fbo = 0;
    void *buffer = nullptr;
    int width = 0, height = 0;
};

namespace {

EGLDisplay g_display = EGL_NO_DISPLAY;
osmesa_context *g_current = nullptr;
bool g_use_fbo = false;

PFNGLGENFRAMEBUFFERSPROC pglGenFramebuffers;
PFNGLBINDFRAMEBUFFERPROC pglBindFramebuffer;
PFNGLGENRENDERBUFFERSPROC pglGenRenderbuffers;
PFNGLBINDRENDERBUFFERPROC pglBindRenderbuffer;
PFNGLRENDERBUFFERSTORAGEPROC pglRenderbufferStorage;
PFNGLFRAMEBUFFERRENDERBUFFERPROC pglFramebufferRenderbuffer;
PFNGLCHECKFRAMEBUFFERSTATUSPROC pglCheckFramebufferStatus;
PFNGLDELETEFRAMEBUFFERSPROC pglDeleteFramebuffers;
PFNGLDELETERENDERBUFFERSPROC pglDeleteRenderbuffers;

void shim_error(const char *what)
{
    std::fprintf(stderr, "scene-runner-egl: %s (EGL error 0x%04x)\n", what, unsigned(eglGetError()));
}

template <class T> void load(T &fn, const char *name) { fn = reinterpret_cast<T>(eglGetProcAddress(name)); }

bool init_display()
{
    if (g_display != EGL_NO_DISPLAY)
        return true;
    const char *target = std::getenv("SCENE_RUNNER_EGL_TARGET");
    g_use_fbo = target && std::strcmp(target, "fbo") == 0;
    if (target && !g_use_fbo && std::strcmp(target, "pbuffer") != 0) {
        std::fprintf(stderr, "scene-runner-egl: SCENE_RUNNER_EGL_TARGET must be pbuffer or fbo, not %s\n", target);
        return false;
    }
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) {
        shim_error("eglGetPlatformDisplayEXT is missing");
        return false;
    }
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) {
        shim_error("cannot initialise the surfaceless EGL display");
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        shim_error("eglBindAPI(EGL_OPENGL_API) failed");
        return false;
    }
    g_display = d;
    load(pglGenFramebuffers, "glGenFramebuffers");
    load(pglBindFramebuffer, "glBindFramebuffer");
    load(pglGenRenderbuffers, "glGenRenderbuffers");
    load(pglBindRenderbuffer, "glBindRenderbuffer");
    load(pglRenderbufferStorage, "glRenderbufferStorage");
    load(pglFramebufferRenderbuffer, "glFramebufferRenderbuffer");
    load(pglCheckFramebufferStatus, "glCheckFramebufferStatus");
    load(pglDeleteFramebuffers, "glDeleteFramebuffers");
    load(pglDeleteRenderbuffers, "glDeleteRenderbuffers");
    return true;
}

// OSMesa's depth/stencil choice (osmesa.c): stencil forces Z24S8; else >16 bits Z24, 1..16 Z16.
void osmesa_depth_stencil_sizes(const osmesa_context &c, int &depth, int &stencil)
{
    stencil = c.stencil > 0 ? 8 : 0;
    depth = c.depth <= 0 && !stencil ? 0 : (c.depth > 16 || stencil ? 24 : 16);
}

// The depth/stencil sizes of the EGL framebuffer: OSMesa's, except that a context without depth and
// stencil gets a stand-in Z16 buffer.  llvmpipe (lp_state_derived.c, check_linear_rasterizer) turns on
// its "linear" mode for a framebuffer with no depth/stencil buffer and one single-sampled
// PIPE_TEXTURE_2D B8G8R8A8/B8G8R8X8 colour buffer -- the EGL pbuffer -- and linear mode gives the draw
// module a guard band (draw_set_driver_clipping), so points, lines and polygons at the viewport edge
// are not clipped there.  OSMesa's colour buffer is a PIPE_TEXTURE_RECT (osmesa.c,
// osmesa_st_framebuffer_validate), so OSMesa never runs linear mode.  A bound depth buffer turns it off
// and changes nothing else while the depth test stays disabled (see egl_shim_Finish for the check).
void depth_stencil_sizes(const osmesa_context &c, int &depth, int &stencil)
{
    osmesa_depth_stencil_sizes(c, depth, stencil);
    if (!depth && !stencil)
        depth = 16;
}

// A pbuffer config with exactly 8-bit RGB, 8 or 0 alpha, and the depth/stencil sizes of depth_stencil_sizes.
EGLConfig choose_config(const osmesa_context &c, bool pbuffer)
{
    int depth, stencil;
    depth_stencil_sizes(c, depth, stencil);
    const int alpha = c.format == OSMESA_RGB ? 0 : 8;
    const EGLint attrs[] = {EGL_SURFACE_TYPE, pbuffer ? EGL_PBUFFER_BIT : 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_NONE};
    EGLint n = 0;
    eglChooseConfig(g_display, attrs, nullptr, 0, &n);
    std::vector<EGLConfig> configs(size_t(n > 0 ? n : 1));
    eglChooseConfig(g_display, attrs, configs.data(), n, &n);
    for (int i = 0; i < n; ++i) {
        EGLint r, g, b, a, d, s;
        eglGetConfigAttrib(g_display, configs[i], EGL_RED_SIZE, &r);
        eglGetConfigAttrib(g_display, configs[i], EGL_GREEN_SIZE, &g);
        eglGetConfigAttrib(g_display, configs[i], EGL_BLUE_SIZE, &b);
        eglGetConfigAttrib(g_display, configs[i], EGL_ALPHA_SIZE, &a);
        eglGetConfigAttrib(g_display, configs[i], EGL_DEPTH_SIZE, &d);
        eglGetConfigAttrib(g_display, configs[i], EGL_STENCIL_SIZE, &s);
        if (r == 8 && g == 8 && b == 8 && a == alpha && (!pbuffer || (d == depth && s == stencil)))
            return configs[i];
    }
    return nullptr;
}

bool make_fbo(osmesa_context &c)
{
    int depth, stencil;
    depth_stencil_sizes(c, depth, stencil);
    pglGenFramebuffers(1, &c.fbo);
    pglBindFramebuffer(GL_FRAMEBUFFER, c.fbo);
    pglGenRenderbuffers(1, &c.color_rb);
    pglBindRenderbuffer(GL_RENDERBUFFER, c.color_rb);
    pglRenderbufferStorage(GL_RENDERBUFFER, c.format == OSMESA_RGB ? GL_RGB8 : GL_RGBA8, c.width, c.height);
    pglFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c.color_rb);
    if (depth) {
        pglGenRenderbuffers(1, &c.depth_rb);
        pglBindRenderbuffer(GL_RENDERBUFFER, c.depth_rb);
        pglRenderbufferStorage(GL_RENDERBUFFER,
                               stencil ? GL_DEPTH24_STENCIL8 : depth == 16 ? GL_DEPTH_COMPONENT16 : GL_DEPTH_COMPONENT24,
                               c.width, c.height);
        pglFramebufferRenderbuffer(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                   GL_RENDERBUFFER, c.depth_rb);
    }
    pglBindRenderbuffer(GL_RENDERBUFFER, 0);
    if (pglCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        std::fprintf(stderr, "scene-runner-egl: incomplete framebuffer object\n");
        return false;
    }
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    return true;
}

void release(osmesa_context &c)
{
    if (c.scene != EGL_NO_CONTEXT && (c.fbo || c.color_rb || c.depth_rb) &&
        eglMakeCurrent(g_display, EGL_NO_SURFACE, EGL_NO_SURFACE, c.scene)) {
        if (c.fbo) pglDeleteFramebuffers(1, &c.fbo);
        if (c.color_rb) pglDeleteRenderbuffers(1, &c.color_rb);
        if (c.depth_rb) pglDeleteRenderbuffers(1, &c.depth_rb);
    }
    c.fbo = c.color_rb = c.depth_rb = c.reader_fbo = 0;
    eglMakeCurrent(g_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (c.reader != EGL_NO_CONTEXT) eglDestroyContext(g_display, c.reader);
    if (c.scene != EGL_NO_CONTEXT) eglDestroyContext(g_display, c.scene);
    if (c.surface != EGL_NO_SURFACE) eglDestroySurface(g_display, c.surface);
    c.reader = c.scene = EGL_NO_CONTEXT;
    c.surface = EGL_NO_SURFACE;
}

}  // namespace

extern "C" OSMesaContext egl_shim_CreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                   GLint accumBits, OSMesaContext sharelist)
{
    if (sharelist || !init_display())
        return nullptr;
    if (format != OSMESA_RGBA && format != OSMESA_BGRA && format != OSMESA_ARGB && format != OSMESA_RGB)
        return nullptr;
    auto *c = new osmesa_context;
    c->format = format;
    c->depth = depthBits;
    c->stencil = stencilBits;
    c->accum = accumBits;  // EGL configs have no accumulation buffer: glAccum cannot work here
    return c;
}

extern "C" GLboolean egl_shim_MakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width,
                                          GLsizei height)
{
    if (!ctx) {
        if (g_display != EGL_NO_DISPLAY)
            eglMakeCurrent(g_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        g_current = nullptr;
        return GL_TRUE;
    }
    osmesa_context &c = *ctx;
    if (type != GL_UNSIGNED_BYTE || width <= 0 || height <= 0 || !buffer)
        return GL_FALSE;
    if (c.scene != EGL_NO_CONTEXT && (width != c.width || height != c.height))
        release(c);  // a new size: start over
    c.buffer = buffer;
    c.width = width;
    c.height = height;
    if (c.scene == EGL_NO_CONTEXT) {
        EGLConfig config = choose_config(c, !g_use_fbo);
        if (!config) {
            std::fprintf(stderr, "scene-runner-egl: no EGL config with RGB8%s, depth %d, stencil %d\n",
                         c.format == OSMESA_RGB ? "" : "A8", c.depth, c.stencil);
            return GL_FALSE;
        }
        c.scene = eglCreateContext(g_display, config, EGL_NO_CONTEXT, nullptr);
        if (c.scene != EGL_NO_CONTEXT)
            c.reader = eglCreateContext(g_display, config, c.scene, nullptr);
        if (c.reader == EGL_NO_CONTEXT) {
            shim_error("eglCreateContext failed");
            release(c);
            return GL_FALSE;
        }
        if (!g_use_fbo) {
            const EGLint pb[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
            c.surface = eglCreatePbufferSurface(g_display, config, pb);
            if (c.surface == EGL_NO_SURFACE) {
                shim_error("eglCreatePbufferSurface failed");
                release(c);
                return GL_FALSE;
            }
        }
        if (!eglMakeCurrent(g_display, c.surface, c.surface, c.scene)) {
            shim_error("eglMakeCurrent failed");
            release(c);
            return GL_FALSE;
        }
        if (g_use_fbo && !make_fbo(c)) {
            release(c);
            return GL_FALSE;
        }
        // OSMesaMakeCurrent sets the viewport to the buffer for a new context; EGL does for a surface
        // only, so set it for the FBO.
        glViewport(0, 0, width, height);
        glScissor(0, 0, width, height);
    } else if (!eglMakeCurrent(g_display, c.surface, c.surface, c.scene)) {
        shim_error("eglMakeCurrent failed");
        return GL_FALSE;
    }
    g_current = &c;
    return GL_TRUE;
}

extern "C" void egl_shim_DestroyContext(OSMesaContext ctx)
{
    if (!ctx)
        return;
    if (g_current == ctx)
        g_current = nullptr;
    release(*ctx);
    delete ctx;
}

// glFinish, then the picture into the user buffer in the context's OSMesa layout (bottom row first).
extern "C" void egl_shim_Finish(void)
{
    glFinish();
    osmesa_context *c = g_current;
    if (!c)
        return;
    int depth, stencil;
    osmesa_depth_stencil_sizes(*c, depth, stencil);
    if (!depth && glIsEnabled(GL_DEPTH_TEST)) {
        // OSMesa skips the depth test without depth bits; here the stand-in depth buffer would take it.
        std::fprintf(stderr, "scene-runner-egl: GL_DEPTH_TEST is enabled in a context without depth bits; "
                             "the EGL stand-in depth buffer (see depth_stencil_sizes) would test it\n");
        std::exit(1);
    }
    std::vector<unsigned char> rgba(size_t(c->width) * size_t(c->height) * 4);
    if (!eglMakeCurrent(g_display, c->surface, c->surface, c->reader)) {
        shim_error("eglMakeCurrent(reader) failed");
        return;
    }
    if (g_use_fbo) {
        if (!c->reader_fbo) {
            pglGenFramebuffers(1, &c->reader_fbo);
            pglBindFramebuffer(GL_FRAMEBUFFER, c->reader_fbo);
            pglFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c->color_rb);
            glReadBuffer(GL_COLOR_ATTACHMENT0);
        }
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, c->width, c->height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glFinish();
    static const int kOrder[4][4] = {{0, 1, 2, 3}, {2, 1, 0, 3}, {3, 0, 1, 2}, {0, 1, 2, -1}};  // dst byte <- src
    const int layout = c->format == OSMESA_BGRA ? 1 : c->format == OSMESA_ARGB ? 2 : c->format == OSMESA_RGB ? 3 : 0;
    const int bytes = layout == 3 ? 3 : 4;
    auto *dst = static_cast<unsigned char *>(c->buffer);
    for (size_t i = 0, n = size_t(c->width) * size_t(c->height); i < n; ++i)
        for (int k = 0; k < bytes; ++k)
            dst[i * size_t(bytes) + size_t(k)] = rgba[i * 4 + size_t(kOrder[layout][k])];
    if (!eglMakeCurrent(g_display, c->surface, c->surface, c->scene))
        shim_error("eglMakeCurrent(scene) failed");
}
