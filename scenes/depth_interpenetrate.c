/* depth_interpenetrate — two cubes pushed into each other and a tilted triangle plane cutting through
 * both, in perspective with 24-bit depth and GL_LESS.  Presses on depth-plane interpolation and the
 * Z24 conversion, where the intersection lines are decided pixel by pixel. */
#include "scene.h"
#include "scene_shapes.h"

static void draw(void)
{
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 4.0 / 3.0, 2.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.0, 2.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glTranslatef(-0.5f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    shape_cube(GL_QUADS, 1.0f, 0.2f, 0.2f);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.6f, 0.3f, 0.2f);
    glRotatef(45.0f, 1.0f, 1.0f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    shape_cube(GL_QUADS, 0.2f, 0.3f, 1.0f);
    glPopMatrix();

    glRotatef(35.0f, 1.0f, 0.0f, 0.3f);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex3f(-2.2f, 0.1f, -1.8f);
    glColor3f(0.2f, 0.9f, 0.4f); glVertex3f(2.4f, -0.2f, -1.5f);
    glColor3f(0.9f, 0.4f, 0.9f); glVertex3f(0.1f, 0.2f, 2.2f);
    glEnd();
}

const struct scene scene_depth_interpenetrate = {
    .name = "depth_interpenetrate",
    .summary = "two interpenetrating cubes and a plane through both, perspective, depth 24 GL_LESS",
    .width = 256, .height = 192, .depth_bits = 24,
    .draw = draw,
};
