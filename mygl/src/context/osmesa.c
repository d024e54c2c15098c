/*
 * osmesa.c — the OSMesa context API with Mesa 22.3's semantics (llvmpipe-facts §7): formats and
 * depth/stencil mapping as osmesa.c maps them, the viewport set only at the first MakeCurrent, and
 * the user's buffer written only on glFlush/glFinish after something was drawn.
 */
#include "context/context.h"
#include "framebuffer/present.h"

/* The OSMesa API is exported directly (the gl* entry points are exported by the generated wrappers). */
#define MYGL_EXPORT __attribute__((visibility("default")))

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct osmesa_context {
    struct gl_context *gl;
};

static bool format_is_known(GLenum format)
{
    switch (format) {
    case OSMESA_COLOR_INDEX:
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
    case OSMESA_BGR:
    case OSMESA_RGB_565:
        return true;
    default:
        return false;
    }
}

MYGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist)
{
    GLenum format = OSMESA_RGBA;
    int depth_bits = 0, stencil_bits = 0, accum_bits = 0;
    int major = 1, minor = 0;

    for (int i = 0; attribList && attribList[i]; i += 2) {
        const int value = attribList[i + 1];
        switch (attribList[i]) {
        case OSMESA_FORMAT:
            if (!format_is_known((GLenum)value))
                return NULL;
            format = (GLenum)value;
            break;
        case OSMESA_DEPTH_BITS:
            if (value < 0) return NULL;
            depth_bits = value;
            break;
        case OSMESA_STENCIL_BITS:
            if (value < 0) return NULL;
            stencil_bits = value;
            break;
        case OSMESA_ACCUM_BITS:
            if (value < 0) return NULL;
            accum_bits = value;
            break;
        case OSMESA_PROFILE:
            /* Only the compatibility profile exists: mygl is fixed-function GL 1.x. */
            if (value != OSMESA_COMPAT_PROFILE)
                return NULL;
            break;
        case OSMESA_CONTEXT_MAJOR_VERSION:
            if (value < 1) return NULL;
            major = value;
            break;
        case OSMESA_CONTEXT_MINOR_VERSION:
            if (value < 0) return NULL;
            minor = value;
            break;
        default:
            fprintf(stderr, "mygl: bad attribute 0x%x in OSMesaCreateContextAttribs()\n", attribList[i]);
            return NULL;
        }
    }
    /* A version above what mygl implements (1.5) cannot be provided. */
    if (major > 1 || (major == 1 && minor > 5))
        return NULL;

    struct osmesa_context *c = calloc(1, sizeof(*c));
    if (!c)
        return NULL;
    c->gl = context_create(sharelist ? sharelist->gl : NULL);
    if (!c->gl) {
        free(c);
        return NULL;
    }
    struct osmesa_binding *b = &c->gl->osmesa;
    b->handle = c;
    b->format = format;
    /* OSMesa's depth/stencil format choice: any stencil with depth gives Z24S8; stencil alone S8;
     * depth >= 24 (32 included) Z24X8; 16..23 Z16; 1..15 no depth buffer at all. */
    if (depth_bits > 0 && stencil_bits > 0) {
        b->depth_bits = 24;
        b->stencil_bits = 8;
    } else if (stencil_bits > 0) {
        b->depth_bits = 0;
        b->stencil_bits = 8;
    } else if (depth_bits >= 24) {
        b->depth_bits = 24;
    } else if (depth_bits >= 16) {
        b->depth_bits = 16;
    }
    /* accumBits > 0 gives an R16G16B16A16_SNORM accumulation buffer (llvmpipe-fragment-facts §9). */
    b->accum_bits = accum_bits > 0 ? 16 : 0;
    return c;
}

MYGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                      GLint accumBits, OSMesaContext sharelist)
{
    const int attribs[] = {
        OSMESA_FORMAT, (int)format,
        OSMESA_DEPTH_BITS, depthBits,
        OSMESA_STENCIL_BITS, stencilBits,
        OSMESA_ACCUM_BITS, accumBits,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
        0
    };
    return OSMesaCreateContextAttribs(attribs, sharelist);
}

MYGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

MYGL_EXPORT void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c)
{
    if (!c)
        return;
    if (context_current() == c->gl)
        context_set_current(NULL);
    context_destroy(c->gl);
    free(c);
}

/* The buffer storage of a (format, type) pair, as osmesa_choose_format maps it (measured with
 * tests/buffer_types): RGBA, BGRA, ARGB and RGB take GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_FLOAT,
 * RGB_565 only GL_UNSIGNED_SHORT_5_6_5; OSMESA_BGR and OSMESA_COLOR_INDEX nothing. */
static bool format_type_storage(GLenum format, GLenum type, enum fb_color_type *out)
{
    if (format == OSMESA_RGB_565) {
        *out = FB_COLOR_B5G6R5;
        return type == GL_UNSIGNED_SHORT_5_6_5;
    }
    if (format != OSMESA_RGBA && format != OSMESA_BGRA && format != OSMESA_ARGB && format != OSMESA_RGB)
        return false;
    switch (type) {
    case GL_UNSIGNED_BYTE:  *out = FB_COLOR_UNORM8; return true;
    case GL_UNSIGNED_SHORT: *out = FB_COLOR_UNORM16; return true;
    case GL_FLOAT:          *out = FB_COLOR_FLOAT32; return true;
    default:                return false;
    }
}

MYGL_EXPORT GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type,
                                             GLsizei width, GLsizei height)
{
    if (!c && !buffer) {
        struct gl_context *old = context_current();
        if (old)
            immediate_flush(old);
        context_set_current(NULL);
        return GL_TRUE;
    }
    if (!c || !buffer || width < 1 || height < 1 ||
        width > MYGL_MAX_FRAMEBUFFER_DIM || height > MYGL_MAX_FRAMEBUFFER_DIM)
        return GL_FALSE;

    struct gl_context *ctx = c->gl;
    struct osmesa_binding *b = &ctx->osmesa;
    enum fb_color_type color_type;
    if (!format_type_storage(b->format, type, &color_type)) {
        fprintf(stderr, "mygl: OSMesaMakeCurrent(): unsupported format/type (format 0x%x, type 0x%x)\n",
                b->format, type);
        return GL_FALSE;
    }

    struct gl_context *old = context_current();
    if (old)
        immediate_flush(old);

    if (ctx->fb.width != width || ctx->fb.height != height || !ctx->fb.color || ctx->fb.color_type != color_type) {
        if (!framebuffer_resize(&ctx->fb, width, height, b->depth_bits, b->stencil_bits, color_type))
            return GL_FALSE;
        if (b->accum_bits && !framebuffer_add_accum(&ctx->fb))
            return GL_FALSE;
        free(b->depth_copy);
        b->depth_copy = NULL;
        ctx->fb.no_alpha = b->format == OSMESA_RGB && color_type != FB_COLOR_UNORM8;
    }
    b->buffer = buffer;
    b->type = type;
    b->width = width;
    b->height = height;
    if (!b->made_current_once) {
        b->made_current_once = true;
        fragops_first_make_current(ctx, width, height);
        ctx->transform.viewport[0] = 0;
        ctx->transform.viewport[1] = 0;
        ctx->transform.viewport[2] = width;
        ctx->transform.viewport[3] = height;
    }
    context_set_current(ctx);
    return GL_TRUE;
}

MYGL_EXPORT OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void)
{
    /* The OSMesa handle is found from the GL context it owns. */
    struct gl_context *ctx = context_current();
    if (!ctx)
        return NULL;
    return ctx->osmesa.handle;
}

MYGL_EXPORT void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value)
{
    GET_CONTEXT(ctx);
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        if (value < 0) {
            gl_error(ctx, GL_INVALID_VALUE);
            return;
        }
        ctx->osmesa.row_length = value;
        break;
    case OSMESA_Y_UP:
        ctx->osmesa.y_up = value != 0;
        break;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
}

MYGL_EXPORT void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value)
{
    GET_CONTEXT(ctx);
    if (!value)
        return;
    const struct osmesa_binding *b = &ctx->osmesa;
    switch (pname) {
    case OSMESA_WIDTH:      *value = b->buffer ? b->width : 0; break;
    case OSMESA_HEIGHT:     *value = b->buffer ? b->height : 0; break;
    case OSMESA_FORMAT:     *value = (GLint)b->format; break;
    case OSMESA_TYPE:       *value = (GLint)b->type; break;
    case OSMESA_ROW_LENGTH: *value = b->row_length; break;
    case OSMESA_Y_UP:       *value = b->y_up; break;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: *value = MYGL_MAX_FRAMEBUFFER_DIM; break;
    default:                gl_error(ctx, GL_INVALID_ENUM); break;
    }
}

MYGL_EXPORT GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *bytesPerValue, void **buffer)
{
    if (!c || !width || !height || !bytesPerValue || !buffer)
        return GL_FALSE;
    struct gl_context *ctx = c->gl;
    if (!ctx->fb.depth) {
        *width = 0;
        *height = 0;
        *bytesPerValue = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    if (!ctx->osmesa.depth_copy) {
        if (!present_depth_copy(ctx))
            return GL_FALSE;
    }
    *width = ctx->fb.width;
    *height = ctx->fb.height;
    *bytesPerValue = ctx->fb.depth_bits == 16 ? 2 : 4;
    *buffer = ctx->osmesa.depth_copy;
    return GL_TRUE;
}

MYGL_EXPORT GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *format, void **buffer)
{
    if (!c || !width || !height || !format || !buffer)
        return GL_FALSE;
    const struct osmesa_binding *b = &c->gl->osmesa;
    if (!b->buffer) {
        *width = 0;
        *height = 0;
        *format = 0;
        *buffer = NULL;
        return GL_FALSE;
    }
    *width = b->width;
    *height = b->height;
    *format = (GLint)b->format;
    *buffer = b->buffer;
    return GL_TRUE;
}

MYGL_EXPORT void GLAPIENTRY OSMesaColorClamp(GLboolean enable)
{
    GET_CONTEXT(ctx);
    /* OSMesa maps this onto glClampColor(GL_CLAMP_FRAGMENT_COLOR, enable ? GL_TRUE : GL_FIXED_ONLY). */
    glClampColor(GL_CLAMP_FRAGMENT_COLOR, enable ? GL_TRUE : GL_FIXED_ONLY);
    (void)ctx;
}

MYGL_EXPORT void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter, GLuint enable_value)
{
    (void)osmesa;
    (void)enable_value;
    /* Mesa's post-processing filters (pp_*) are a gallium feature mygl does not have. */
    fprintf(stderr, "mygl: OSMesaPostprocess(\"%s\") is not supported; no filter is applied\n",
            filter ? filter : "(null)");
}

/* Any gl*, glu* or OSMesa* entry point this library exports, found by name. */
MYGL_EXPORT OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName)
{
    if (!funcName || (strncmp(funcName, "gl", 2) != 0 && strncmp(funcName, "OSMesa", 6) != 0))
        return NULL;
    Dl_info info;
    void *self = NULL;
    if (dladdr((void *)&OSMesaGetProcAddress, &info) && info.dli_fname)
        self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    void *sym = self ? dlsym(self, funcName) : dlsym(RTLD_DEFAULT, funcName);
    if (self)
        dlclose(self);
    OSMESAproc proc;
    memcpy(&proc, &sym, sizeof(proc));
    return proc;
}
