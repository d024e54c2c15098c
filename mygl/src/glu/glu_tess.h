/*
 * glu_tess.h — the tessellator's internal interface between the GLU entry points (glu_tess.c) and
 * the planar region computation (glu_tess_region.c).
 */
#ifndef MYGL_GLU_TESS_H
#define MYGL_GLU_TESS_H

#include <GL/gl.h>
#include <stdbool.h>

/* One vertex: as given (coords, data), projected onto the sweep plane (s, t). */
struct tess_vertex {
    double coords[3];
    double s, t;
    void *data;
    bool has_data;  /* false for an intersection the combine callback did not provide data for */
};

/* Called by the region computation to create data for a new or merged vertex (GLU's combine):
 * 'needed' is true for an intersection (the data must come from the callback), false for merging
 * coincident vertices (GLU keeps the first vertex's data when there is no callback). */
typedef bool (*tess_combine_fn)(void *ctx, struct tess_vertex *out, void *const data[4],
                                const float weights[4], bool needed);

struct tess_result {
    int *triangles;        /* 3 vertex indices per triangle, counter-clockwise in (s, t) */
    bool *edge_boundary;   /* per triangle corner k: is edge (k -> k+1) on the region boundary */
    int triangle_count;
    int *loop_vertices;    /* boundary loops, concatenated (inside on the left) */
    int *loop_start;       /* loop_count + 1 offsets into loop_vertices */
    int loop_count;
};

/* Computes the region selected by 'inside' (a winding-number predicate) of the contours
 * verts[contour_start[c] .. contour_start[c+1]-1].  May append vertices to *verts (intersections),
 * updating *nverts and *cap.  Returns false on out-of-memory. */
bool tess_compute_region(struct tess_vertex **verts, int *nverts, int *cap, const int *contour_start,
                         int contour_count, bool (*inside)(int winding, GLenum rule), GLenum rule,
                         bool want_triangles, tess_combine_fn combine, void *combine_ctx,
                         struct tess_result *out);

void tess_result_free(struct tess_result *r);

#endif
