/* frag_polygon_offset — hidden-line look with filled geometry: a lit-looking cube drawn filled with
 * polygon offset pushing it back, then its faces again as thin dark bands with LEQUAL depth; also the
 * llvmpipe quirk that GL_POLYGON_OFFSET_LINE alone offsets filled triangles. */
#include "frag_common.h"

static const float cube_v[8][3] = {
    { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 }, { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
};
static const int cube_f[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 1, 2, 6, 5 }, { 0, 4, 7, 3 } };

static void cube(float shade)
{
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glColor3f(shade * (0.3f + 0.1f * (float)f), shade * (0.5f - 0.05f * (float)f), shade * 0.6f);
        for (int k = 0; k < 4; k++)
            glVertex3fv(cube_v[cube_f[f][k]]);
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    for (int c = 0; c < 2; c++) {
        glLoadIdentity();
        glTranslatef(c ? 1.3f : -1.3f, 0.1f, -6);
        glRotatef(30.0f + 20.0f * (float)c, 1, 1, 0);
        glScalef(0.9f, 0.9f, 0.9f);
        glEnable(c ? GL_POLYGON_OFFSET_LINE : GL_POLYGON_OFFSET_FILL);   /* LINE alone offsets fills too */
        glPolygonOffset(1.0f, 1.0f);
        cube(1.0f);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_POLYGON_OFFSET_LINE);
        /* second pass: a slightly shrunk, dark copy shows where the offset won */
        glPushMatrix();
        glScalef(1.0f, 1.0f, 1.0f);
        cube(0.2f);
        glPopMatrix();
    }
    /* coplanar decal with a negative offset */
    glLoadIdentity();
    glTranslatef(0, -1.6f, -5);
    glRotatef(-70, 1, 0, 0);
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(-3, -2, 0); glVertex3f(3, -2, 0); glVertex3f(3, 2, 0); glVertex3f(-3, 2, 0);
    glEnd();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -2.0f);
    glColor3f(0.9f, 0.1f, 0.1f);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, 0); glVertex3f(1, -1, 0); glVertex3f(0, 1.2f, 0);
    glEnd();
}

const struct scene scene_frag_polygon_offset = {
    .name = "frag_polygon_offset", .summary = "polygon offset fill, the OFFSET_LINE-offsets-fills quirk, negative decal offset",
    .width = 200, .height = 150, .depth_bits = 24, .draw = draw,
};
