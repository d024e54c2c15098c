/* polygon_stipple.h — glPolygonStipple state and llvmpipe's upload of it (polygon_stipple.c). */
#ifndef MYGL_POLYGON_STIPPLE_H
#define MYGL_POLYGON_STIPPLE_H

struct gl_context;

/* At each draw: if the pattern differs from the one llvmpipe last received, "upload" it, flipped for
 * the current buffer height (llvmpipe-fragment-facts §7: the height is not re-checked later). */
void polygon_stipple_validate(struct gl_context *ctx);

#endif
