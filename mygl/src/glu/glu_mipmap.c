/*
 * glu_mipmap.c — gluBuild1DMipmaps, gluBuild2DMipmaps, gluScaleImage, producing the levels Mesa's
 * GLU 9.0.2 (src/libutil/mipmap.c) produces (llvmpipe-texture-facts §8).  The algorithms are
 * re-implemented from that description; they call the GL exactly as GLU does, in the same order and
 * with the same pixel-store changes, so GL-side effects (GLU's UNPACK_ALIGNMENT bug included) follow.
 *
 *   size      each dimension to a power of two by its top two bits ("11..." rounds up), then halved
 *             while a proxy texture of level 1 does not fit (closestFit, nearestPower);
 *   2D ubyte  level 0 = the user's image if already that size, else an area box filter in float
 *             accumulated first row, last row, first/last columns, body, then truncated; each next
 *             level (a+b+c+d+2)/4, or (a+b)/2 truncating when the current width or height is 1;
 *   1D and gluScaleImage use the 16-bit path: bytes * 257, a box filter with wrap-around indexing,
 *             (GLushort)((total + 0.5)/area); gluScaleImage returns ushort >> 8, gluBuild1DMipmaps
 *             uploads the ushorts as GL_UNSIGNED_SHORT.
 * Supported client types: GL_UNSIGNED_BYTE (every other legal type returns GLU_INVALID_ENUM in mygl;
 * Mesa's GLU has per-type variants of the same filters).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

struct store_modes {
    GLint pack_alignment, pack_row_length, pack_skip_rows, pack_skip_pixels, pack_lsb_first, pack_swap_bytes;
    GLint unpack_alignment, unpack_row_length, unpack_skip_rows, unpack_skip_pixels, unpack_lsb_first,
        unpack_swap_bytes;
};

static void retrieve_store_modes(struct store_modes *p)
{
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &p->unpack_alignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &p->unpack_row_length);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &p->unpack_skip_rows);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &p->unpack_skip_pixels);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &p->unpack_lsb_first);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &p->unpack_swap_bytes);
    glGetIntegerv(GL_PACK_ALIGNMENT, &p->pack_alignment);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &p->pack_row_length);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &p->pack_skip_rows);
    glGetIntegerv(GL_PACK_SKIP_PIXELS, &p->pack_skip_pixels);
    glGetIntegerv(GL_PACK_LSB_FIRST, &p->pack_lsb_first);
    glGetIntegerv(GL_PACK_SWAP_BYTES, &p->pack_swap_bytes);
}

static void restore_unpack(const struct store_modes *p)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, p->unpack_alignment);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, p->unpack_skip_rows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, p->unpack_skip_pixels);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, p->unpack_row_length);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, p->unpack_swap_bytes);
}

static bool legal_format(GLenum f)
{
    switch (f) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN:
    case GL_BLUE: case GL_ALPHA: case GL_RGB: case GL_RGBA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
    case GL_BGR: case GL_BGRA:
        return true;
    default:
        return false;
    }
}

static bool legal_type(GLenum t)
{
    switch (t) {
    case GL_BITMAP: case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT:
    case GL_UNSIGNED_INT: case GL_FLOAT: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
        return true;
    default:
        return false;
    }
}

static bool packed_needs_rgb(GLenum t)
{
    return t == GL_UNSIGNED_BYTE_3_3_2 || t == GL_UNSIGNED_BYTE_2_3_3_REV || t == GL_UNSIGNED_SHORT_5_6_5 ||
           t == GL_UNSIGNED_SHORT_5_6_5_REV;
}

static bool packed_needs_rgba(GLenum t)
{
    switch (t) {
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
        return true;
    default:
        return false;
    }
}

/* checkMipmapArgs / the gluScaleImage checks: 0 or a GLU error. */
static GLint check_args(GLenum format, GLenum type)
{
    if (!legal_format(format) || !legal_type(type))
        return GLU_INVALID_ENUM;
    if (format == GL_STENCIL_INDEX)
        return GLU_INVALID_ENUM;
    if (type == GL_BITMAP && format != GL_COLOR_INDEX)
        return GLU_INVALID_ENUM;
    if (packed_needs_rgb(type) && format != GL_RGB)
        return GLU_INVALID_OPERATION;
    if (packed_needs_rgba(type) && format != GL_RGBA && format != GL_BGRA)
        return GLU_INVALID_OPERATION;
    return 0;
}

static int elements_per_group(GLenum format)
{
    switch (format) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 1;
    }
}

static int nearest_power(GLuint value)
{
    int i = 1;
    if (value == 0)
        return -1;
    for (;;) {
        if (value == 1)
            return i;
        if (value == 3)
            return i * 4;
        value >>= 1;
        i *= 2;
    }
}

static int compute_log(GLuint value)
{
    int i = 0;
    if (value == 0)
        return -1;
    for (;;) {
        if (value & 1)
            return value != 1 ? -1 : i;
        value >>= 1;
        i++;
    }
}

/* closestFit: the power-of-two size whose level 1 fits a proxy texture. */
static void closest_fit(int dims, GLint width, GLint height, GLint internal, GLenum format, GLenum type,
                        GLint *new_w, GLint *new_h)
{
    GLint w2 = nearest_power((GLuint)width), h2 = nearest_power((GLuint)height);
    GLint proxy_width;
    do {
        const GLint w1 = w2 > 1 ? w2 >> 1 : w2;
        const GLint h1 = h2 > 1 ? h2 >> 1 : h2;
        if (dims == 2) {
            glTexImage2D(GL_PROXY_TEXTURE_2D, 1, internal, w1, h1, 0, format, type, NULL);
            glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &proxy_width);
        } else {
            glTexImage1D(GL_PROXY_TEXTURE_1D, 1, internal, w1, 0, format, type, NULL);
            glGetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 1, GL_TEXTURE_WIDTH, &proxy_width);
        }
        if (proxy_width == 0) {
            if (w2 == 1 && h2 == 1)
                break;
            w2 = w1;
            h2 = h1;
        }
    } while (proxy_width == 0);
    *new_w = w2;
    *new_h = h2;
}

/* ---- the 8-bit 2D path ----------------------------------------------------------------------- */

static void halve_1d_ubyte(int components, int width, int height, const GLubyte *in, GLubyte *out, int ysize,
                           int group_size)
{
    const int half_w = width / 2, half_h = height / 2;
    const GLubyte *src = in;
    GLubyte *dst = out;
    if (height == 1) {
        for (int j = 0; j < half_w; j++) {
            for (int k = 0; k < components; k++) {
                *dst++ = (GLubyte)((src[0] + src[group_size]) / 2);
                src++;
            }
            src += group_size;
        }
    } else {
        const int pad = ysize - width * group_size;
        for (int j = 0; j < half_h; j++) {
            for (int k = 0; k < components; k++) {
                *dst++ = (GLubyte)((src[0] + src[ysize]) / 2);
                src++;
            }
            src += pad;
            src += ysize;
        }
    }
}

static void halve_ubyte(int components, int width, int height, const GLubyte *in, GLubyte *out, int ysize,
                        int group_size)
{
    if (width == 1 || height == 1) {
        halve_1d_ubyte(components, width, height, in, out, ysize, group_size);
        return;
    }
    const int new_w = width / 2, new_h = height / 2;
    const int pad = ysize - width * group_size;
    GLubyte *s = out;
    const GLubyte *t = in;
    for (int i = 0; i < new_h; i++) {
        for (int j = 0; j < new_w; j++) {
            for (int k = 0; k < components; k++) {
                *s++ = (GLubyte)((t[0] + t[group_size] + t[ysize] + t[ysize + group_size] + 2) / 4);
                t++;
            }
            t += group_size;
        }
        t += pad;
        t += ysize;
    }
}

/* scale_internal_ubyte: the area box filter (§8). */
static void scale_ubyte(int components, int wi, int hi, const GLubyte *in, int wo, int ho, GLubyte *out, int ysize,
                        int group_size)
{
    if (wi == wo * 2 && hi == ho * 2) {
        halve_ubyte(components, wi, hi, in, out, ysize, group_size);
        return;
    }
    const float convy = (float)hi / (float)ho;
    const float convx = (float)wi / (float)wo;
    const int convy_int = (int)floor(convy);
    const float convy_float = convy - (float)convy_int;
    const int convx_int = (int)floor(convx);
    const float convx_float = convx - (float)convx_int;
    const float area = convx * convy;
    int lowy_int = 0, highy_int = convy_int;
    float lowy_float = 0, highy_float = convy_float;
    for (int i = 0; i < ho; i++) {
        if (highy_int >= hi)
            highy_int = hi - 1;
        int lowx_int = 0, highx_int = convx_int;
        float lowx_float = 0, highx_float = convx_float;
        for (int j = 0; j < wo; j++) {
            float totals[4] = { 0, 0, 0, 0 };
            const int xindex = lowx_int * group_size;
            const GLubyte *temp, *left, *right;
            float percent, y_percent, x_percent;
            if (highy_int > lowy_int && highx_int > lowx_int) {
                y_percent = 1 - lowy_float;
                temp = in + xindex + lowy_int * ysize;
                percent = y_percent * (1 - lowx_float);
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
                left = temp;
                for (int l = lowx_int + 1; l < highx_int; l++) {
                    temp += group_size;
                    for (int k = 0; k < components; k++)
                        totals[k] += (float)temp[k] * y_percent;
                }
                temp += group_size;
                right = temp;
                percent = y_percent * highx_float;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
                /* last row */
                y_percent = highy_float;
                percent = y_percent * (1 - lowx_float);
                temp = in + xindex + highy_int * ysize;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
                for (int l = lowx_int + 1; l < highx_int; l++) {
                    temp += group_size;
                    for (int k = 0; k < components; k++)
                        totals[k] += (float)temp[k] * y_percent;
                }
                temp += group_size;
                percent = y_percent * highx_float;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
                /* first and last columns; like GLU, left and right keep the per-component advance
                 * from one row to the next */
                for (int m = lowy_int + 1; m < highy_int; m++) {
                    left += ysize;
                    right += ysize;
                    for (int k = 0; k < components; k++) {
                        totals[k] += (float)left[0] * (1 - lowx_float) + (float)right[0] * highx_float;
                        left++;
                        right++;
                    }
                }
            } else if (highy_int > lowy_int) {
                x_percent = highx_float - lowx_float;
                percent = (1 - lowy_float) * x_percent;
                temp = in + xindex + lowy_int * ysize;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
                for (int m = lowy_int + 1; m < highy_int; m++) {
                    temp += ysize;
                    for (int k = 0; k < components; k++)
                        totals[k] += (float)temp[k] * x_percent;
                }
                percent = x_percent * highy_float;
                temp += ysize;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
            } else if (highx_int > lowx_int) {
                y_percent = highy_float - lowy_float;
                percent = (1 - lowx_float) * y_percent;
                temp = in + xindex + lowy_int * ysize;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
                for (int l = lowx_int + 1; l < highx_int; l++) {
                    temp += group_size;
                    for (int k = 0; k < components; k++)
                        totals[k] += (float)temp[k] * y_percent;
                }
                temp += group_size;
                percent = y_percent * highx_float;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
            } else {
                percent = (highy_float - lowy_float) * (highx_float - lowx_float);
                temp = in + xindex + lowy_int * ysize;
                for (int k = 0; k < components; k++)
                    totals[k] += (float)temp[k] * percent;
            }
            /* body */
            const GLubyte *temp0 = in + xindex + group_size + (lowy_int + 1) * ysize;
            for (int m = lowy_int + 1; m < highy_int; m++) {
                temp = temp0;
                for (int l = lowx_int + 1; l < highx_int; l++) {
                    for (int k = 0; k < components; k++)
                        totals[k] += (float)temp[k];
                    temp += group_size;
                }
                temp0 += ysize;
            }
            const int outindex = (j + i * wo) * components;
            for (int k = 0; k < components; k++)
                out[outindex + k] = (GLubyte)(totals[k] / area);
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if (highx_float > 1) {
                highx_float -= 1.0f;
                highx_int++;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if (highy_float > 1) {
            highy_float -= 1.0f;
            highy_int++;
        }
    }
}

/* gluBuild2DMipmapLevelsCore for GL_UNSIGNED_BYTE data. */
/* The levels a gluBuild*MipmapLevels call uploads: generated level i is texture level user + i, and
 * only those within [base, max] are given to GL (GLU's *MipmapLevelsCore).  NULL: every level, as is. */
struct level_range {
    GLint user, base, max;
};

static void tex_image_2d_level(const struct level_range *r, GLenum target, GLint level, GLint internal, GLint w,
                               GLint h, GLenum format, GLenum type, const void *pixels)
{
    const GLint actual = r ? r->user + level : level;
    if (!r || (actual >= r->base && actual <= r->max))
        glTexImage2D(target, actual, internal, w, h, 0, format, type, pixels);
}

static GLint build_2d_ubyte(GLenum target, GLint internal, GLint width, GLint height, GLint new_w, GLint new_h,
                            GLenum format, GLenum type, GLint levels, const void *data,
                            const struct level_range *range)
{
    struct store_modes psm;
    retrieve_store_modes(&psm);
    const int cmpts = elements_per_group(format);
    const int groups_per_line = psm.unpack_row_length > 0 ? psm.unpack_row_length : width;
    const int group_size = cmpts;   /* element size 1 */
    int rowsize = groups_per_line * group_size;
    const int padding = rowsize % psm.unpack_alignment;
    if (padding)
        rowsize += psm.unpack_alignment - padding;
    const GLubyte *users = (const GLubyte *)data + psm.unpack_skip_rows * rowsize + psm.unpack_skip_pixels * group_size;
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);

    GLubyte *src = NULL, *dst = NULL;
    GLint level = 0;
    if (width == new_w && height == new_h) {
        glPixelStorei(GL_UNPACK_ROW_LENGTH, psm.unpack_row_length);
        tex_image_2d_level(range, target, 0, internal, width, height, format, type, users);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        if (levels == 0) {
            restore_unpack(&psm);
            return 0;
        }
        const int nw = new_w / 2 > 1 ? new_w / 2 : 1, nh = new_h / 2 > 1 ? new_h / 2 : 1;
        dst = malloc((size_t)nw * (size_t)nh * (size_t)cmpts);
        if (!dst) {
            restore_unpack(&psm);
            return GLU_OUT_OF_MEMORY;
        }
        halve_ubyte(cmpts, width, height, users, dst, rowsize, group_size);
        new_w = width / 2 > 1 ? width / 2 : 1;
        new_h = height / 2 > 1 ? height / 2 : 1;
        rowsize = new_w * group_size;
        src = dst;
        dst = malloc((size_t)new_w * (size_t)new_h * (size_t)cmpts);
        level = 1;
    } else {
        dst = malloc((size_t)new_w * (size_t)new_h * (size_t)cmpts);
        if (!dst) {
            restore_unpack(&psm);
            return GLU_OUT_OF_MEMORY;
        }
        scale_ubyte(cmpts, width, height, users, new_w, new_h, dst, rowsize, group_size);
        rowsize = new_w * group_size;
        src = dst;
        const int nw = new_w / 2 > 1 ? new_w / 2 : 1, nh = new_h / 2 > 1 ? new_h / 2 : 1;
        dst = levels != 0 ? malloc((size_t)nw * (size_t)nh * (size_t)cmpts) : NULL;
        level = 0;
    }
    if (levels != 0 && !dst) {
        free(src);
        restore_unpack(&psm);
        return GLU_OUT_OF_MEMORY;
    }
    /* GLU uploads this first generated image tightly packed under the user's UNPACK_ALIGNMENT. */
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    tex_image_2d_level(range, target, level, internal, new_w, new_h, format, type, src);
    for (level++; level <= levels; level++) {
        halve_ubyte(cmpts, new_w, new_h, src, dst, rowsize, group_size);
        GLubyte *t = src;
        src = dst;
        dst = t;
        if (new_w > 1) {
            new_w /= 2;
            rowsize /= 2;
        }
        if (new_h > 1)
            new_h /= 2;
        const int row_pad = rowsize % psm.unpack_alignment;
        if (row_pad == 0) {
            tex_image_2d_level(range, target, level, internal, new_w, new_h, format, type, src);
        } else {
            const int new_row = rowsize + psm.unpack_alignment - row_pad;
            GLubyte *img = calloc((size_t)new_row * (size_t)new_h, 1);
            if (!img) {
                free(src);
                free(dst);
                restore_unpack(&psm);
                return GLU_OUT_OF_MEMORY;
            }
            for (int r = 0; r < new_h; r++)
                memcpy(img + (size_t)r * (size_t)new_row, src + (size_t)r * (size_t)rowsize, (size_t)rowsize);
            tex_image_2d_level(range, target, level, internal, new_w, new_h, format, type, img);
            free(img);
        }
    }
    restore_unpack(&psm);
    free(src);
    free(dst);
    return 0;
}

GLAPI GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                         GLenum format, GLenum type, const void *data)
{
    const GLint rc = check_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1 || height < 1)
        return GLU_INVALID_VALUE;
    if (type == GL_BITMAP)
        return GLU_INVALID_ENUM;
    if (type != GL_UNSIGNED_BYTE)
        return GLU_INVALID_ENUM;   /* mygl's GLU builds 2D mipmaps from unsigned bytes only */
    GLint w2, h2;
    closest_fit(2, width, height, internalFormat, format, type, &w2, &h2);
    GLint levels = compute_log((GLuint)w2);
    const GLint lh = compute_log((GLuint)h2);
    if (lh > levels)
        levels = lh;
    return build_2d_ubyte(target, internalFormat, width, height, w2, h2, format, type, levels, data, NULL);
}

/* GLU's isLegalLevels. */
static bool legal_levels(GLint user, GLint base, GLint max, GLint total)
{
    return base >= 0 && base >= user && max >= base && total >= max;
}

GLAPI GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                              GLenum format, GLenum type, GLint userLevel, GLint baseLevel,
                                              GLint maxLevel, const void *data)
{
    const GLint rc = check_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1 || height < 1)
        return GLU_INVALID_VALUE;
    GLint levels = compute_log((GLuint)width);
    const GLint lh = compute_log((GLuint)height);
    if (lh > levels)
        levels = lh;
    if (!legal_levels(userLevel, baseLevel, maxLevel, levels + userLevel))
        return GLU_INVALID_VALUE;
    if (type != GL_UNSIGNED_BYTE)
        return GLU_INVALID_ENUM;   /* mygl's GLU builds 2D mipmaps from unsigned bytes only */
    const struct level_range range = { userLevel, baseLevel, maxLevel };
    /* No rescaling: the image is used at its own size (GLU passes width, height as the new size). */
    return build_2d_ubyte(target, internalFormat, width, height, width, height, format, type, levels, data, &range);
}

/* ---- the 16-bit path (gluScaleImage, gluBuild1DMipmaps) -------------------------------------- */

/* fill_image for GL_UNSIGNED_BYTE: read with the unpack modes, widen by 257. */
static void fill_image_ubyte(const struct store_modes *psm, int width, int height, GLenum format,
                             const GLubyte *data, GLushort *out)
{
    const int components = elements_per_group(format);
    const int groups_per_line = psm->unpack_row_length > 0 ? psm->unpack_row_length : width;
    int rowsize = groups_per_line * components;
    const int padding = rowsize % psm->unpack_alignment;
    if (padding)
        rowsize += psm->unpack_alignment - padding;
    const GLubyte *start = data + psm->unpack_skip_rows * rowsize + psm->unpack_skip_pixels * components;
    for (int i = 0; i < height; i++) {
        const GLubyte *iter = start;
        for (int j = 0; j < width * components; j++)
            *out++ = (GLushort)(*iter++ * 257);
        start += rowsize;
    }
}

/* empty_image for GL_UNSIGNED_BYTE: ushort >> 8, written with the pack modes. */
static void empty_image_ubyte(const struct store_modes *psm, int width, int height, GLenum format,
                              const GLushort *in, GLubyte *data)
{
    const int components = elements_per_group(format);
    const int groups_per_line = psm->pack_row_length > 0 ? psm->pack_row_length : width;
    int rowsize = groups_per_line * components;
    const int padding = rowsize % psm->pack_alignment;
    if (padding)
        rowsize += psm->pack_alignment - padding;
    GLubyte *start = data + psm->pack_skip_rows * rowsize + psm->pack_skip_pixels * components;
    for (int i = 0; i < height; i++) {
        GLubyte *iter = start;
        for (int j = 0; j < width * components; j++)
            *iter++ = (GLubyte)(*in++ >> 8);
        start += rowsize;
    }
}

static void halve_ushort(int components, int width, int height, const GLushort *in, GLushort *out)
{
    const int new_w = width / 2, new_h = height / 2, delta = width * components;
    GLushort *s = out;
    const GLushort *t = in;
    for (int i = 0; i < new_h; i++) {
        for (int j = 0; j < new_w; j++) {
            for (int k = 0; k < components; k++) {
                *s++ = (GLushort)((t[0] + t[components] + t[delta] + t[delta + components] + 2) / 4);
                t++;
            }
            t += components;
        }
        t += delta;
    }
}

/* scale_internal: box filter with wrap-around indexing, (total + 0.5)/area truncated. */
static void scale_ushort(int components, int wi, int hi, const GLushort *in, int wo, int ho, GLushort *out)
{
    if (wi == wo * 2 && hi == ho * 2) {
        halve_ushort(components, wi, hi, in, out);
        return;
    }
    const float convy = (float)hi / (float)ho;
    const float convx = (float)wi / (float)wo;
    const float halfconvx = convx / 2;
    const float halfconvy = convy / 2;
    for (int i = 0; i < ho; i++) {
        float y = (float)(convy * (i + 0.5));
        float highy, lowy;
        if (hi > ho) {
            highy = y + halfconvy;
            lowy = y - halfconvy;
        } else {
            highy = (float)(y + 0.5);
            lowy = (float)(y - 0.5);
        }
        for (int j = 0; j < wo; j++) {
            float x = (float)(convx * (j + 0.5));
            float highx, lowx;
            if (wi > wo) {
                highx = x + halfconvx;
                lowx = x - halfconvx;
            } else {
                highx = (float)(x + 0.5);
                lowx = (float)(x - 0.5);
            }
            float totals[4] = { 0, 0, 0, 0 };
            float area = 0.0f;
            y = lowy;
            int yint = (int)floor(y);
            while (y < highy) {
                const int yindex = (yint + hi) % hi;
                const float ypercent = highy < (float)(yint + 1) ? highy - y : (float)(yint + 1) - y;
                x = lowx;
                int xint = (int)floor(x);
                while (x < highx) {
                    const int xindex = (xint + wi) % wi;
                    const float xpercent = highx < (float)(xint + 1) ? highx - x : (float)(xint + 1) - x;
                    const float percent = xpercent * ypercent;
                    area += percent;
                    const int temp = (xindex + yindex * wi) * components;
                    for (int k = 0; k < components; k++)
                        totals[k] += (float)in[temp + k] * percent;
                    xint++;
                    x = (float)xint;
                }
                yint++;
                y = (float)yint;
            }
            const int temp = (j + i * wo) * components;
            for (int k = 0; k < components; k++)
                out[temp + k] = (GLushort)(((double)totals[k] + 0.5) / (double)area);
        }
    }
}

GLAPI GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void *dataIn,
                                     GLsizei wOut, GLsizei hOut, GLenum typeOut, GLvoid *dataOut)
{
    if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0)
        return 0;
    if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0)
        return GLU_INVALID_VALUE;
    if (!legal_format(format) || !legal_type(typeIn) || !legal_type(typeOut))
        return GLU_INVALID_ENUM;
    GLint rc = check_args(format, typeIn);
    if (rc == 0)
        rc = check_args(format, typeOut);
    if (rc != 0)
        return rc;
    if (typeIn != GL_UNSIGNED_BYTE || typeOut != GL_UNSIGNED_BYTE)
        return GLU_INVALID_ENUM;   /* mygl's GLU scales unsigned bytes only */
    const int components = elements_per_group(format);
    GLushort *before = malloc((size_t)wIn * (size_t)hIn * (size_t)components * sizeof(GLushort));
    GLushort *after = malloc((size_t)wOut * (size_t)hOut * (size_t)components * sizeof(GLushort));
    if (!before || !after) {
        free(before);
        free(after);
        return GLU_OUT_OF_MEMORY;
    }
    struct store_modes psm;
    retrieve_store_modes(&psm);
    fill_image_ubyte(&psm, wIn, hIn, format, dataIn, before);
    scale_ushort(components, wIn, hIn, before, wOut, hOut, after);
    empty_image_ubyte(&psm, wOut, hOut, format, after, dataOut);
    free(before);
    free(after);
    return 0;
}

static GLint build_1d(GLenum target, GLint internalFormat, GLsizei width, GLint new_w, GLenum format,
                      const void *data, GLint levels, const struct level_range *range)
{
    struct store_modes psm;
    retrieve_store_modes(&psm);
    const int cmpts = elements_per_group(format);
    GLushort *image = malloc((size_t)width * (size_t)cmpts * sizeof(GLushort));
    GLushort *other = NULL;
    if (!image)
        return GLU_OUT_OF_MEMORY;
    int image_w = width;
    fill_image_ubyte(&psm, width, 1, format, data, image);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    for (GLint level = 0; level <= levels; level++) {
        if (image_w != new_w) {
            if (!other) {
                other = malloc((size_t)new_w * (size_t)cmpts * sizeof(GLushort));
                if (!other) {
                    free(image);
                    restore_unpack(&psm);
                    return GLU_OUT_OF_MEMORY;
                }
            }
            scale_ushort(cmpts, image_w, 1, image, new_w, 1, other);
            GLushort *t = other;
            other = image;
            image = t;
            image_w = new_w;
        }
        const GLint actual = range ? range->user + level : level;
        if (!range || (actual >= range->base && actual <= range->max))
            glTexImage1D(target, actual, internalFormat, image_w, 0, format, GL_UNSIGNED_SHORT, image);
        if (new_w > 1)
            new_w /= 2;
    }
    restore_unpack(&psm);
    free(image);
    free(other);
    return 0;
}

GLAPI GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format,
                                         GLenum type, const void *data)
{
    const GLint rc = check_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1)
        return GLU_INVALID_VALUE;
    if (type != GL_UNSIGNED_BYTE)
        return GLU_INVALID_ENUM;   /* mygl's GLU builds 1D mipmaps from unsigned bytes only */
    GLint new_w, dummy;
    closest_fit(1, width, 1, internalFormat, format, type, &new_w, &dummy);
    return build_1d(target, internalFormat, width, new_w, format, data, compute_log((GLuint)new_w), NULL);
}

GLAPI GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format,
                                              GLenum type, GLint userLevel, GLint baseLevel, GLint maxLevel,
                                              const void *data)
{
    const GLint rc = check_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1)
        return GLU_INVALID_VALUE;
    const GLint levels = compute_log((GLuint)width);
    if (!legal_levels(userLevel, baseLevel, maxLevel, levels + userLevel))
        return GLU_INVALID_VALUE;
    if (type != GL_UNSIGNED_BYTE)
        return GLU_INVALID_ENUM;
    const struct level_range range = { userLevel, baseLevel, maxLevel };
    return build_1d(target, internalFormat, width, width, format, data, levels, &range);
}

/* 3D mipmaps need 3D textures, which mygl does not implement: after GLU's own argument checks the
 * base level goes to glTexImage3D, whose GL error (GL_INVALID_OPERATION, with a message) says so. */
static GLint build_3d_unsupported(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                                  GLenum format, GLenum type, const void *data)
{
    const GLint rc = check_args(format, type);
    if (rc != 0)
        return rc;
    if (width < 1 || height < 1 || depth < 1)
        return GLU_INVALID_VALUE;
    if (type == GL_BITMAP)
        return GLU_INVALID_ENUM;
    glTexImage3D(target, 0, internalFormat, width, height, depth, 0, format, type, data);
    return 0;   /* like GLU, the GL error (if any) is left for the program to read */
}

GLAPI GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                         GLsizei depth, GLenum format, GLenum type, const void *data)
{
    return build_3d_unsupported(target, internalFormat, width, height, depth, format, type, data);
}

GLAPI GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                              GLsizei depth, GLenum format, GLenum type, GLint userLevel,
                                              GLint baseLevel, GLint maxLevel, const void *data)
{
    if (!legal_levels(userLevel, baseLevel, maxLevel, maxLevel))
        return GLU_INVALID_VALUE;
    return build_3d_unsupported(target, internalFormat, width, height, depth, format, type, data);
}
