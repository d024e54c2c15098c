/* clip_near_grazing — the near plane at grazing angles: small walls tilted 0.5, 1 and 3 degrees from the
 * near plane (0.05) and cutting through it, a plane seen edge-on 0.1 mm under the eye, and the eye 5 cm
 * above a flat-shaded checker floor that runs behind it.  Presses on near-plane intersections whose
 * plane distances differ by tiny amounts. */
#include "scene.h"

static void floor_tiles(void)
{
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    const float t = 0.25f; /* tile size */
    for (int z = -40; z < 4; ++z) {
        for (int x = -12; x < 12; ++x) {
            float k = (float)((x + z) & 1), x0 = t * (float)x, z0 = t * (float)z;
            glColor3f(0.2f + 0.6f * k, 0.25f, 0.8f - 0.5f * k);
            glVertex3f(x0, 0.0f, z0);
            glVertex3f(x0, 0.0f, z0 + t);
            glVertex3f(x0 + t, 0.0f, z0);
            glColor3f(0.15f + 0.6f * k, 0.4f, 0.7f - 0.5f * k);
            glVertex3f(x0 + t, 0.0f, z0);
            glVertex3f(x0, 0.0f, z0 + t);
            glVertex3f(x0 + t, 0.0f, z0 + t);
        }
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
}

/* A 0.036 x 0.02 wall centred 0.00005 beyond the near plane, tilted about the y or x axis. */
static void wall(float x, float y, float tilt_deg, float ax, float ay, float r, float g, float b)
{
    glPushMatrix();
    glTranslatef(x, y, -0.05005f);
    glRotatef(tilt_deg, ax, ay, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(r, g, b);          glVertex3f(-0.018f, -0.01f, 0.0f);
    glColor3f(g, b, r);          glVertex3f(0.018f, -0.01f, 0.0f);
    glColor3f(b, r, g);          glVertex3f(-0.018f, 0.01f, 0.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.018f, 0.01f, 0.0f);
    glEnd();
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.5f, 0.7f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(70.0, 4.0 / 3.0, 0.05, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.1, 0.05, 0.0, 0.1, 0.05, -1.0, 0.0, 1.0, 0.0);
    floor_tiles();
    wall(0.075f, 0.04f, 0.5f, 0.0f, 1.0f, 1.0f, 0.2f, 0.1f);
    wall(0.125f, 0.04f, 3.0f, 0.0f, 1.0f, 0.1f, 1.0f, 0.3f);
    wall(0.1f, 0.068f, -1.0f, 1.0f, 0.0f, 1.0f, 0.9f, 0.2f);
    glBegin(GL_TRIANGLES); /* a plane passing 0.1 mm under the eye: seen edge-on */
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-8.0f, 0.0499f, 1.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(8.0f, 0.0499f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.5f, 0.0499f, -30.0f);
    glEnd();
}

const struct scene scene_clip_near_grazing = {
    .name = "clip_near_grazing",
    .summary = "eye 5 cm over a floor crossing the near plane at grazing angles, walls near-parallel to it",
    .width = 256, .height = 192, .depth_bits = 24,
    .draw = draw,
};
