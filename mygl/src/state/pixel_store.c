/* pixel_store.c — glPixelStore: the pack (glReadPixels) and unpack (image upload) layouts. */
#include "context/context.h"

static void pixel_store(GLenum pname, GLint value)
{
    GET_CONTEXT_OUTSIDE_BEGIN_END(ctx);
    const bool pack = (pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT) ||
                      pname == GL_PACK_IMAGE_HEIGHT || pname == GL_PACK_SKIP_IMAGES;
    struct pixel_store *p = pack ? &ctx->pack : &ctx->unpack;
    switch (pname) {
    case GL_PACK_SWAP_BYTES:
    case GL_UNPACK_SWAP_BYTES:   p->swap_bytes = value != 0; return;
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_LSB_FIRST:    p->lsb_first = value != 0; return;
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
        if (value != 1 && value != 2 && value != 4 && value != 8)
            break;
        p->alignment = value;
        return;
    default:
        break;
    }
    /* The counts must be non-negative. */
    GLint *field = NULL;
    switch (pname) {
    case GL_PACK_ROW_LENGTH:    case GL_UNPACK_ROW_LENGTH:    field = &p->row_length; break;
    case GL_PACK_SKIP_PIXELS:   case GL_UNPACK_SKIP_PIXELS:   field = &p->skip_pixels; break;
    case GL_PACK_SKIP_ROWS:     case GL_UNPACK_SKIP_ROWS:     field = &p->skip_rows; break;
    case GL_PACK_IMAGE_HEIGHT:  case GL_UNPACK_IMAGE_HEIGHT:  field = &p->image_height; break;
    case GL_PACK_SKIP_IMAGES:   case GL_UNPACK_SKIP_IMAGES:   field = &p->skip_images; break;
    case GL_PACK_ALIGNMENT:     case GL_UNPACK_ALIGNMENT:
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    default:
        gl_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (value < 0) {
        gl_error(ctx, GL_INVALID_VALUE);
        return;
    }
    *field = value;
}

GLAPI void GLAPIENTRY glPixelStorei(GLenum pname, GLint param)
{
    pixel_store(pname, param);
}

GLAPI void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param)
{
    /* Mesa rounds the float to the nearest integer (IROUND). */
    pixel_store(pname, (GLint)(param >= 0.0f ? param + 0.5f : param - 0.5f));
}
