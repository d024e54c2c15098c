/* depth16_zfight — with a 16-bit depth buffer, two large planes far from the eye cross at a shallow
 * angle, and a third is drawn coplanar with the first under GL_LEQUAL.  The crossing line is ragged
 * exactly where the Z16 conversion rounds, so it presses on z interpolation and Z16 quantisation. */
#include "scene.h"

static void plane(float tilt, float r, float g, float b)
{
    glPushMatrix();
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(r, g, b);           glVertex3f(-30.0f, -30.0f, 0.0f);
    glColor3f(g, b, r);           glVertex3f(30.0f, -30.0f, 0.0f);
    glColor3f(b, r, g);           glVertex3f(-30.0f, 30.0f, 0.0f);
    glColor3f(r * 0.5f, g, b);    glVertex3f(30.0f, 30.0f, 0.0f);
    glEnd();
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, 1.0, 0.5, 400.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -120.0f);
    glRotatef(10.0f, 0.0f, 1.0f, 0.0f);
    plane(0.0f, 1.0f, 0.2f, 0.1f);
    plane(1.5f, 0.1f, 0.4f, 1.0f);
    glDepthFunc(GL_LEQUAL);
    glTranslatef(0.0f, 0.0f, 0.001f);
    plane(-0.7f, 0.2f, 1.0f, 0.2f);
}

const struct scene scene_depth16_zfight = {
    .name = "depth16_zfight",
    .summary = "shallow-angle plane crossings far away with 16-bit depth (Z16 rounding), GL_LEQUAL",
    .width = 160, .height = 160, .depth_bits = 16,
    .draw = draw,
};
