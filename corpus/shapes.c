/* shapes.c — a gallery of GLUT's wire objects (freeglut's shapes demo, unlit): cube, sphere, cone,
 * torus, cylinder, the four Platonic solids and the teapot in a 5x2 grid.  Keys: '+' / '-' change the
 * slices and stacks, 's' toggles solid objects under the wire ones (flat colours, depth tested); the idle
 * callback turns them. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int slices = 12, stacks = 8, solid = 0;
static float turn = 0.0f;

static void object(int i, int wire)
{
    switch (i) {
    case 0: wire ? glutWireCube(1.0) : glutSolidCube(1.0); break;
    case 1: wire ? glutWireSphere(0.6, slices, stacks) : glutSolidSphere(0.6, slices, stacks); break;
    case 2: wire ? glutWireCone(0.5, 1.0, slices, stacks) : glutSolidCone(0.5, 1.0, slices, stacks); break;
    case 3: wire ? glutWireTorus(0.15, 0.45, slices, stacks + 8) : glutSolidTorus(0.15, 0.45, slices, stacks + 8); break;
    case 4: wire ? glutWireCylinder(0.4, 0.9, slices, stacks / 2) : glutSolidCylinder(0.4, 0.9, slices, stacks / 2); break;
    case 5: glPushMatrix(); glScalef(0.35f, 0.35f, 0.35f);
            wire ? glutWireDodecahedron() : glutSolidDodecahedron(); glPopMatrix(); break;
    case 6: glPushMatrix(); glScalef(0.6f, 0.6f, 0.6f);
            wire ? glutWireOctahedron() : glutSolidOctahedron(); glPopMatrix(); break;
    case 7: glPushMatrix(); glScalef(0.6f, 0.6f, 0.6f);
            wire ? glutWireTetrahedron() : glutSolidTetrahedron(); glPopMatrix(); break;
    case 8: glPushMatrix(); glScalef(0.6f, 0.6f, 0.6f);
            wire ? glutWireIcosahedron() : glutSolidIcosahedron(); glPopMatrix(); break;
    case 9: wire ? glutWireTeapot(0.45) : glutSolidTeapot(0.45); break;
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 10; i++) {
        glPushMatrix();
        glTranslatef(-2.4f + 1.2f * (GLfloat)(i % 5), 0.6f - 1.3f * (GLfloat)(i / 5), 0.0f);
        glRotatef(60.0f + turn, 1.0f, 0.0f, 0.0f);
        glRotatef(turn * 0.7f + 10.0f * (GLfloat)i, 0.0f, 0.0f, 1.0f);
        if (solid) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
            glColor3f(0.25f + 0.07f * (GLfloat)i, 0.2f, 0.5f);
            object(i, 0);
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        glColor3f(1.0f, 1.0f - 0.08f * (GLfloat)i, 0.3f + 0.07f * (GLfloat)i);
        object(i, 1);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6 * w / h, 0.6 * w / h, -0.6, 0.6, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
}

static void idle(void)
{
    turn += 5.0f;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case '+': slices++; stacks++; break;
    case '-': if (slices > 3 && stacks > 3) { slices--; stacks--; } break;
    case 's': solid = !solid; break;
    case 27: exit(0);
    }
    printf("slices %d stacks %d solid %d\n", slices, stacks, solid);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(400, 220);
    glutCreateWindow("shapes");
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
