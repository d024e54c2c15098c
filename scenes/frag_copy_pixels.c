/* frag_copy_pixels — glCopyPixels of colour (overlapping source and destination, a source partly
 * outside the buffer, zooms 2, 1.5 x 0.75 and -1.25 x 1.3, one blended), of depth and of stencil. */
#define GL_GLEXT_PROTOTYPES 1   /* glWindowPos (GL 1.4) */
#include "frag_common.h"

static void draw(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    frag_ortho(160, 120);
    frag_tri(5, 5, 60, 10, 20, 55, 1, 0.5f, 0.2f, 1);
    frag_tri(30, 5, 55, 50, 10, 40, 0.2f, 0.9f, 0.5f, 1);
    glWindowPos2f(20.4f, 20.6f);
    glCopyPixels(0, 0, 60, 60, GL_COLOR);           /* overlapping */
    glWindowPos2i(100, 5);
    glCopyPixels(-10, -10, 40, 30, GL_COLOR);       /* source partly outside */
    glPixelZoom(2, 2);
    glWindowPos2i(90, 60);
    glCopyPixels(5, 5, 30, 25, GL_COLOR);
    /* non-integer zooms: llvmpipe's top-down copy texture rounds its rows its own way */
    glPixelZoom(1.5f, 0.75f);
    glWindowPos2f(62.6f, 62.4f);
    glCopyPixels(3, 2, 22, 30, GL_COLOR);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glPixelZoom(-1.25f, 1.3f);
    glWindowPos2i(158, 2);
    glCopyPixels(8, 6, 40, 20, GL_COLOR);
    glDisable(GL_BLEND);
    glPixelZoom(1, 1);
    /* depth: a ramp copied elsewhere, then revealed with a depth-tested quad */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.3f, 0.3f);
    glVertex3f(0, 80, -1); glVertex3f(40, 80, 1); glVertex3f(40, 120, 1); glVertex3f(0, 120, -1);
    glEnd();
    glDepthFunc(GL_LESS);
    glWindowPos3f(45, 80, 0.0f);
    glCopyPixels(0, 80, 40, 40, GL_DEPTH);
    glColor3f(0.9f, 0.9f, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f(0, 80, 0); glVertex3f(90, 80, 0); glVertex3f(90, 120, 0); glVertex3f(0, 120, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 7, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    frag_tri(100, 90, 150, 95, 120, 118, 0.1f, 0.1f, 0.9f, 1);
    glWindowPos2i(10, 0);
    glCopyPixels(95, 85, 60, 35, GL_STENCIL);
    glStencilFunc(GL_EQUAL, 7, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    frag_flat_quad(0, 0, 80, 40, 1, 1, 1, 1);
}

const struct scene scene_frag_copy_pixels = {
    .name = "frag_copy_pixels", .summary = "glCopyPixels colour (overlap, clipped source, zooms 2, 1.5x0.75, -1.25x1.3 blended), depth and stencil",
    .width = 160, .height = 120, .depth_bits = 24, .stencil_bits = 8, .draw = draw,
};
