/* gears.c — three meshing gears compiled into display lists, lit with one directional light and flat
 * shading, in the style of the classic GLUT gears demo (the gear geometry is generated here).  The idle
 * callback turns them 2 degrees a frame; arrow keys turn the view, z/Z about the z axis. */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static GLfloat view_rotx = 20.0f, view_roty = 30.0f, view_rotz = 0.0f, angle = 0.0f;
static GLuint gear1, gear2, gear3;

/* A gear: inner radius r0, outer radius r1 at the tooth base, tooth depth td, width w, n teeth. */
static void gear(GLfloat r0, GLfloat r1, GLfloat w, int n, GLfloat td)
{
    GLfloat r2 = r1 + td / 2.0f, rb = r1 - td / 2.0f, da = 2.0f * (GLfloat)M_PI / (GLfloat)n / 4.0f;
    glShadeModel(GL_FLAT);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int side = 0; side < 2; side++) { /* front (+z) and back (-z) faces */
        GLfloat z = side ? -w * 0.5f : w * 0.5f;
        if (side)
            glNormal3f(0.0f, 0.0f, -1.0f);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= n; i++) {
            GLfloat a = (GLfloat)i * 2.0f * (GLfloat)M_PI / (GLfloat)n;
            if (!side) {
                glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
                glVertex3f(rb * cosf(a), rb * sinf(a), z);
            } else {
                glVertex3f(rb * cosf(a), rb * sinf(a), z);
                glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
            }
        }
        glEnd();
        glBegin(GL_QUADS); /* the teeth's faces */
        for (int i = 0; i < n; i++) {
            GLfloat a = (GLfloat)i * 2.0f * (GLfloat)M_PI / (GLfloat)n;
            GLfloat p[4][2] = {{rb * cosf(a), rb * sinf(a)}, {r2 * cosf(a + da), r2 * sinf(a + da)},
                               {r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da)},
                               {rb * cosf(a + 3 * da), rb * sinf(a + 3 * da)}};
            for (int k = 0; k < 4; k++) {
                int m = side ? 3 - k : k;
                glVertex3f(p[m][0], p[m][1], z);
            }
        }
        glEnd();
    }
    /* the teeth's outward faces */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < n; i++) {
        GLfloat a = (GLfloat)i * 2.0f * (GLfloat)M_PI / (GLfloat)n;
        GLfloat pts[4][2] = {{rb * cosf(a), rb * sinf(a)}, {r2 * cosf(a + da), r2 * sinf(a + da)},
                             {r2 * cosf(a + 2 * da), r2 * sinf(a + 2 * da)},
                             {rb * cosf(a + 3 * da), rb * sinf(a + 3 * da)}};
        for (int k = 0; k < 4; k++) {
            GLfloat nx, ny;
            if (k < 3) {
                nx = pts[k + 1][1] - pts[k][1];
                ny = -(pts[k + 1][0] - pts[k][0]);
            } else { /* the gap between teeth faces outwards */
                nx = cosf(a + 3.5f * da);
                ny = sinf(a + 3.5f * da);
            }
            glNormal3f(nx, ny, 0.0f);
            glVertex3f(pts[k][0], pts[k][1], w * 0.5f);
            glVertex3f(pts[k][0], pts[k][1], -w * 0.5f);
        }
    }
    glVertex3f(rb, 0.0f, w * 0.5f);
    glVertex3f(rb, 0.0f, -w * 0.5f);
    glEnd();
    /* the inside cylinder, smooth */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; i++) {
        GLfloat a = (GLfloat)i * 2.0f * (GLfloat)M_PI / (GLfloat)n;
        glNormal3f(-cosf(a), -sinf(a), 0.0f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), -w * 0.5f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), w * 0.5f);
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(view_rotx, 1.0f, 0.0f, 0.0f);
    glRotatef(view_roty, 0.0f, 1.0f, 0.0f);
    glRotatef(view_rotz, 0.0f, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glCallList(gear1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gear2);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gear3);
    glPopMatrix();
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 2.0f;
    glutPostRedisplay();
}

static void key(unsigned char k, int x, int y)
{
    (void)x; (void)y;
    switch (k) {
    case 'z': view_rotz += 5.0f; break;
    case 'Z': view_rotz -= 5.0f; break;
    case 27: exit(0);
    default: return;
    }
}

static void special(int k, int x, int y)
{
    (void)x; (void)y;
    switch (k) {
    case GLUT_KEY_UP: view_rotx += 5.0f; break;
    case GLUT_KEY_DOWN: view_rotx -= 5.0f; break;
    case GLUT_KEY_LEFT: view_roty += 5.0f; break;
    case GLUT_KEY_RIGHT: view_roty -= 5.0f; break;
    }
}

static void reshape(int width, int height)
{
    GLfloat h = (GLfloat)height / (GLfloat)width;
    glViewport(0, 0, (GLint)width, (GLint)height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -h, h, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
}

static void init(void)
{
    static const GLfloat pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
    static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
    static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    gear1 = glGenLists(1);
    glNewList(gear1, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gear(1.0f, 4.0f, 1.0f, 20, 0.7f);
    glEndList();
    gear2 = glGenLists(1);
    glNewList(gear2, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    gear(0.5f, 2.0f, 2.0f, 10, 0.7f);
    glEndList();
    gear3 = glGenLists(1);
    glNewList(gear3, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    gear(1.3f, 2.0f, 0.5f, 10, 0.7f);
    glEndList();
    glEnable(GL_NORMALIZE);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_DOUBLE);
    glutInitWindowSize(300, 300);
    glutCreateWindow("Gears");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(key);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
