/* tex_eye_linear — EYE_LINEAR texgen with planes given under one modelview (so they are multiplied by
 * its inverse at glTexGen time) and a cube drawn under another, next to OBJECT_LINEAR on S and
 * EYE_LINEAR on T with a 1D texture.  Presses on texture-facts §7: the stored eye plane
 * (_mesa_transform_vector, left to right), DP4 in reverse order, and 1D sampling (rho from |ds| only). */
#include "scene.h"
#include "scene_textures.h"
#include "scene_shapes.h"

static void draw(void)
{
    static GLubyte img[16 * 16 * 4], line[32 * 4];
    static const GLubyte a[4] = {255, 220, 60, 255}, b[4] = {20, 90, 200, 255};
    glClearColor(0.0f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    tex_checker(img, 16, 16, 4, a, b, 8u);
    tex_noise(line, 32, 1, 4, 9u);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    gluBuild1DMipmaps(GL_TEXTURE_1D, 4, 32, GL_RGBA, GL_UNSIGNED_BYTE, line);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);

    /* Left: EYE_LINEAR on S and T, planes set under a translated and rotated modelview. */
    glViewport(0, 0, 160, 120);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -1.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    static const GLfloat sp[4] = {0.8f, 0.1f, 0.3f, 0.5f}, tp[4] = {-0.2f, 0.9f, 0.25f, 0.25f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sp);
    glTexGenfv(GL_T, GL_EYE_PLANE, tp);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(40.0f, 1.0f, 1.0f, 0.0f);
    shape_cube(GL_QUADS, 1.0f, 0.9f, 0.8f);
    glFlush();

    /* Right: OBJECT_LINEAR on S with a 1D mipmapped texture. */
    glViewport(160, 0, 160, 120);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_GEN_T);
    static const GLfloat op[4] = {1.3f, 0.6f, -0.4f, 0.2f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, op);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
    glRotatef(-30.0f, 0.5f, 1.0f, 0.2f);
    shape_cube(GL_QUADS, 0.9f, 1.0f, 0.9f);
}

const struct scene scene_tex_eye_linear = {
    .name = "tex_eye_linear",
    .summary = "EYE_LINEAR texgen (planes under another modelview) and OBJECT_LINEAR with a 1D mipmap",
    .width = 320, .height = 120, .depth_bits = 24,
    .draw = draw,
};
