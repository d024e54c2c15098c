/* pixel_store.h — the glPixelStore layout of client images (one for packing, one for unpacking). */
#ifndef MYGL_PIXEL_STORE_H
#define MYGL_PIXEL_STORE_H

#include <GL/gl.h>

struct pixel_store {
    GLint alignment;
    GLint row_length;
    GLint skip_pixels;
    GLint skip_rows;
    GLint image_height;
    GLint skip_images;
    GLboolean swap_bytes;
    GLboolean lsb_first;
};

#endif
