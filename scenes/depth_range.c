/* depth_range — glDepthRange other than [0,1].  Left: a near plane drawn in [0.5,1] and a cube behind
 * it drawn in [0,0.5], so the cube shows through; a triangle squeezed into [0.25,0.3].  Right: depth set
 * to 0 with glDepthRange(0,0) and GL_ALWAYS, then reversed depth: glDepthRange(1,0) with GL_GREATER. */
#include "scene.h"
#include "scene_shapes.h"

static void camera(int x)
{
    glViewport(x, 0, 120, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

static void wall(void)
{
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(-1.6f, -0.4f, 1.5f);
    glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(1.6f, -0.4f, 1.0f);
    glColor3f(0.7f, 0.7f, 0.9f); glVertex3f(-1.6f, 1.6f, 1.5f);
    glColor3f(0.3f, 0.3f, 0.4f); glVertex3f(1.6f, 1.6f, 1.0f);
    glEnd();
}

static void objects(void)
{
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    shape_cube(GL_QUADS, 0.2f, 0.6f, 1.0f);
    glPopMatrix();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.0f); glVertex3f(-1.8f, -1.5f, 1.5f);
    glColor3f(1.0f, 0.9f, 0.0f); glVertex3f(1.8f, -1.2f, -1.5f);
    glColor3f(0.6f, 0.0f, 0.0f); glVertex3f(0.0f, 1.8f, 0.0f);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    camera(0);
    glDepthRange(0.5, 1.0);
    wall();
    glDepthRange(0.0, 0.5);
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    shape_cube(GL_QUADS, 0.2f, 0.6f, 1.0f);
    glPopMatrix();
    glDepthRange(0.25, 0.3);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 0.3f); glVertex3f(-1.9f, 1.0f, 1.0f);
    glColor3f(0.0f, 0.4f, 1.0f); glVertex3f(1.9f, 1.2f, -1.5f);
    glColor3f(0.0f, 0.7f, 0.7f); glVertex3f(0.0f, -1.9f, 0.5f);
    glEnd();

    camera(120);
    glDepthRange(0.0, 0.0);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.1f, 0.0f, 0.15f);
    glVertex3f(-3.0f, -3.0f, 0.0f); glVertex3f(3.0f, -3.0f, 0.0f);
    glVertex3f(3.0f, 3.0f, 0.0f); glVertex3f(-3.0f, 3.0f, 0.0f);
    glEnd();
    glDepthRange(1.0, 0.0);
    glDepthFunc(GL_GREATER);
    objects();
}

const struct scene scene_depth_range = {
    .name = "depth_range",
    .summary = "glDepthRange [0.5,1]/[0,0.5]/[0.25,0.3], [0,0] with ALWAYS, reversed [1,0] with GREATER",
    .width = 240, .height = 120, .depth_bits = 24,
    .draw = draw,
};
