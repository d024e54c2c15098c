/* colour_clamp — vertex colours outside [0,1] (clamped per vertex before interpolation, so a triangle
 * with colours 3, -1, 0.5 is not the same as one clamped after), colours that round exactly half-way
 * (k + 0.5)/255 (round to nearest even), and an out-of-range clear colour (-0.5, 1.5, 0.5, 2).
 * Presses on GL_CLAMP_VERTEX_COLOR and the float-to-byte rounding of fragments and the clear. */
#include "scene.h"

static void draw(void)
{
    glClearColor(-0.5f, 1.5f, 0.5f, 2.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 128.0, 0.0, 64.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(3.0f, -1.0f, 0.5f);  glVertex2f(2.0f, 2.0f);
    glColor3f(-2.0f, 0.0f, 0.5f);  glVertex2f(60.0f, 4.0f);
    glColor3f(-2.0f, 0.0f, 0.5f);  glVertex2f(20.0f, 60.0f);
    glColor4f(100.0f, 0.5f, -100.0f, 1.0f); glVertex2f(64.0f, 2.0f);
    glColor4f(-0.001f, 1.001f, 0.999f, 1.0f); glVertex2f(126.0f, 10.0f);
    glColor4f(0.5f, 2.0f, 0.25f, 1.0f);     glVertex2f(70.0f, 40.0f);
    glEnd();
    glShadeModel(GL_FLAT); /* a band of flat steps near .5 ties: (15k + 0.5) / 255 */
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k <= 16; ++k) {
        float t = ((float)(k * 15) + 0.5f) / 255.0f;
        glColor3f(t, 1.0f - t, t * 0.5f);
        glVertex2f(74.0f + 3.0f * (float)k, 44.0f);
        glVertex2f(74.0f + 3.0f * (float)k, 62.0f);
    }
    glEnd();
}

const struct scene scene_colour_clamp = {
    .name = "colour_clamp",
    .summary = "vertex colours outside [0,1], exact .5/255 rounding ties, out-of-range clear colour",
    .width = 128, .height = 64,
    .draw = draw,
};
