/* viewport_small — a 90x70 viewport at (50,60) inside a 200x200 buffer that glClear fills whole.
 * Large triangles cross every side of the view volume, so clipping (not the buffer edge) cuts them
 * at the viewport border.  Presses on clipping against a viewport smaller than the buffer. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.3f, 0.3f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glViewport(50, 60, 90, 70);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 90.0 / 70.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-6.0f, -1.0f, 0.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(5.0f, -4.0f, 0.5f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(1.0f, 5.0f, -0.5f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-1.0f, -1.2f, 6.0f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(3.0f, 0.5f, -3.0f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(-2.0f, 2.0f, -30.0f);
    glEnd();
}

const struct scene scene_viewport_small = {
    .name = "viewport_small",
    .summary = "90x70 viewport inside a 200x200 buffer, triangles clipped at its border",
    .width = 200, .height = 200, .depth_bits = 24,
    .draw = draw,
};
