/* quadric.c — the red book's quadric.c: four GLU quadrics compiled into display lists and lit — a smooth
 * filled sphere, a flat-shaded cylinder (GLU_FILL), a disk drawn as lines (GLU_LINE) and a partial disk
 * as its silhouette (GLU_SILHOUETTE), plus a point-drawn sphere.  Keys: n toggles GLU_INSIDE on the
 * sphere, s changes the slices of all quadrics (the lists are rebuilt). */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static GLuint start_list;
static GLUquadricObj *qobj;
static int slices = 15, inside = 0;

static void build_lists(void)
{
    if (start_list)
        glDeleteLists(start_list, 5);
    start_list = glGenLists(5);
    gluQuadricDrawStyle(qobj, GLU_FILL);
    gluQuadricNormals(qobj, GLU_SMOOTH);
    gluQuadricOrientation(qobj, inside ? GLU_INSIDE : GLU_OUTSIDE);
    glNewList(start_list, GL_COMPILE);
    gluSphere(qobj, 0.75, slices, 10);
    glEndList();
    gluQuadricOrientation(qobj, GLU_OUTSIDE);
    gluQuadricDrawStyle(qobj, GLU_FILL);
    gluQuadricNormals(qobj, GLU_FLAT);
    glNewList(start_list + 1, GL_COMPILE);
    gluCylinder(qobj, 0.5, 0.3, 1.0, slices, 5);
    glEndList();
    gluQuadricDrawStyle(qobj, GLU_LINE);
    gluQuadricNormals(qobj, GLU_NONE);
    glNewList(start_list + 2, GL_COMPILE);
    gluDisk(qobj, 0.25, 1.0, slices, 5);
    glEndList();
    gluQuadricDrawStyle(qobj, GLU_SILHOUETTE);
    glNewList(start_list + 3, GL_COMPILE);
    gluPartialDisk(qobj, 0.0, 1.0, slices, 4, 0.0, 225.0);
    glEndList();
    gluQuadricDrawStyle(qobj, GLU_POINT);
    glNewList(start_list + 4, GL_COMPILE);
    gluSphere(qobj, 0.5, slices, 8);
    glEndList();
}

static void init(void)
{
    GLfloat mat_ambient[] = {0.5, 0.5, 0.5, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat mat_shininess[] = {50.0};
    GLfloat light_position[] = {1.0, 1.0, 1.0, 0.0};
    GLfloat model_ambient[] = {0.5, 0.5, 0.5, 1.0};
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    qobj = gluNewQuadric();
    build_lists();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glTranslatef(-1.0, -1.0, 0.0);
    glCallList(start_list);

    glShadeModel(GL_FLAT);
    glTranslatef(0.0, 2.0, 0.0);
    glPushMatrix();
    glRotatef(300.0, 1.0, 0.0, 0.0);
    glCallList(start_list + 1);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glColor3f(0.0, 1.0, 1.0);
    glTranslatef(2.0, -2.0, 0.0);
    glCallList(start_list + 2);

    glColor3f(1.0, 1.0, 0.0);
    glTranslatef(0.0, 2.0, 0.0);
    glCallList(start_list + 3);

    glColor3f(1.0, 0.5, 1.0);
    glTranslatef(-1.0, -1.0, 0.0);
    glCallList(start_list + 4);
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-2.5, 2.5, -2.5 * (GLfloat)h / (GLfloat)w, 2.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-2.5 * (GLfloat)w / (GLfloat)h, 2.5 * (GLfloat)w / (GLfloat)h, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'n': inside = !inside; break;
    case 's': slices = slices == 15 ? 7 : 15; break;
    case 27: exit(0);
    default: return;
    }
    build_lists();
    printf("inside %d slices %d\n", inside, slices);
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(250, 250);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
