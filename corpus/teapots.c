/* teapots.c — the red book's teapots.c, smaller: a grid of solid teapots lit by one light, each with its
 * own material (ambient, diffuse, specular, shininess) as in the book's table (emerald, jade, ruby,
 * gold, silver, cyan plastic, ...).  Keys: w shows wire teapots, l moves the light. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int wire = 0, light_step = 0;

static void init(void)
{
    GLfloat ambient[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat lmodel_ambient[] = {0.2, 0.2, 0.2, 1.0};
    GLfloat local_view[] = {0.0};
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view);
    glFrontFace(GL_CW); /* the teapot's patches face clockwise */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
}

static void render_teapot(GLfloat x, GLfloat y, const GLfloat m[10])
{
    GLfloat mat[4];
    glPushMatrix();
    glTranslatef(x, y, 0.0);
    mat[0] = m[0]; mat[1] = m[1]; mat[2] = m[2]; mat[3] = 1.0;
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
    mat[0] = m[3]; mat[1] = m[4]; mat[2] = m[5];
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
    mat[0] = m[6]; mat[1] = m[7]; mat[2] = m[8];
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat);
    glMaterialf(GL_FRONT, GL_SHININESS, m[9] * 128.0f);
    if (wire)
        glutWireTeapot(1.0);
    else
        glutSolidTeapot(1.0);
    glPopMatrix();
}

static const GLfloat materials[6][10] = {
    {0.0215, 0.1745, 0.0215, 0.07568, 0.61424, 0.07568, 0.633, 0.727811, 0.633, 0.6},         /* emerald */
    {0.1745, 0.01175, 0.01175, 0.61424, 0.04136, 0.04136, 0.727811, 0.626959, 0.626959, 0.6}, /* ruby */
    {0.24725, 0.1995, 0.0745, 0.75164, 0.60648, 0.22648, 0.628281, 0.555802, 0.366065, 0.4},  /* gold */
    {0.19225, 0.19225, 0.19225, 0.50754, 0.50754, 0.50754, 0.508273, 0.508273, 0.508273, 0.4}, /* silver */
    {0.0, 0.1, 0.06, 0.0, 0.50980392, 0.50980392, 0.50196078, 0.50196078, 0.50196078, 0.25}, /* cyan plastic */
    {0.05, 0.05, 0.0, 0.5, 0.5, 0.4, 0.7, 0.7, 0.04, 0.078125},                             /* yellow rubber */
};

static void display(void)
{
    GLfloat position[] = {0.0f, 3.0f, 3.0f, 0.0f};
    position[0] = -3.0f + 1.5f * (GLfloat)light_step;
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 6; i++)
        render_teapot(2.5f + 5.0f * (GLfloat)(i % 3), 3.5f + 5.0f * (GLfloat)(i / 3), materials[i]);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 15.0, 0.0, 15.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'w': wire = !wire; break;
    case 'l': light_step = (light_step + 1) % 5; break;
    case 27: exit(0);
    default: return;
    }
    printf("wire %d light %d\n", wire, light_step);
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 200);
    glutCreateWindow(argv[0]);
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
