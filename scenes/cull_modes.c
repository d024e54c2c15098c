/* cull_modes — glCullFace FRONT, BACK, FRONT_AND_BACK with glFrontFace CCW and CW, one 80x80 viewport
 * each, plus culling off, a mirrored modelview (glScalef(-1,1,1) flips every winding) and a cube whose
 * back faces are culled with the depth test off.  Each panel has a CCW and a CW triangle, a strip that
 * folds over (its winding flips), a CCW quad and a CW polygon.  Presses on the facing sign in y-down. */
#include "scene.h"
#include "scene_shapes.h"

struct mode { GLboolean enable; GLenum face, front; float mirror; };

static const struct mode modes[7] = {
    {GL_FALSE, GL_BACK, GL_CCW, 1}, {GL_TRUE, GL_BACK, GL_CCW, 1}, {GL_TRUE, GL_BACK, GL_CW, 1},
    {GL_TRUE, GL_FRONT, GL_CCW, 1}, {GL_TRUE, GL_FRONT, GL_CW, 1}, {GL_TRUE, GL_FRONT_AND_BACK, GL_CCW, 1},
    {GL_TRUE, GL_BACK, GL_CCW, -1},
};

static void shapes(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, 0.2f);  /* CCW */
    glColor3f(1, 1, 0); glVertex2f(-0.1f, 0.3f);
    glColor3f(1, 0.5f, 0); glVertex2f(-0.5f, 0.9f);
    glColor3f(0, 0, 1); glVertex2f(0.1f, 0.3f);   /* CW */
    glColor3f(0, 1, 1); glVertex2f(0.5f, 0.9f);
    glColor3f(0, 0.5f, 1); glVertex2f(0.9f, 0.2f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP); /* CCW triangles, then it folds back: CW */
    static const float s[7][2] = {{-0.9f, -0.3f}, {-0.9f, 0.1f}, {-0.5f, -0.3f}, {-0.5f, 0.1f},
                                  {-0.1f, -0.3f}, {-0.7f, 0.05f}, {-0.3f, -0.25f}};
    for (int i = 0; i < 7; ++i) {
        glColor3f(0.2f + 0.12f * (float)i, 1.0f - 0.12f * (float)i, 0.3f);
        glVertex2fv(s[i]);
    }
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 0, 1); glVertex2f(0.1f, -0.3f); glVertex2f(0.9f, -0.3f);
    glColor3f(1, 1, 1); glVertex2f(0.9f, 0.1f); glVertex2f(0.1f, 0.1f);
    glEnd();
    glBegin(GL_POLYGON); /* CW */
    glColor3f(0.6f, 0.6f, 0.6f); glVertex2f(-0.6f, -0.5f);
    glColor3f(0.9f, 0.3f, 0.3f); glVertex2f(0.6f, -0.5f);
    glColor3f(0.3f, 0.9f, 0.3f); glVertex2f(0.7f, -0.9f);
    glColor3f(0.3f, 0.3f, 0.9f); glVertex2f(-0.7f, -0.9f);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 7; ++i) {
        glViewport(80 * (i % 4), 80 * (1 - i / 4), 80, 80);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glScalef(modes[i].mirror, 1.0f, 1.0f);
        if (modes[i].enable)
            glEnable(GL_CULL_FACE);
        else
            glDisable(GL_CULL_FACE);
        glCullFace(modes[i].face);
        glFrontFace(modes[i].front);
        shapes();
    }
    glViewport(240, 0, 80, 80);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(40.0f, 1.0f, -1.0f, 0.3f);
    shape_cube(GL_QUADS, 0.9f, 0.5f, 0.1f);
}

const struct scene scene_cull_modes = {
    .name = "cull_modes",
    .summary = "cull off/BACK/FRONT/FRONT_AND_BACK x CCW/CW, mirrored modelview, culled cube",
    .width = 320, .height = 160,
    .draw = draw,
};
