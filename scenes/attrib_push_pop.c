/* attrib_push_pop — drawing between glPushAttrib and glPopAttrib of many groups, nested, so that every
 * draw after a pop shows the restored state: lighting with a light moved under another modelview (the
 * pop brings back its eye-space position), blending and unfilled polygons, a texture bound and enabled
 * only inside a push, the current colour, a viewport/scissor corner cleared in another colour, fog and
 * point size in nested pushes, polygon stipple, wide stippled lines, and a push of GL_ALL_ATTRIB_BITS. */
#include "scene.h"

static void tri(float x, float y, float s, float z)
{
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(x - s, y - s, z);
    glNormal3f(0.5f, 0.0f, 0.866f);
    glVertex3f(x + s, y - s, z);
    glNormal3f(0.0f, 0.5f, 0.866f);
    glVertex3f(x, y + s, z);
    glEnd();
}

static void checker(void)
{
    GLubyte img[8 * 8 * 4];
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            GLubyte *p = &img[(j * 8 + i) * 4];
            const int on = (i ^ j) & 1;
            p[0] = on ? 240 : 30;
            p[1] = on ? 200 : 60;
            p[2] = on ? 40 : 180;
            p[3] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, 7);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void draw(void)
{
    glClearColor(0.1f, 0.12f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4, 4, -3, 3, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    const GLfloat pos[4] = { 1.0f, 1.0f, 2.0f, 0.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glColor3f(0.9f, 0.6f, 0.3f);

    /* lighting, moved light, then back to unlit */
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT | GL_TRANSFORM_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);      /* transformed by the rotation */
    glLoadIdentity();
    tri(-3.0f, 2.0f, 0.8f, 0.0f);
    glPopAttrib();
    tri(-1.2f, 2.0f, 0.8f, 0.0f);                 /* unlit, current colour */
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    tri(0.6f, 2.0f, 0.8f, 0.0f);                  /* the restored, rotated light position */
    glPopAttrib();

    /* blending and unfilled polygons */
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glColor4f(0.2f, 0.9f, 0.4f, 0.5f);
    tri(2.4f, 2.0f, 0.9f, 0.5f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    tri(2.4f, 2.0f, 0.6f, 0.6f);
    glPopAttrib();
    tri(-3.0f, 0.2f, 0.7f, 0.0f);                 /* filled, opaque, green-ish current colour */

    /* a texture only inside the push; the current colour pushed too */
    checker();
    glBindTexture(GL_TEXTURE_2D, 0);
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT | GL_CURRENT_BIT);
    glBindTexture(GL_TEXTURE_2D, 7);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2f(-2.0f, -0.6f);
    glTexCoord2f(1, 0); glVertex2f(-0.4f, -0.6f);
    glTexCoord2f(0.5f, 1); glVertex2f(-1.2f, 1.0f);
    glEnd();
    glPopAttrib();
    tri(0.2f, 0.2f, 0.7f, 0.0f);                  /* untextured, the colour from before the push */

    /* viewport and scissor: a cleared corner */
    glPushAttrib(GL_VIEWPORT_BIT | GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT);
    glViewport(110, 80, 40, 30);
    glScissor(110, 80, 40, 30);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.6f, 0.1f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(0.0f, 0.0f, 2.5f, 0.0f);
    glPopAttrib();
    tri(1.8f, 0.2f, 0.7f, 0.0f);                  /* full viewport again */

    /* fog and point size in nested pushes */
    glPushAttrib(GL_FOG_BIT | GL_ENABLE_BIT);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -2.0f);
    glFogf(GL_FOG_END, 3.0f);
    const GLfloat fog[4] = { 0.8f, 0.8f, 0.9f, 1.0f };
    glFogfv(GL_FOG_COLOR, fog);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; i++)
        glVertex3f(-3.4f + 0.5f * (float)i, -1.6f, -1.0f + 0.5f * (float)i);
    glEnd();
    glPopAttrib();
    glBegin(GL_POINTS);                           /* fogged, size 1 */
    for (int i = 0; i < 6; i++)
        glVertex3f(-3.4f + 0.5f * (float)i, -2.0f, -1.0f + 0.5f * (float)i);
    glEnd();
    glPopAttrib();

    /* polygon stipple */
    glPushAttrib(GL_POLYGON_STIPPLE_BIT | GL_ENABLE_BIT);
    GLubyte pat[128];
    for (int i = 0; i < 128; i++)
        pat[i] = (GLubyte)((i / 4) % 2 ? 0xCC : 0x33);
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    tri(0.2f, -1.8f, 0.8f, 0.0f);
    glPopAttrib();

    /* wide stippled lines, then plain ones */
    glPushAttrib(GL_LINE_BIT | GL_ENABLE_BIT);
    glLineWidth(3.0f);
    glLineStipple(2, 0xF0F0);
    glEnable(GL_LINE_STIPPLE);
    glBegin(GL_LINES);
    glVertex2f(1.2f, -1.2f); glVertex2f(3.6f, -1.6f);
    glEnd();
    glPopAttrib();
    glBegin(GL_LINES);
    glVertex2f(1.2f, -2.0f); glVertex2f(3.6f, -2.4f);
    glEnd();

    /* everything pushed: the state after the pop draws as before */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glColor3f(0.0f, 0.0f, 1.0f);
    glFrontFace(GL_CW);
    glEnable(GL_CULL_FACE);
    tri(3.4f, 0.2f, 0.4f, 0.0f);                  /* culled */
    glPopAttrib();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.2f); glVertex3f(2.8f, -0.4f, 0.2f);
    glColor3f(0.2f, 1.0f, 1.0f); glVertex3f(3.9f, -0.4f, 0.2f);
    glColor3f(1.0f, 0.2f, 1.0f); glVertex3f(3.3f, 0.8f, 0.2f);
    glEnd();
}

const struct scene scene_attrib_push_pop = {
    .name = "attrib_push_pop", .summary = "drawing between nested glPushAttrib/glPopAttrib of many groups",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
