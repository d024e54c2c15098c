/* robot_arm — a robot arm (base, upper arm, forearm, wrist, two fingers) built from scaled cubes with
 * glPushMatrix/glTranslatef/glRotatef six levels deep, standing on a floor that runs out of the view
 * (triangle strip crossing the side and near planes).  Presses on long matrix chains with glScalef. */
#include "scene.h"
#include "scene_shapes.h"

static void box(float sx, float sy, float sz, float r, float g, float b)
{
    glPushMatrix();
    glScalef(0.5f * sx, 0.5f * sy, 0.5f * sz);
    shape_cube(GL_QUADS, r, g, b);
    glPopMatrix();
}

static void floor_strip(void)
{
    for (int row = 0; row < 8; ++row) {
        float z0 = -8.0f + 2.0f * (float)row, z1 = z0 + 2.0f;
        glBegin(GL_TRIANGLE_STRIP);
        for (int col = 0; col <= 8; ++col) {
            float x = -8.0f + 2.0f * (float)col, k = (float)((row + col) % 2);
            glColor3f(0.25f + 0.2f * k, 0.25f, 0.3f);
            glVertex3f(x, 0.0f, z1);
            glColor3f(0.3f, 0.3f + 0.2f * k, 0.25f);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
}

static void draw(void)
{
    glClearColor(0.6f, 0.7f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(4.0, 3.5, 7.0, 0.0, 1.8, 0.0, 0.0, 1.0, 0.0);
    floor_strip();

    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.25f, 0.0f);
    box(2.0f, 0.5f, 2.0f, 0.3f, 0.3f, 0.3f);
    glTranslatef(0.0f, 0.25f, 0.0f);
    glRotatef(-35.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.0f, 1.0f, 0.0f);
    box(0.5f, 2.0f, 0.5f, 1.0f, 0.5f, 0.0f);
    glTranslatef(0.0f, 1.0f, 0.0f);
    glRotatef(70.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.0f, 0.8f, 0.0f);
    box(0.4f, 1.6f, 0.4f, 0.0f, 0.6f, 1.0f);
    glTranslatef(0.0f, 0.8f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    box(0.7f, 0.3f, 0.7f, 0.8f, 0.8f, 0.1f);
    for (int side = -1; side <= 1; side += 2) {
        glPushMatrix();
        glTranslatef(0.22f * (float)side, 0.15f, 0.0f);
        glRotatef(-25.0f * (float)side, 0.0f, 0.0f, 1.0f);
        glTranslatef(0.0f, 0.3f, 0.0f);
        box(0.1f, 0.6f, 0.15f, 0.9f, 0.1f, 0.1f);
        glPopMatrix();
    }
}

const struct scene scene_robot_arm = {
    .name = "robot_arm",
    .summary = "robot arm of scaled cubes, six nested transforms, clipped floor strip, depth 24",
    .width = 256, .height = 256, .depth_bits = 24,
    .draw = draw,
};
