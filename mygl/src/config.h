/*
 * config.h — implementation limits, gathered in one place.  Each meets the GL 1.5 minimum and equals
 * what Mesa 22.3's OSMesa (llvmpipe) reports, so programs that query them see the same numbers.
 */
#ifndef MYGL_CONFIG_H
#define MYGL_CONFIG_H

#define MYGL_MAX_MODELVIEW_STACK_DEPTH  32
#define MYGL_MAX_PROJECTION_STACK_DEPTH 32
#define MYGL_MAX_TEXTURE_STACK_DEPTH    10
#define MYGL_MAX_ATTRIB_STACK_DEPTH     16
#define MYGL_MAX_CLIENT_ATTRIB_STACK_DEPTH 16
#define MYGL_MAX_NAME_STACK_DEPTH       64
#define MYGL_MAX_LIGHTS                 8
#define MYGL_MAX_CLIP_PLANES            8
#define MYGL_MAX_TEXTURE_UNITS          8
#define MYGL_MAX_TEXTURE_SIZE           16384
#define MYGL_MAX_VIEWPORT_DIM           16384
#define MYGL_MAX_FRAMEBUFFER_DIM        16384   /* OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT */
#define MYGL_SUBPIXEL_BITS              8
/* Not a GL limit: the most rasterizer threads a context starts (MYGL_NUM_THREADS is clamped to it). */
#define MYGL_MAX_RASTER_THREADS         16

#endif
