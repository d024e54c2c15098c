/* stroke_text.c — display-list text, two ways (the red book's stroke.c and font.c): one display list per
 * character holding a GLUT stroke glyph (glutStrokeCharacter advances with glTranslatef), and one per
 * character holding a glBitmap glyph of the program's own; strings are drawn with glListBase +
 * glCallLists(GL_UNSIGNED_BYTE).  Keys: r rotates the stroke text, b toggles the bitmap line. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static GLuint stroke_base, bitmap_base;
static int rot = 0, show_bitmap = 1;

/* 8x8 rasters for "GL1.X " */
static const GLubyte rasters[6][8] = {
    {0x3C, 0x42, 0x82, 0x8E, 0x80, 0x80, 0x42, 0x3C}, /* G (rows bottom first) */
    {0xFE, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80}, /* L */
    {0x7C, 0x10, 0x10, 0x10, 0x10, 0x50, 0x30, 0x10}, /* 1 */
    {0x30, 0x30, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, /* . */
    {0x82, 0x44, 0x28, 0x10, 0x10, 0x28, 0x44, 0x82}, /* X */
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, /* space */
};
static const char raster_chars[] = "GL1.X ";

static void make_lists(void)
{
    stroke_base = glGenLists(128);
    for (int c = 32; c < 127; c++) {
        glNewList(stroke_base + (GLuint)c, GL_COMPILE);
        glutStrokeCharacter(GLUT_STROKE_ROMAN, c);
        glEndList();
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    bitmap_base = glGenLists(128);
    for (int i = 0; raster_chars[i]; i++) {
        glNewList(bitmap_base + (GLuint)(unsigned char)raster_chars[i], GL_COMPILE);
        glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, rasters[i]);
        glEndList();
    }
}

static void print_stroke(const char *s)
{
    glPushAttrib(GL_LIST_BIT);
    glListBase(stroke_base);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, s);
    glPopAttrib();
}

static void print_bitmap(const char *s)
{
    glListBase(bitmap_base);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, s);
    glListBase(0);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(10.0f, 110.0f, 0.0f);
    glRotatef((GLfloat)rot, 0.0f, 0.0f, 1.0f);
    glScalef(0.18f, 0.18f, 1.0f);
    print_stroke("Hello, GL!");
    glPopMatrix();
    glColor3f(1.0f, 0.8f, 0.2f);
    glPushMatrix();
    glTranslatef(10.0f, 70.0f, 0.0f);
    glScalef(0.12f, 0.12f, 1.0f);
    print_stroke("0123456789 ABCXYZ abcxyz");
    glPopMatrix();
    if (show_bitmap) {
        glColor3f(0.4f, 1.0f, 0.4f);
        glRasterPos2i(10, 20);
        print_bitmap("GL1.X GL1.X");
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'r': rot = (rot + 5) % 360; break;
    case 'b': show_bitmap = !show_bitmap; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(360, 160);
    glutCreateWindow("stroke_text");
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glShadeModel(GL_FLAT);
    make_lists();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
