/* tex_cube_rotating — six frames of a textured cube turning about (1, 1.5, 0.5) drawn side by side,
 * depth tested, mipmapped (GL_LINEAR_MIPMAP_LINEAR) with MODULATE over per-face colours.  Presses on
 * perspective-correct texcoords, per-quad LOD on faces at grazing angles and the quad split. */
#include "scene.h"
#include "scene_textures.h"

static void face(const float n[3], const float u[3], const float v[3], float r, float g, float b)
{
    static const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        const float a = st[k][0] * 2.0f - 1.0f, c = st[k][1] * 2.0f - 1.0f;
        glTexCoord2f(st[k][0] * 2.0f, st[k][1] * 2.0f);
        glVertex3f(n[0] + a * u[0] + c * v[0], n[1] + a * u[1] + c * v[1], n[2] + a * u[2] + c * v[2]);
    }
    glEnd();
}

static void draw(void)
{
    static GLubyte img[32 * 32 * 4];
    static const GLubyte a[4] = {250, 240, 200, 255}, b[4] = {150, 30, 20, 255};
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    tex_checker(img, 32, 32, 4, a, b, 3u);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, 4, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    static const float faces[6][3][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    static const float colours[6][3] = {{1, 0.6f, 0.6f}, {0.6f, 1, 0.6f}, {0.6f, 0.6f, 1},
                                        {1, 1, 0.5f}, {0.5f, 1, 1}, {1, 0.5f, 1}};
    for (int frame = 0; frame < 6; frame++) {
        glViewport((frame % 3) * 96, (frame / 3) * 96, 96, 96);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -4.0f);
        glRotatef(25.0f + 31.0f * (float)frame, 1.0f, 1.5f, 0.5f);
        for (int f = 0; f < 6; f++)
            face(faces[f][0], faces[f][1], faces[f][2], colours[f][0], colours[f][1], colours[f][2]);
    }
}

const struct scene scene_tex_cube_rotating = {
    .name = "tex_cube_rotating",
    .summary = "textured mipmapped cube, six rotation steps, MODULATE, depth 24",
    .width = 288, .height = 192, .depth_bits = 24,
    .draw = draw,
};
