/*
 * occlusion_query.h — GL 1.5 query objects for GL_SAMPLES_PASSED: the number of fragments that pass
 * every per-fragment test (counted after the stencil and depth tests) between glBeginQuery and
 * glEndQuery.  Results are available at once (rendering is synchronous).
 */
#ifndef MYGL_OCCLUSION_QUERY_H
#define MYGL_OCCLUSION_QUERY_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct query_object {
    GLuint name;
    bool created;          /* begun at least once */
    uint64_t result;
};

struct query_state {
    struct query_object *objects;   /* sorted by name */
    size_t count, capacity;
    GLuint next_name;
    GLuint active;                  /* the GL_SAMPLES_PASSED query being counted, 0 if none */
    uint64_t samples;               /* counted so far for `active` */
};

struct gl_context;

void queries_init(struct query_state *q);
void queries_free(struct query_state *q);

/* Count the span's live fragments into the active query, if there is one. */
static inline void queries_count_span(struct query_state *q, int count, const uint8_t *live)
{
    if (!q->active)
        return;
    uint64_t n = 0;
    for (int i = 0; i < count; i++)
        n += live[i];
    q->samples += n;
}


#endif
