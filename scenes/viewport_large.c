/* viewport_large — glViewport(-40, -30, 240, 180) on a 160x120 buffer: the viewport is larger than the
 * buffer and starts left of and below it.  A cube and a frame of triangles reaching the NDC corners are
 * cut by the buffer edge, not by clipping.  Presses on trans = 0.5*W + X with a negative X and on the
 * y-down translate fb_height - (0.5*H + Y). */
#include "scene.h"
#include "scene_shapes.h"

static void draw(void)
{
    glClearColor(0.2f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glViewport(-40, -30, 240, 180);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES); /* frame: one triangle in each NDC corner, vertices exactly on +-1 */
    for (int i = 0; i < 4; ++i) {
        float sx = (i & 1) ? 1.0f : -1.0f, sy = (i & 2) ? 1.0f : -1.0f;
        glColor3f(1.0f, 0.25f * (float)i, 0.0f); glVertex3f(sx, sy, 0.9f);
        glColor3f(0.0f, 1.0f, 0.25f * (float)i); glVertex3f(sx * 0.2f, sy, 0.9f);
        glColor3f(0.25f * (float)i, 0.0f, 1.0f); glVertex3f(sx, sy * 0.2f, 0.9f);
    }
    glEnd();
    glMatrixMode(GL_PROJECTION);
    gluPerspective(45.0, 240.0 / 180.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.2f, -0.1f, -7.0f);
    glRotatef(-28.0f, 1.0f, 1.5f, 0.2f);
    shape_cube(GL_QUADS, 0.1f, 0.9f, 0.5f);
}

const struct scene scene_viewport_large = {
    .name = "viewport_large",
    .summary = "viewport (-40,-30,240,180) larger than and offset from the 160x120 buffer",
    .width = 160, .height = 120, .depth_bits = 24,
    .draw = draw,
};
