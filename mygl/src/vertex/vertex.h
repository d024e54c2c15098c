/*
 * vertex.h — vertices as the pipeline carries them, the current attributes, and the immediate-mode
 * buffer that collects glBegin/glEnd vertices until they are drawn.
 *
 * A vertex holds its inputs (what glVertex latched) and its outputs: clip and window position plus
 * the varyings, a flat array of floats at fixed slots (colours, fog coordinate, texture coordinates).
 * Clipping and rasterisation treat every active slot alike: llvmpipe interpolates all of them with
 * perspective correction (llvmpipe-facts §4), and only the colours obey GL_FLAT.
 *
 * Drawing is deferred like Mesa's vbo module: consecutive glBegin/glEnd blocks are kept until a state
 * change, glFlush/glFinish or a read, and adjacent blocks of the same independent primitive type are
 * merged into one draw.  This matters for bit-exactness: llvmpipe chooses the GL_QUADS diagonal per
 * draw (llvmpipe-facts §8, item 4).
 */
#ifndef MYGL_VERTEX_H
#define MYGL_VERTEX_H

#include <GL/gl.h>
#include <stdbool.h>

#include "config.h"

/* Varying slots. */
enum {
    VARY_COLOR0 = 0,                        /* primary colour, front (rgba) */
    VARY_COLOR1 = 4,                        /* secondary colour, front (rgba) */
    VARY_BCOLOR0 = 8,                       /* primary colour, back (two-sided lighting) */
    VARY_BCOLOR1 = 12,                      /* secondary colour, back */
    VARY_FOG = 16,                          /* fog coordinate */
    VARY_TEX0 = 20,                         /* texture coordinates of unit u at VARY_TEX0 + 4u */
    VARY_AA = VARY_TEX0 + 4 * MYGL_MAX_TEXTURE_UNITS,   /* smooth point/line coverage inputs */
    VARY_COUNT = VARY_AA + 4
};

/* Which varyings a draw produces (bit i covers slots 4i..4i+3). */
enum {
    VARYMASK_COLOR0 = 1u << 0,
    VARYMASK_COLOR1 = 1u << 1,
    VARYMASK_BCOLOR0 = 1u << 2,
    VARYMASK_BCOLOR1 = 1u << 3,
    VARYMASK_FOG = 1u << 4,
    VARYMASK_TEX0 = 1u << 5,                /* unit u: VARYMASK_TEX0 << u */
    VARYMASK_AA = 1u << (VARY_AA / 4),      /* only while drawing smooth points and lines */
    /* every texture unit's coordinates */
    VARYMASK_TEX_ALL = ((VARYMASK_TEX0 << MYGL_MAX_TEXTURE_UNITS) - 1u) & ~(VARYMASK_TEX0 - 1u),
};

/* Vertex inputs, for tracking which ones vary within a draw. */
enum {
    ATTRIB_COLOR0 = 1u << 0,
    ATTRIB_COLOR1 = 1u << 1,
    ATTRIB_NORMAL = 1u << 2,
    ATTRIB_FOG = 1u << 3,
    ATTRIB_TEX0 = 1u << 4,                  /* unit u: ATTRIB_TEX0 << u */
    ATTRIB_ALL = (ATTRIB_TEX0 << MYGL_MAX_TEXTURE_UNITS) - 1
};

/* The attributes a glVertex call latches. */
struct current_attribs {
    GLfloat color[4];
    GLfloat secondary_color[4];
    GLfloat normal[3];
    GLfloat texcoord[MYGL_MAX_TEXTURE_UNITS][4];
    GLfloat fog_coord;
    GLboolean edge_flag;
};

/* A vertex through the pipeline. */
struct vertex {
    /* inputs */
    GLfloat obj[4];            /* object coordinates, as given */
    GLfloat color[4];          /* glColor at glVertex time */
    GLfloat normal[3];
    GLfloat texcoord[MYGL_MAX_TEXTURE_UNITS][4];
    GLfloat secondary_color[4];
    GLfloat fog_coord;
    GLboolean edge_flag;
    int material_snapshot;     /* lighting: glMaterial between glBegin/glEnd (state/lighting.h) */
    /* outputs */
    GLfloat clip[4];           /* clip coordinates (MVP x obj) */
    GLfloat win[4];            /* window x, y (y-down, llvmpipe's space), z, and 1/w */
    unsigned clipmask;         /* bit per failed clip plane (llvmpipe's order) */
    GLfloat vary[VARY_COUNT];  /* varyings */
};

/* One glBegin/glEnd block (or several merged) inside the immediate buffer. */
struct immediate_prim {
    GLenum mode;
    int start, count;
    bool continued;   /* a GL_LINE_LOOP block restarted by a buffer wrap (Mesa's begin marker unset) */
};

#define IMMEDIATE_MAX_PRIMS 64

struct immediate {
    bool inside;                   /* between glBegin and glEnd */
    bool from_list;                /* the vertices come from a display list being executed */
    GLenum mode;                   /* the open block's mode */
    struct vertex *verts;
    int count, capacity;
    struct immediate_prim prims[IMMEDIATE_MAX_PRIMS];
    int prim_count;
    /* ATTRIB_* inputs that are per-vertex in this batch: set when glColor etc. is called inside
     * glBegin/glEnd or while vertices are pending (Mesa's vbo then adds the attribute to the vertex
     * format); an input never set that way is a uniform for the batch's draw. */
    unsigned per_vertex_attribs;
    /* Components of the batch's position (Mesa's vbo vertex format: 0 until the first glVertex, then
     * the largest glVertex size seen; reset when the batch is drawn).  A larger glVertex inside
     * glBegin/glEnd wraps the buffer (immediate_wrap). */
    int pos_size;
    /* glVertex calls outside glBegin/glEnd since the batch began: Mesa's vbo stores them in its
     * buffer (they belong to no primitive, so they are never drawn). */
    int stray;
    /* ATTRIB_* set outside glBegin/glEnd with no vertex pending: Mesa adds them to its vertex format
     * too, and glBegin drops them again (a flush) unless a stray glVertex gave the format a position. */
    unsigned format_pending;
};

/* Note that the input `attrib` (ATTRIB_*) was just set by glColor, glNormal, ... .  As Mesa's vbo
 * upgrades its vertex format: outside glBegin/glEnd with no vertex pending only the current value
 * changes (the input stays a uniform); with vertices pending they are drawn first; inside
 * glBegin/glEnd the completed primitives are drawn first; from then on the input is per-vertex
 * (measured: a constant colour set before a batch is exact, one set between batches interpolated). */
struct gl_context;
void immediate_attrib_set(struct gl_context *ctx, unsigned attrib);

/* Draw everything the immediate buffer holds (no-op if empty). */
void immediate_flush(struct gl_context *ctx);
/* Between glBegin and glEnd: draw the blocks completed before the open one as a draw of their own and
 * keep the open block's vertices (Mesa's vbo does this when a new per-vertex attribute appears). */
void immediate_flush_completed(struct gl_context *ctx);
/* Between glBegin and glEnd: draw everything pending, the open block's vertices so far included, and
 * start the open block again with the vertices Mesa's vbo_copy_vertices carries over (a position of a
 * larger size makes Mesa's vbo wrap its buffer this way). */
void immediate_wrap(struct gl_context *ctx);
void immediate_init(struct immediate *im);
/* Append a vertex with the current attributes (inside glBegin/glEnd only). */
void immediate_emit_vertex(struct gl_context *ctx, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
/* The same for a glVertex{size}* call: a size above the batch's position size wraps first. */
void immediate_emit_vertex_sized(struct gl_context *ctx, int size, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
/* Fill a pipeline vertex's inputs from attribute values and a position. */
void immediate_fill_vertex(struct vertex *v, const struct current_attribs *cur, const GLfloat pos[4]);
void immediate_free(struct immediate *im);

#endif
