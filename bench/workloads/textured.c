/* textured — 512x512: a full-screen textured background quad and a rotating textured cube, one 256x256 RGBA
 * texture (seeded random tiles), GL_LINEAR filtering, GL_REPEAT, GL_MODULATE with a smooth colour, depth
 * test.  Needs texturing (glTexImage2D & co.), which may not be in mygl yet: the driver then skips it. */
#include "bench_harness.h"

#define TEX_SIZE 256
static GLubyte tex_pixels[TEX_SIZE][TEX_SIZE][4];
static GLuint tex_name;

static void textured_setup(void)
{
    uint32_t seed = 0x7e7e7e7eu;
    GLubyte tile[8][8][4];
    for (int ty = 0; ty < 8; ++ty)
        for (int tx = 0; tx < 8; ++tx)
            for (int c = 0; c < 4; ++c)
                tile[ty][tx][c] = (GLubyte)(c == 3 ? 255 : (bench_rand_u32(&seed) & 0xff));
    for (int y = 0; y < TEX_SIZE; ++y)
        for (int x = 0; x < TEX_SIZE; ++x)
            for (int c = 0; c < 4; ++c) {
                int shade = ((x ^ y) & 31) * 2;
                int v = tile[y / 32][x / 32][c] - (c == 3 ? 0 : shade);
                tex_pixels[y][x][c] = (GLubyte)(v < 0 ? 0 : v);
            }
    glGenTextures(1, &tex_name);
    glBindTexture(GL_TEXTURE_2D, tex_name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX_SIZE, TEX_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_pixels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void textured_frame(int index)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int face[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                   {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    static const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* background: identity matrices, far plane, texture repeated 3 times */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; ++k) {
        glColor3f(0.6f + 0.4f * st[k][0], 0.6f, 1.0f - 0.4f * st[k][1]);
        glTexCoord2f(3.0f * st[k][0], 3.0f * st[k][1]);
        glVertex3f(2.0f * st[k][0] - 1.0f, 2.0f * st[k][1] - 1.0f, 0.999f);
    }
    glEnd();
    /* the cube, perspective */
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(23.0f + 2.0f * (float)(index % 180), 1.0f, 2.0f, 0.5f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 4; ++k) {
            glTexCoord2fv(st[k]);
            glVertex3fv(v[face[f][k]]);
        }
    glEnd();
}

static const struct bench_workload workload = {
    .name = "textured", .width = 512, .height = 512, .depth_bits = 24,
    .setup = textured_setup, .frame = textured_frame, .probe_x = 256, .probe_y = 256,
};
BENCH_MAIN(workload)
