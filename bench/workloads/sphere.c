/* sphere — a lit 64x32-segment sphere (64 slices, 32 stacks, 4096 quads as quad strips) at 512x512: one
 * directional and one positional light, specular material, smooth shading, depth test: vertex and lighting
 * bound.  Needs glLight/glMaterial (lighting), which may not be in mygl yet: the driver then skips it. */
#include "bench_harness.h"
#include <math.h>

#define SLICES 64
#define STACKS 32
static float sph_n[STACKS + 1][SLICES + 1][3];

static void sphere_setup(void)
{
    const double pi = 3.14159265358979323846;
    for (int i = 0; i <= STACKS; ++i) {
        double phi = pi * (double)i / STACKS;
        for (int j = 0; j <= SLICES; ++j) {
            double th = 2.0 * pi * (double)j / SLICES;
            sph_n[i][j][0] = (float)(sin(phi) * cos(th));
            sph_n[i][j][1] = (float)cos(phi);
            sph_n[i][j][2] = (float)(sin(phi) * sin(th));
        }
    }
    static const GLfloat l0_pos[4] = {1.0f, 1.0f, 1.0f, 0.0f}, l0_col[4] = {0.9f, 0.85f, 0.8f, 1.0f};
    static const GLfloat l1_pos[4] = {-2.0f, 0.5f, 3.0f, 1.0f}, l1_col[4] = {0.2f, 0.3f, 0.7f, 1.0f};
    static const GLfloat amb[4] = {0.15f, 0.1f, 0.1f, 1.0f}, diff[4] = {0.8f, 0.5f, 0.3f, 1.0f};
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, l0_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, l0_col);
    glLightfv(GL_LIGHT0, GL_SPECULAR, l0_col);
    glLightfv(GL_LIGHT1, GL_POSITION, l1_pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, l1_col);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

static void sphere_frame(int index)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(10.0f + 2.0f * (float)(index % 180), 0.3f, 1.0f, 0.1f);
    for (int i = 0; i < STACKS; ++i) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= SLICES; ++j) {
            glNormal3fv(sph_n[i][j]);
            glVertex3fv(sph_n[i][j]);
            glNormal3fv(sph_n[i + 1][j]);
            glVertex3fv(sph_n[i + 1][j]);
        }
        glEnd();
    }
}

static const struct bench_workload workload = {
    .name = "sphere", .width = 512, .height = 512, .depth_bits = 24,
    .setup = sphere_setup, .frame = sphere_frame, .probe_x = 250, .probe_y = 270,
};
BENCH_MAIN(workload)
