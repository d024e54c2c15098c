/* dlist_nested — display lists: matrices and colours compiled with geometry, nested glCallList, glCallLists
 * with glListBase and several index types, GL_COMPILE_AND_EXECUTE, a list redefined, and smooth GL_QUADS
 * and GL_QUAD_STRIP inside a list (whose diagonal depends on how the list's vertices are drawn). */
#include "scene.h"

static void coloured_quad(float x, float y, float s)
{
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(x, y);
    glColor3f(0, 1, 0); glVertex2f(x + s, y);
    glColor3f(0, 0, 1); glVertex2f(x + s, y + s * 0.8f);
    glColor3f(1, 1, 1); glVertex2f(x + s * 0.1f, y + s);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 150, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    const GLuint base = glGenLists(8);
    glNewList(base, GL_COMPILE);                    /* a quad with a rotation about its centre */
    glPushMatrix();
    glTranslatef(20, 20, 0);
    glRotatef(17, 0, 0, 1);
    coloured_quad(-15, -15, 30);
    glPopMatrix();
    glEndList();

    glNewList(base + 1, GL_COMPILE);                /* nested: calls base twice, moved */
    glCallList(base);
    glTranslatef(45, 0, 0);
    glCallList(base);
    glEndList();

    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);    /* drawn now, and again later */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 6; i++) {
        glColor3f(i / 6.0f, 1.0f - i / 6.0f, 0.5f);
        glVertex2f(110 + i * 12.0f, 10 + (i & 1) * 3.0f);
        glColor3f(0.2f, i / 6.0f, 1.0f);
        glVertex2f(112 + i * 12.0f, 40 - (i & 1) * 4.0f);
    }
    glEnd();
    glEndList();

    glNewList(base + 3, GL_COMPILE);                /* triangles and a fan with flat shading */
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 0); glVertex2f(30, 100);
    for (int i = 0; i <= 8; i++) {
        glColor3f(i / 8.0f, 0.3f, 1 - i / 8.0f);
        glVertex2f(30 + 25 * (i % 3 == 0 ? 1.0f : 0.8f) * (float)(i - 4) / 4.0f, 100 + (float)(i * i % 7) * 5.0f - 15);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    glEndList();

    glNewList(base + 4, GL_COMPILE);
    glColor3f(0.9f, 0.5f, 0.1f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0); glVertex2f(12, 0); glVertex2f(6, 10);
    glEnd();
    glTranslatef(14, 0, 0);
    glEndList();

    glCallList(base + 1);                           /* two quads at y ~ 20 */
    glLoadIdentity();
    glTranslatef(0, 45, 0);
    glCallList(base + 1);                           /* and again, higher */
    glLoadIdentity();
    glTranslatef(0, 90, 0);
    glCallList(base + 2);                           /* the strip, replayed at y+90 */
    glLoadIdentity();
    glCallList(base + 3);

    /* glCallLists with glListBase: five small triangles in a row, three index types. */
    glLoadIdentity();
    glTranslatef(80, 60, 0);
    glListBase(base);
    const GLubyte ub[] = { 4, 4 };
    glCallLists(2, GL_UNSIGNED_BYTE, ub);
    const GLushort us[] = { 4 };
    glCallLists(1, GL_UNSIGNED_SHORT, us);
    const GLint in[] = { 4, 4 };
    glCallLists(2, GL_INT, in);

    /* Redefine a list and call it. */
    glNewList(base + 4, GL_COMPILE);
    glColor3f(0.2f, 0.9f, 0.9f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0); glVertex2f(10, 12); glVertex2f(-4, 8);
    glEnd();
    glEndList();
    glLoadIdentity();
    glTranslatef(90, 130, 0);
    glCallList(base + 4);
    glDeleteLists(base, 8);
}

const struct scene scene_dlist_nested = {
    .name = "dlist_nested",
    .summary = "display lists: nesting, glCallLists/glListBase, COMPILE_AND_EXECUTE, quads in lists",
    .width = 200, .height = 150, .format = OSMESA_RGBA, .depth_bits = 24,
    .draw = draw,
};
