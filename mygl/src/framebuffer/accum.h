/* accum.h — the accumulation buffer (glAccum, glClearAccum; accum.c). */
#ifndef MYGL_ACCUM_H
#define MYGL_ACCUM_H

struct gl_context;

/* Clear the accumulation buffer over rect (x0, y0, x1, y1 in y-down rows, exclusive ends). */
void accum_clear(struct gl_context *ctx, const int rect[4]);

#endif
