/* clip_behind_eye — triangles with vertices behind the eye (clip w < 0): a floor triangle surrounding
 * the camera, a wall triangle spanning from in front to behind, and, with identity matrices, clip-space
 * glVertex4f triangles with mixed-sign w and one with all w < 0 (must vanish).  Presses on near-plane
 * clipping as the only guard against negative w, and on colour interpolation along clipped edges. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(75.0, 1.0, 0.1, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 0.0, 0.0, 0.6, -3.0, 0.0, 1.0, 0.0);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-6.0f, 0.0f, 4.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(6.0f, 0.0f, 4.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 0.0f, -12.0f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-1.5f, 0.3f, 3.0f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(-1.0f, 3.0f, -4.0f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(-2.5f, 0.3f, -6.0f);
    glEnd();

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex4f(0.2f, 0.5f, 0.0f, 1.0f);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex4f(0.9f, 0.9f, 0.1f, 1.0f);
    glColor3f(0.0f, 0.5f, 1.0f); glVertex4f(0.5f, 0.2f, 0.3f, -0.5f); /* w < 0 */
    glColor3f(0.5f, 1.0f, 0.5f); glVertex4f(0.5f, -0.5f, 0.0f, -1.0f); /* all w < 0: nothing */
    glColor3f(0.5f, 1.0f, 0.5f); glVertex4f(-0.5f, -0.2f, 0.0f, -1.0f);
    glColor3f(0.5f, 1.0f, 0.5f); glVertex4f(0.0f, -0.9f, 0.0f, -0.5f);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex4f(-0.8f, 0.3f, 0.2f, 0.8f);
    glColor3f(0.2f, 0.9f, 0.9f); glVertex4f(-0.2f, 0.8f, -0.4f, 2.0f);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex4f(0.6f, -0.8f, 0.9f, -0.05f); /* w just below 0 */
    glEnd();
}

const struct scene scene_clip_behind_eye = {
    .name = "clip_behind_eye",
    .summary = "vertices behind the eye: floor around the camera, clip-space triangles with w < 0",
    .width = 192, .height = 192, .depth_bits = 24,
    .draw = draw,
};
