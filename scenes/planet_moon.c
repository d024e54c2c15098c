/* planet_moon — a sun, three planets and their moons from nested glPushMatrix/glRotatef/glTranslatef,
 * with orbit rings (GL_QUAD_STRIP) that the bodies pierce, under gluPerspective + gluLookAt, depth
 * tested.  Presses on matrix-stack composition three levels deep and on depth between crossing solids. */
#include "scene.h"
#include "scene_shapes.h"

struct planet {
    float distance, size, year, day, tilt, moon_distance, moon_size, month;
    float r, g, b;
};

static const struct planet planets[3] = {
    {2.6f, 0.35f, 40.0f, 10.0f, 23.5f, 0.8f, 0.12f, 70.0f, 0.2f, 0.5f, 1.0f},
    {4.2f, 0.5f, 155.0f, 300.0f, -12.0f, 1.0f, 0.18f, 200.0f, 1.0f, 0.3f, 0.2f},
    {6.0f, 0.3f, 260.0f, 45.0f, 40.0f, 0.6f, 0.1f, 333.0f, 0.3f, 1.0f, 0.4f},
};

static void ring(float radius)
{
    static const float inner[3] = {0.25f, 0.25f, 0.35f}, outer[3] = {0.5f, 0.5f, 0.7f};
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    shape_ring(radius - 0.04f, radius + 0.04f, 64, inner, outer);
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 4.0 / 3.0, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 6.0, 11.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glScalef(1.2f, 1.2f, 1.2f);
    shape_cube(GL_QUADS, 1.0f, 0.9f, 0.1f);
    glPopMatrix();

    for (int i = 0; i < 3; ++i) {
        const struct planet *p = &planets[i];
        ring(p->distance);
        glPushMatrix();
        glRotatef(p->year, 0.0f, 1.0f, 0.0f);
        glTranslatef(p->distance, 0.0f, 0.0f);
        glRotatef(p->tilt, 0.0f, 0.0f, 1.0f);
        glPushMatrix();
        glRotatef(p->day, 0.0f, 1.0f, 0.0f);
        glScalef(p->size, p->size, p->size);
        shape_cube(GL_QUADS, p->r, p->g, p->b);
        glPopMatrix();
        glRotatef(p->month, 0.0f, 1.0f, 0.0f);
        glTranslatef(p->moon_distance, 0.0f, 0.0f);
        glRotatef(3.0f * p->month, 1.0f, 1.0f, 0.0f);
        glScalef(p->moon_size, p->moon_size, p->moon_size);
        shape_cube(GL_QUADS, 0.7f, 0.7f, 0.7f);
        glPopMatrix();
    }
}

const struct scene scene_planet_moon = {
    .name = "planet_moon",
    .summary = "sun, planets, moons: nested push/rotate/translate, rings pierced by bodies, depth 24",
    .width = 320, .height = 240, .depth_bits = 24,
    .draw = draw,
};
