/* frag_alpha_foliage — alpha-tested "leaves": triangles with alpha ramps across them, cut by every
 * alpha function at reference values near k/255 and (k+1/2)/255, over a depth-tested ground, so
 * killed fragments must not write depth. */
#include "frag_common.h"

static void draw(void)
{
    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    uint32_t seed = 777;
    glClearColor(0.5f, 0.7f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    frag_ortho(200, 150);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_ALPHA_TEST);
    for (int i = 0; i < 90; i++) {
        const GLenum f = funcs[i % 8];
        float ref = scene_rand_range(&seed, 0, 1);
        if (i % 3 == 0)
            ref = (float)(int)(ref * 255.0f) / 255.0f;
        else if (i % 3 == 1)
            ref = ((float)(int)(ref * 255.0f) + 0.5f) / 255.0f;
        glAlphaFunc(f == GL_EQUAL || f == GL_NOTEQUAL ? GL_GREATER : f, ref);
        const float cx = scene_rand_range(&seed, 0, 200), cy = scene_rand_range(&seed, 20, 150);
        const float z = scene_rand_range(&seed, -0.9f, 0.9f);
        glBegin(GL_TRIANGLES);
        glColor4f(0.1f, scene_rand_range(&seed, 0.3f, 0.9f), 0.1f, 0.0f); glVertex3f(cx, cy, z);
        glColor4f(0.2f, 0.6f, 0.1f, 1.0f); glVertex3f(cx + scene_rand_range(&seed, -30, 30), cy - 25, z);
        glColor4f(0.3f, 0.8f, 0.2f, 0.6f); glVertex3f(cx + 25, cy + scene_rand_range(&seed, -25, 25), z);
        glEnd();
    }
    glAlphaFunc(GL_EQUAL, 128.0f / 255.0f);
    frag_flat_quad(0, 0, 200, 10, 0.6f, 0.4f, 0.2f, 128.0f / 255.0f);
    glAlphaFunc(GL_NOTEQUAL, 0.5f);
    frag_flat_quad(0, 10, 200, 20, 0.4f, 0.3f, 0.1f, 0.5f);
}

const struct scene scene_frag_alpha_foliage = {
    .name = "frag_alpha_foliage", .summary = "alpha test, every function, 8-bit compare near k/255, killed fragments keep depth",
    .width = 200, .height = 150, .depth_bits = 24, .draw = draw,
};
