/* gears — a gears-like scene at 640x480: three toothed wheels compiled once into display lists and drawn
 * each frame with glCallList at a new angle; lighting (one directional light, per-gear material), flat
 * shading, back-face culling, depth test.  Needs display lists and lighting, which may not be in mygl yet:
 * the driver then skips it.  The wheel geometry is written here from scratch (a ring of trapezoid teeth). */
#include "bench_harness.h"
#include <math.h>

static GLuint gear_list[3];

/* One wheel centred on the origin in the z = +-width/2 slab: hub hole radius r_in, body radius r_body,
 * `teeth` teeth reaching r_body + depth. */
static void wheel(float r_in, float r_body, float width, int teeth, float depth)
{
    const double pi = 3.14159265358979323846;
    const float hz = 0.5f * width;
    const float r_tip = r_body + depth;
    const double step = 2.0 * pi / teeth;
    glShadeModel(GL_FLAT);
    for (int side = 0; side < 2; ++side) {          /* front (+z) and back (-z) faces */
        float z = side ? -hz : hz;
        glNormal3f(0.0f, 0.0f, side ? -1.0f : 1.0f);
        glBegin(GL_QUAD_STRIP);                      /* the annulus between hub and body */
        for (int i = 0; i <= teeth; ++i) {
            double a = (side ? -1.0 : 1.0) * i * step;
            glVertex3f(r_in * (float)cos(a), r_in * (float)sin(a), z);
            glVertex3f(r_body * (float)cos(a), r_body * (float)sin(a), z);
        }
        glEnd();
        glBegin(GL_QUADS);                           /* the teeth's flat faces */
        for (int i = 0; i < teeth; ++i) {
            double a0 = i * step, a1 = a0 + 0.25 * step, a2 = a0 + 0.5 * step, a3 = a0 + 0.75 * step;
            double q[4] = {a0, a1, a2, a3};
            float rr[4] = {r_body, r_tip, r_tip, r_body};
            for (int k = 0; k < 4; ++k) {
                int kk = side ? 3 - k : k;
                glVertex3f(rr[kk] * (float)cos(q[kk]), rr[kk] * (float)sin(q[kk]), z);
            }
        }
        glEnd();
    }
    glBegin(GL_QUADS);                               /* the outline of the teeth, facing outwards */
    for (int i = 0; i < teeth; ++i) {
        double a[5] = {i * step, i * step + 0.25 * step, i * step + 0.5 * step, i * step + 0.75 * step,
                       (i + 1) * step};
        float r[5] = {r_body, r_tip, r_tip, r_body, r_body};
        for (int k = 0; k < 4; ++k) {
            float x0 = r[k] * (float)cos(a[k]), y0 = r[k] * (float)sin(a[k]);
            float x1 = r[k + 1] * (float)cos(a[k + 1]), y1 = r[k + 1] * (float)sin(a[k + 1]);
            float nx = y1 - y0, ny = x0 - x1, len = sqrtf(nx * nx + ny * ny);
            glNormal3f(nx / len, ny / len, 0.0f);
            glVertex3f(x0, y0, hz);
            glVertex3f(x0, y0, -hz);
            glVertex3f(x1, y1, -hz);
            glVertex3f(x1, y1, hz);
        }
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);                          /* the hub hole, facing inwards */
    for (int i = 0; i <= teeth; ++i) {
        double a = i * step;
        glNormal3f(-(float)cos(a), -(float)sin(a), 0.0f);
        glVertex3f(r_in * (float)cos(a), r_in * (float)sin(a), -hz);
        glVertex3f(r_in * (float)cos(a), r_in * (float)sin(a), hz);
    }
    glEnd();
}

static void gears_setup(void)
{
    static const GLfloat light_pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    static const GLfloat colour[3][4] = {{0.8f, 0.1f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.2f, 1.0f},
                                         {0.2f, 0.2f, 1.0f, 1.0f}};
    static const float shape[3][5] = {{1.0f, 4.0f, 1.0f, 20, 0.7f}, {0.5f, 2.0f, 2.0f, 10, 0.7f},
                                      {1.3f, 2.0f, 0.5f, 10, 0.7f}};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    for (int g = 0; g < 3; ++g) {
        gear_list[g] = glGenLists(1);
        glNewList(gear_list[g], GL_COMPILE);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour[g]);
        wheel(shape[g][0], shape[g][1], shape[g][2], (int)shape[g][3], shape[g][4]);
        glEndList();
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-640.0 / 480.0, 640.0 / 480.0, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
}

static void gears_frame(int index)
{
    float angle = 2.0f * (float)(index % 180);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle + 1.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gear_list[0]);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gear_list[1]);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gear_list[2]);
    glPopMatrix();
    glPopMatrix();
}

static const struct bench_workload workload = {
    .name = "gears", .width = 640, .height = 480, .depth_bits = 24,
    .setup = gears_setup, .frame = gears_frame, .probe_x = 320, .probe_y = 240,
};
BENCH_MAIN(workload)
