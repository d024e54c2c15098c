/*
 * lines_points.h — rasterisation state of points, lines and unfilled polygons: widths and sizes,
 * smoothing, line stipple, glPointParameter, and the polygon mode per face.
 *
 * Values are stored as the application gave them (glGet returns them unclamped, as Mesa does);
 * the clamping llvmpipe applies happens where they are used.
 */
#ifndef MYGL_LINES_POINTS_H
#define MYGL_LINES_POINTS_H

#include <GL/gl.h>
#include <stdbool.h>

/* GL 2.0 point sprite names, which the GL 1.x header does not carry (values from the GL registry). */
#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#endif
#ifndef GL_POINT_SPRITE_COORD_ORIGIN
#define GL_POINT_SPRITE_COORD_ORIGIN 0x8CA0
#define GL_LOWER_LEFT 0x8CA1
#define GL_UPPER_LEFT 0x8CA2
#endif

struct lines_points_state {
    GLfloat line_width;            /* glLineWidth, 1 by default */
    bool line_smooth;              /* GL_LINE_SMOOTH */
    bool line_stipple;             /* GL_LINE_STIPPLE */
    GLint stipple_factor;          /* glLineStipple factor, clamped to [1, 256] */
    GLushort stipple_pattern;      /* 0xFFFF by default */
    GLenum line_smooth_hint, point_smooth_hint;

    GLfloat point_size;            /* glPointSize, 1 by default */
    bool point_smooth;             /* GL_POINT_SMOOTH */
    bool point_sprite;             /* GL_POINT_SPRITE (state only) */
    GLfloat point_size_min, point_size_max, point_fade_threshold;
    GLfloat point_attenuation[3];  /* GL_POINT_DISTANCE_ATTENUATION, (1, 0, 0) by default */
    GLenum point_sprite_origin;    /* GL_UPPER_LEFT by default */

    GLenum polygon_mode[2];        /* [0] front, [1] back: GL_POINT, GL_LINE or GL_FILL */
    bool polygon_smooth;           /* GL_POLYGON_SMOOTH (state only; llvmpipe ignores it) */

    /* Not GL state: the draw module's line stipple counter, which lives on across draws. */
    float stipple_counter;
};

struct gl_context;

void lines_points_init(struct lines_points_state *s);

/* True when llvmpipe would run the draw module's primitive pipeline for this state
 * (lp_state_rasterizer.c need_pipeline; llvmpipe-fragment-facts §4): an unfilled polygon mode,
 * smooth points or lines, or a line stipple whose pattern is not 0xFFFF.  Polygon stipple (another
 * area) also forces it. */
bool lines_points_need_pipeline(const struct gl_context *ctx);

/* True when GL_LINE_STIPPLE takes effect: Mesa's state tracker enables the stipple stage only for
 * a pattern other than 0xFFFF. */
bool lines_points_stipple_active(const struct gl_context *ctx);

/* Line width in pixels as llvmpipe's setup uses it for aliased lines: the width clamped to [1, 255]
 * (the state tracker's range), then rounded half away from zero. */
int lines_points_aliased_width(const struct gl_context *ctx);

#endif
