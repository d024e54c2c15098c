/*
 * get_audit.c — every GL 1.1 state value (gl11_state_table.h) queried with glGetBooleanv,
 * glGetIntegerv, glGetFloatv, glGetDoublev and glIsEnabled, with the error after each call, in the
 * default state and after seeded random state changes (state_random.h), inside a display list being
 * compiled, and with vertex arrays, feedback and selection buffers set.  Built for mygl and for
 * OSMesa; compare_outputs.py compares the two outputs line by line.
 *
 * Each query writes into 16 slots pre-filled with a pattern, and every slot is printed, so the
 * number of values written is compared as well as the values.
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl11_state_table.h"
#include "state_random.h"

static int cases;

static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, 4); return u; }
static uint64_t dbits(double d) { uint64_t u; memcpy(&u, &d, 8); return u; }

static void query_all(const char *phase)
{
    printf("## %s\n", phase);
    for (int r = 0; r < GL11_STATE_COUNT; r++) {
        const GLenum p = gl11_state[r].pname;
        const char *n = gl11_state[r].name;
        /* one pattern-filled block, read as each of the four types in turn */
        union { GLboolean b[16]; GLint iv[16]; GLfloat f[16]; GLdouble d[16]; } slot[4];
        memset(slot, 0xcd, sizeof(slot));
        GLboolean *b = slot[0].b;
        GLint *iv = slot[1].iv;
        GLfloat *f = slot[2].f;
        GLdouble *d = slot[3].d;
        glGetBooleanv(p, b);
        const GLenum eb = glGetError();
        glGetIntegerv(p, iv);
        const GLenum ei = glGetError();
        glGetFloatv(p, f);
        const GLenum ef = glGetError();
        glGetDoublev(p, d);
        const GLenum ed = glGetError();
        const GLboolean en = glIsEnabled(p);
        const GLenum ee = glGetError();
        printf("%s:e %x %x %x %x %x\n", n, eb, ei, ef, ed, ee);
        printf("%s:enabled %d\n", n, en);
        printf("%s:b", n);
        for (int i = 0; i < 16; i++) printf(" %02x", b[i]);
        printf("\n%s:i", n);
        for (int i = 0; i < 16; i++) printf(" %08x", (unsigned)iv[i]);
        printf("\n%s:f", n);
        for (int i = 0; i < 16; i++) printf(" %08x", fbits(f[i]));
        printf("\n%s:d", n);
        for (int i = 0; i < 16; i++) printf(" %016llx", (unsigned long long)dbits(d[i]));
        printf("\n");
        cases += 5;
    }
}

int main(void)
{
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    const int w = 64, h = 48;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    unsigned char *buf = calloc((size_t)w * h, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        printf("context setup failed\n");
        return 1;
    }
    query_all("default state");
    rs_make_textures();
    for (int round = 0; round < 4; round++) {
        rnd_seed(1000u + (unsigned)round);
        for (int k = 0; k < RS_KINDS; k++)       /* every command at least once */
            rs_step(k);
        for (int k = 0; k < 150; k++)
            rs_step(-1);
        printf("after random state %d: err %x\n", round, glGetError());
        char phase[64];
        snprintf(phase, sizeof(phase), "random state %d", round);
        query_all(phase);
    }

    /* Client state, feedback and selection buffers, a list being compiled, pushed attributes. */
    static GLfloat array[64];
    static GLfloat fb[64];
    static GLuint sel[16];
    glVertexPointer(3, GL_FLOAT, 16, array);
    glColorPointer(4, GL_UNSIGNED_BYTE, 8, array);
    glNormalPointer(GL_SHORT, 12, array);
    glTexCoordPointer(2, GL_DOUBLE, 0, array);
    glIndexPointer(GL_INT, 4, array);
    glEdgeFlagPointer(2, array);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glFeedbackBuffer(64, GL_3D_COLOR, fb);
    glSelectBuffer(16, sel);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushAttrib(GL_LIGHTING_BIT);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glPushName(3);
    glNewList(7, GL_COMPILE_AND_EXECUTE);
    printf("setup: err %x\n", glGetError());
    query_all("client state, buffers, stacks, list compiling");
    glEndList();
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glPushName(2);
    query_all("selection mode");
    glRenderMode(GL_FEEDBACK);
    query_all("feedback mode");
    glRenderMode(GL_RENDER);
    glPopClientAttrib();
    glPopAttrib();
    glPopAttrib();
    printf("teardown: err %x\n", glGetError());
    query_all("after the pops");

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buf);
    printf("summary %d rows x 4 glGet variants + glIsEnabled in 9 states\n", GL11_STATE_COUNT);
    printf("cases %d\n", cases);
    return 0;
}
