/* checker.c — the red book's checker.c: a 64x64 checkerboard texture built in memory, GL_NEAREST
 * filtering, GL_DECAL, mapped onto a square facing the viewer and one tilted in perspective.  Keys: l
 * switches to GL_LINEAR filtering, r repeats the texture 2x (GL_REPEAT), m switches to GL_MODULATE with a
 * colour. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK_W 64
#define CHECK_H 64

static GLubyte check_image[CHECK_H][CHECK_W][4];
static GLuint tex_name;
static int linear = 0, repeat = 1, modulate = 0;

static void make_check_image(void)
{
    for (int i = 0; i < CHECK_H; i++)
        for (int j = 0; j < CHECK_W; j++) {
            int c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
            check_image[i][j][0] = (GLubyte)c;
            check_image[i][j][1] = (GLubyte)c;
            check_image[i][j][2] = (GLubyte)(c ? c : 96);
            check_image[i][j][3] = (GLubyte)255;
        }
}

static void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    make_check_image();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tex_name);
    glBindTexture(GL_TEXTURE_2D, tex_name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK_W, CHECK_H, 0, GL_RGBA, GL_UNSIGNED_BYTE, check_image);
}

static void display(void)
{
    GLfloat t = (GLfloat)repeat;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modulate ? GL_MODULATE : GL_DECAL);
    glBindTexture(GL_TEXTURE_2D, tex_name);
    glColor3f(1.0f, 0.6f, 0.3f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0);
    glTexCoord2f(0.0, t); glVertex3f(-2.0, 1.0, 0.0);
    glTexCoord2f(t, t); glVertex3f(0.0, 1.0, 0.0);
    glTexCoord2f(t, 0.0); glVertex3f(0.0, -1.0, 0.0);

    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0);
    glTexCoord2f(0.0, t); glVertex3f(1.0, 1.0, 0.0);
    glTexCoord2f(t, t); glVertex3f(2.41421, 1.0, -1.41421);
    glTexCoord2f(t, 0.0); glVertex3f(2.41421, -1.0, -1.41421);
    glEnd();
    glFlush();
    glDisable(GL_TEXTURE_2D);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -3.6);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'l':
        linear = !linear;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, linear ? GL_LINEAR : GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, linear ? GL_LINEAR : GL_NEAREST);
        break;
    case 'r': repeat = repeat == 1 ? 2 : 1; break;
    case 'm': modulate = !modulate; break;
    case 27: exit(0);
    default: return;
    }
    printf("linear %d repeat %d modulate %d\n", linear, repeat, modulate);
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
