/* viewport_offset — five viewports of different sizes and offsets on a 200x150 buffer, two of them
 * running past the buffer's right/top and left edges; each shows a backdrop fan filling its NDC square
 * and the cube at a different rotation.  Presses on viewport scale/translate with odd origins and
 * sizes, and on the backdrop vertices lying exactly on the clip planes. */
#include "scene.h"
#include "scene_shapes.h"

static const int views[5][4] = {
    {13, 7, 64, 48}, {90, 20, 101, 61}, {150, 100, 80, 80}, {-30, 90, 70, 70}, {60, 85, 33, 17},
};

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 5; ++i) {
        glViewport(views[i][0], views[i][1], views[i][2], views[i][3]);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glBegin(GL_TRIANGLE_FAN);
        glColor3f(0.15f, 0.15f, 0.3f + 0.1f * (float)i); glVertex3f(-1.0f, -1.0f, 0.99f);
        glColor3f(0.3f, 0.15f, 0.15f); glVertex3f(1.0f, -1.0f, 0.99f);
        glColor3f(0.3f, 0.3f, 0.3f); glVertex3f(1.0f, 1.0f, 0.99f);
        glColor3f(0.15f, 0.3f, 0.15f); glVertex3f(-1.0f, 1.0f, 0.99f);
        glEnd();
        glMatrixMode(GL_PROJECTION);
        gluPerspective(40.0, (double)views[i][2] / views[i][3], 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(0.0f, 0.0f, -5.0f);
        glRotatef(25.0f + 47.0f * (float)i, 0.4f, 1.0f, 0.1f * (float)i);
        shape_cube(GL_QUADS, 0.3f * (float)i, 0.8f, 1.0f - 0.2f * (float)i);
    }
}

const struct scene scene_viewport_offset = {
    .name = "viewport_offset",
    .summary = "five viewports at odd offsets and sizes, two running past the buffer edges",
    .width = 200, .height = 150, .depth_bits = 24,
    .draw = draw,
};
