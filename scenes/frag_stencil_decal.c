/* frag_stencil_decal — decals with the stencil buffer: a depth-tested base polygon tags its visible
 * pixels (zpass REPLACE), decals are drawn with depth test off where the tag is set, then the tag is
 * cleared with ZERO; a zfail op and GL_LESS/GEQUAL stencil functions with value masks too. */
#include "frag_common.h"

static void draw(void)
{
    glClearColor(0.3f, 0.3f, 0.35f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(-50, 1, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    /* an occluder in front */
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBegin(GL_TRIANGLES);
    glColor3f(0.8f, 0.3f, 0.3f); glVertex3f(-1.2f, -0.6f, 0.9f); glVertex3f(0.1f, -0.6f, 0.9f); glVertex3f(-0.5f, 0.7f, 0.9f);
    glEnd();
    /* the base: tag visible pixels with 3, hidden ones (zfail) with 5 */
    glStencilFunc(GL_ALWAYS, 3, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.6f, 0.2f); glVertex3f(-1.5f, -1.5f, 0); glVertex3f(1.5f, -1.5f, 0);
    glColor3f(0.4f, 0.8f, 0.3f); glVertex3f(1.5f, 1.5f, 0); glVertex3f(-1.5f, 1.5f, 0);
    glEnd();
    /* decals: coplanar, depth test off, only where the tag is 3 */
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0.2f); glVertex3f(-0.9f, -0.9f, 0); glVertex3f(0.9f, -0.7f, 0); glVertex3f(0, 0.9f, 0);
    glColor3f(0.1f, 0.2f, 0.9f); glVertex3f(0.2f, -1.2f, 0); glVertex3f(1.2f, -0.2f, 0); glVertex3f(1.0f, 1.0f, 0);
    glEnd();
    /* value masks and LESS/GEQUAL on a strip of quads */
    glStencilFunc(GL_LESS, 0x12, 0x0f);   /* 2 < (s & 15) */
    frag_flat_quad(-1.5f, 1.0f, 1.5f, 1.4f, 1, 1, 1, 1);
    glStencilFunc(GL_GEQUAL, 0x1, 0x0e);  /* 0 >= (s & 14) */
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.1f, 0.9f); glVertex3f(-1.5f, -1.5f, 0); glVertex3f(-0.9f, -1.5f, 0);
    glVertex3f(-0.9f, 1.5f, 0); glVertex3f(-1.5f, 1.5f, 0);
    glEnd();
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    glColorMask(0, 0, 0, 0);
    frag_flat_quad(-2, -2, 2, 2, 0, 0, 0, 0);   /* clears the tags only */
    glColorMask(1, 1, 1, 1);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    frag_flat_quad(0.9f, -1.5f, 1.5f, 1.5f, 0.9f, 0.5f, 0.1f, 1);
}

const struct scene scene_frag_stencil_decal = {
    .name = "frag_stencil_decal", .summary = "stencil decals: zpass REPLACE, zfail INCR, EQUAL/LESS/GEQUAL with value masks",
    .width = 160, .height = 120, .depth_bits = 24, .stencil_bits = 8, .draw = draw,
};
