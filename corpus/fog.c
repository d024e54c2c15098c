/* fog.c — the red book's fog.c: five lit red spheres (glutSolidSphere) receding into grey fog.
 * Keys: f cycles GL_EXP, GL_EXP2 and GL_LINEAR fog, d/D change the density; the idle callback slides
 * the row of spheres. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static GLint fog_mode;
static GLfloat density = 0.35f, slide = 0.0f;

static void init(void)
{
    GLfloat position[] = {0.5, 0.5, 3.0, 0.0};
    GLfloat fog_color[4] = {0.5, 0.5, 0.5, 1.0};
    GLfloat mat[4] = {0.1745, 0.01175, 0.01175, 1.0}; /* the book declares mat[3]; GL reads four */
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
    mat[0] = 0.61424; mat[1] = 0.04136; mat[2] = 0.04136;
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
    mat[0] = 0.727811; mat[1] = 0.626959; mat[2] = 0.626959;
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.6 * 128.0);

    glEnable(GL_FOG);
    fog_mode = GL_EXP;
    glFogi(GL_FOG_MODE, fog_mode);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_DENSITY, density);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    glFogf(GL_FOG_START, 1.0);
    glFogf(GL_FOG_END, 5.0);
    glClearColor(0.5, 0.5, 0.5, 1.0);
}

static void render_sphere(GLfloat x, GLfloat y, GLfloat z)
{
    glPushMatrix();
    glTranslatef(x, y, z);
    glutSolidSphere(0.4, 16, 16);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 5; i++)
        render_sphere(-2.0f + (GLfloat)i + slide, -0.5f, -1.0f - (GLfloat)i);
    glutSwapBuffers();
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

static void idle(void)
{
    slide += 0.05f;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'f':
        fog_mode = fog_mode == GL_EXP ? GL_EXP2 : fog_mode == GL_EXP2 ? GL_LINEAR : GL_EXP;
        glFogi(GL_FOG_MODE, fog_mode);
        printf("fog mode %s\n", fog_mode == GL_EXP ? "GL_EXP" : fog_mode == GL_EXP2 ? "GL_EXP2" : "GL_LINEAR");
        break;
    case 'd': density += 0.1f; glFogf(GL_FOG_DENSITY, density); break;
    case 'D': density -= 0.1f; glFogf(GL_FOG_DENSITY, density); break;
    case 27: exit(0);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(250, 250);
    glutCreateWindow(argv[0]);
    init();
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
