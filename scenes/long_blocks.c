/* long_blocks — glBegin/glEnd blocks of thousands of vertices: 600 smooth quads whose colour is set
 * once before the block and once more inside it (after quad 300), then 500 lit triangles with a
 * normal per vertex and a glMaterial inside the block (after triangle 350), depth 24.  mygl draws such
 * blocks in chunks of 768 vertices (vertex/immediate.c); the pixels must be those of one draw. */
#include "scene.h"

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(21.0f, 0.4f, 1.0f, 0.2f);
    uint32_t seed = 20261214u;

    glColor3f(0.9f, 0.4f, 0.2f);
    glBegin(GL_QUADS);
    for (int i = 0; i < 600; ++i) {
        if (i == 300)
            glColor3f(0.2f, 0.7f, 0.9f);
        const float cx = scene_rand_range(&seed, -2.0f, 2.0f), cy = scene_rand_range(&seed, -2.0f, 2.0f);
        const float cz = scene_rand_range(&seed, -1.5f, 1.5f), r = scene_rand_range(&seed, 0.05f, 0.2f);
        glVertex3f(cx - r, cy - r, cz);
        glVertex3f(cx + r, cy - r, cz + 0.1f);
        glVertex3f(cx + r, cy + r, cz);
        glVertex3f(cx - r, cy + r, cz - 0.1f);
    }
    glEnd();

    static const GLfloat light_pos[4] = { 1.0f, 2.0f, 3.0f, 0.0f };
    static const GLfloat red[4] = { 0.9f, 0.2f, 0.2f, 1.0f }, green[4] = { 0.2f, 0.9f, 0.3f, 1.0f };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 500; ++i) {
        if (i == 350)
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, green);
        const float cx = scene_rand_range(&seed, -2.0f, 2.0f), cy = scene_rand_range(&seed, -2.0f, 2.0f);
        const float cz = scene_rand_range(&seed, -1.5f, 1.5f);
        for (int k = 0; k < 3; ++k) {
            const float nx = scene_rand_range(&seed, -1.0f, 1.0f), ny = scene_rand_range(&seed, -1.0f, 1.0f);
            glNormal3f(nx, ny, 0.8f);
            glVertex3f(cx + scene_rand_range(&seed, -0.25f, 0.25f), cy + scene_rand_range(&seed, -0.25f, 0.25f),
                       cz + scene_rand_range(&seed, -0.25f, 0.25f));
        }
    }
    glEnd();
    glDisable(GL_LIGHTING);
}

const struct scene scene_long_blocks = {
    .name = "long_blocks",
    .summary = "600 quads and 500 lit triangles in two long glBegin/glEnd blocks, attribute changes inside",
    .width = 256, .height = 256, .depth_bits = 24,
    .draw = draw,
};
