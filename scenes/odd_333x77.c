/* odd_333x77 — a 333x77 buffer (odd width, rows not a multiple of 4 px): a perspective ribbon running
 * the length of the view, and 200 seeded random triangles, depth 16.  Presses on odd
 * strides, a 4.3:1 aspect and tiles that overhang the buffer. */
#include "scene.h"
#include <math.h>

static void draw(void)
{
    glClearColor(0.1f, 0.05f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, 333.0 / 77.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 40; ++i) {
        float t = (float)i / 40.0f, x = -8.0f + 16.0f * t, y = 1.5f * sinf(6.0f * t);
        glColor3f(t, 0.5f, 1.0f - t);
        glVertex3f(x, y - 0.4f, 0.3f * cosf(9.0f * t));
        glColor3f(1.0f, t, 0.2f);
        glVertex3f(x, y + 0.4f, 0.3f * cosf(9.0f * t));
    }
    glEnd();
    uint32_t seed = 333u * 77u;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 200; ++i) {
        float c[3], v[3];
        c[0] = scene_rand_range(&seed, -7.0f, 7.0f);
        c[1] = scene_rand_range(&seed, -3.0f, 3.0f);
        c[2] = scene_rand_range(&seed, -1.0f, 1.0f);
        for (int k = 0; k < 3; ++k) {
            float rgb[3];
            for (int j = 0; j < 3; ++j)
                rgb[j] = scene_rand_range(&seed, 0.0f, 1.0f);
            for (int j = 0; j < 3; ++j)
                v[j] = c[j] + scene_rand_range(&seed, -0.6f, 0.6f);
            glColor3fv(rgb);
            glVertex3fv(v);
        }
    }
    glEnd();
}

const struct scene scene_odd_333x77 = {
    .name = "odd_333x77",
    .summary = "333x77 buffer, 4.3:1 perspective ribbon and 200 random triangles, depth 16",
    .width = 333, .height = 77, .depth_bits = 16,
    .draw = draw,
};
