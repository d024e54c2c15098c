/* lighting_dump.c: lit vertex colours and lighting state, printed for comparison.
 *
 * Built twice from this one source (OSMesa + GLU, and mygl) and compared line for line by
 * tests/matrix/compare_outputs.py (CTest lighting_vs_osmesa).
 *
 * Part 1 (state): a scripted series of glLight/glLightModel/glMaterial/glColorMaterial/glFog/glNormal/
 * glHint calls, valid and invalid, with every glGetError, glGetLight*, glGetMaterial*, glGet* and
 * glIsEnabled result printed.
 *
 * Part 3 (feedback): 600 random lit triangles under two-sided lighting through GL_FEEDBACK/GL_3D_COLOR,
 * CCW and CW, smooth and flat: back faces return the back colour.
 *
 * Part 4 (batches): glMaterial between glBegin and glEnd after complete blocks of the same batch,
 * read through GL_FEEDBACK.
 *
 * Part 2 (lighting): random cases.  Each case sets up a random modelview (rotations, translations,
 * uniform and general scales, gluLookAt, glLoadMatrix, glLoadIdentity) with the light positions and
 * spot directions given somewhere inside that sequence, 1-3 random lights (directional, positional with
 * any w, spot, attenuated), random front/back materials (shininess 0, 128, < 1, random), light model
 * (local viewer, two-sided, separate specular), colour material, GL_NORMALIZE / GL_RESCALE_NORMAL, fog,
 * a random normal given through one of the glNormal3 forms, sometimes a glMaterial between glBegin and
 * glEnd.  The lit vertex V is the provoking vertex of three flat-shaded triangles that fan around it and
 * cover a 1x1 viewport, one pixel of the frame per case; the pixel's RGBA8 value is printed, with the
 * light positions/directions and materials read back through glGetLightfv/glGetMaterialfv.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64
#define FRAMES 2

static unsigned long long n_cases;
static uint32_t rng = 0x1234567u;

static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}
static float frand(float lo, float hi) { return lo + (hi - lo) * (float)(rnd() >> 8) * (1.0f / 16777216.0f); }
static int irand(int n) { return (int)(rnd() % (uint32_t)n); }

static uint32_t fbits(float f) { uint32_t u; memcpy(&u, &f, sizeof u); return u; }

static void put_err(const char *tag) { printf("%s:e %x\n", tag, (unsigned)glGetError()); n_cases++; }

static void put_f(const char *tag, const GLfloat *v, int n)
{
    printf("%s:f", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)fbits(v[i]));
    putchar('\n');
    n_cases++;
}

static void put_i(const char *tag, const GLint *v, int n)
{
    printf("%s:i", tag);
    for (int i = 0; i < n; i++) printf(" %08lx", (unsigned long)(uint32_t)v[i]);
    putchar('\n');
    n_cases++;
}

/* ---- part 1: state ------------------------------------------------------------------------------- */

static const GLenum light_pnames[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                       GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                       GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION };
static const GLenum mat_pnames[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
                                     GL_COLOR_INDEXES };

static void dump_light(GLenum light)
{
    for (unsigned i = 0; i < sizeof light_pnames / sizeof light_pnames[0]; i++) {
        GLfloat f[4] = { -7, -7, -7, -7 };
        GLint iv[4] = { 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF };
        glGetLightfv(light, light_pnames[i], f);
        glGetLightiv(light, light_pnames[i], iv);
        printf("# light %x pname %x\n", light, light_pnames[i]);
        put_f("lightf", f, 4);
        put_i("lighti", iv, 4);
        put_err("err");
    }
}

static void dump_material(GLenum face)
{
    for (unsigned i = 0; i < sizeof mat_pnames / sizeof mat_pnames[0]; i++) {
        GLfloat f[4] = { -7, -7, -7, -7 };
        GLint iv[4] = { 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF };
        glGetMaterialfv(face, mat_pnames[i], f);
        glGetMaterialiv(face, mat_pnames[i], iv);
        printf("# material %x pname %x\n", face, mat_pnames[i]);
        put_f("matf", f, 4);
        put_i("mati", iv, 4);
        put_err("err");
    }
}

static const GLenum get_names[] = {
    GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT7, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, GL_COLOR_MATERIAL, GL_COLOR_MATERIAL_FACE,
    GL_COLOR_MATERIAL_PARAMETER, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_FOG, GL_FOG_MODE, GL_FOG_DENSITY,
    GL_FOG_START, GL_FOG_END, GL_FOG_INDEX, GL_FOG_COLOR, GL_FOG_COORD_SRC, GL_FOG_HINT, GL_CURRENT_NORMAL,
    GL_CURRENT_FOG_COORD, GL_MAX_LIGHTS, GL_SHADE_MODEL, GL_PERSPECTIVE_CORRECTION_HINT,
};

static void dump_gets(void)
{
    for (unsigned i = 0; i < sizeof get_names / sizeof get_names[0]; i++) {
        GLfloat f[4] = { -7, -7, -7, -7 };
        GLint iv[4] = { 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF, 0x5EADBEEF };
        GLboolean b[4] = { 9, 9, 9, 9 };
        glGetFloatv(get_names[i], f);
        glGetIntegerv(get_names[i], iv);
        glGetBooleanv(get_names[i], b);
        printf("# get %x\n", get_names[i]);
        put_f("getf", f, 4);
        put_i("geti", iv, 4);
        GLint bi[4] = { b[0], b[1], b[2], b[3] };
        put_i("getb", bi, 4);
        put_err("err");
    }
    static const GLenum caps[] = { GL_LIGHTING, GL_LIGHT0, GL_LIGHT3, GL_LIGHT7, GL_LIGHT0 + 8, GL_COLOR_MATERIAL,
                                   GL_NORMALIZE, GL_RESCALE_NORMAL, GL_FOG };
    for (unsigned i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        GLint v = glIsEnabled(caps[i]);
        printf("# isenabled %x\n", caps[i]);
        put_i("isen", &v, 1);
        put_err("err");
    }
}

static void state_part(void)
{
    printf("## defaults\n");
    for (int l = 0; l < 8; l++)
        dump_light(GL_LIGHT0 + l);
    dump_light(GL_LIGHT0 + 8);
    dump_material(GL_FRONT);
    dump_material(GL_BACK);
    dump_material(GL_FRONT_AND_BACK);
    dump_gets();

    printf("## glLight validation\n");
    const GLfloat v4[4] = { 0.25f, -0.5f, 2.0f, 0.75f };
    glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v4); put_err("light8");
    glLightfv(GL_LIGHT0 - 1, GL_AMBIENT, v4); put_err("light-1");
    glLightfv(GL_LIGHT1, GL_SHININESS, v4); put_err("badpname");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -1.0f); put_err("exp-1");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.5f); put_err("exp128.5");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0f); put_err("exp128");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.5f); put_err("cut90.5");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -0.5f); put_err("cut-0.5");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179.0f); put_err("cut179");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 33.3f); put_err("cut33");
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 90.0f); put_err("cut90");
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180.0f); put_err("cut180");
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, -0.1f); put_err("k0neg");
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -0.1f); put_err("k1neg");
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.7f); put_err("k2");
    glLightf(GL_LIGHT1, GL_AMBIENT, 0.5f); put_err("lightf_ambient");
    glLighti(GL_LIGHT2, GL_DIFFUSE, 0x40000000); put_err("lighti_diffuse");
    const GLint iv4[4] = { 0x7fffffff, -0x7fffffff - 1, 0x12345678, 0 };
    glLightiv(GL_LIGHT3, GL_SPECULAR, iv4); put_err("lightiv_spec");
    const GLint ipos[4] = { 3, -4, 5, 1 };
    glLightiv(GL_LIGHT3, GL_POSITION, ipos); put_err("lightiv_pos");
    glLighti(GL_LIGHT3, GL_SPOT_EXPONENT, 7); put_err("lighti_exp");
    glLighti(GL_LIGHT3, GL_SPOT_CUTOFF, 45); put_err("lighti_cut");
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glRotatef(33.0f, 0.3f, -0.7f, 0.2f);
    glTranslatef(1.5f, -2.0f, 0.25f);
    glScalef(1.5f, 0.5f, 2.0f);
    const GLfloat pos[4] = { 1.25f, -3.5f, 0.75f, 1.0f };
    const GLfloat dir[4] = { 0.3f, 0.4f, -0.8f, 0.0f };
    glLightfv(GL_LIGHT4, GL_POSITION, pos); put_err("pos_mv");
    glLightfv(GL_LIGHT4, GL_SPOT_DIRECTION, dir); put_err("dir_mv");
    const GLfloat pos0[4] = { -0.5f, 0.25f, 1.0f, 0.0f };
    glLightfv(GL_LIGHT5, GL_POSITION, pos0); put_err("pos_dir");
    glPopMatrix();
    glBegin(GL_TRIANGLES);
    glLightfv(GL_LIGHT1, GL_AMBIENT, v4);
    glEnd();
    put_err("light_in_begin");
    for (int l = 1; l < 6; l++)
        dump_light(GL_LIGHT0 + l);

    printf("## glLightModel\n");
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 5.0f); put_err("cc_bad");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); put_err("cc_sep");
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 5); put_err("lv");
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5f); put_err("ts");
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4); put_err("amb");
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f); put_err("ambf");
    glLightModeli(GL_FOG, 1); put_err("badmodel");
    const GLint ia[4] = { 0x40000000, -0x40000000, 0x7fffffff, 5 };
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, ia); put_err("ambi");
    dump_gets();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4); put_err("amb");
    dump_gets();

    printf("## glMaterial\n");
    glMaterialf(GL_FRONT, GL_SHININESS, 129.0f); put_err("shin129");
    glMaterialf(GL_FRONT, GL_SHININESS, -1.0f); put_err("shin-1");
    glMaterialf(GL_FRONT, GL_SHININESS, 12.5f); put_err("shin12.5");
    glMaterialf(GL_BACK, GL_SHININESS, 99.5f); put_err("shin99.5");
    /* glMaterialf/glMateriali with a vector name read uninitialised memory in Mesa: not tested. */
    glMaterialfv(GL_LIGHT0, GL_AMBIENT, v4); put_err("badface");
    glMaterialfv(GL_FRONT, GL_POSITION, v4); put_err("badpname");
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, v4); put_err("emis");
    const GLfloat idx[4] = { 2.5f, 3.49f, -1.5f, 9.0f };
    glMaterialfv(GL_BACK, GL_COLOR_INDEXES, idx); put_err("indexes");
    glMateriali(GL_FRONT, GL_SHININESS, 77); put_err("shini");
    glMaterialiv(GL_FRONT, GL_SPECULAR, iv4); put_err("mativ_spec");
    const GLfloat ad[4] = { 0.1f, 0.2f, 0.3f, 0.4f };
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, ad); put_err("ad");
    dump_material(GL_FRONT);
    dump_material(GL_BACK);

    printf("## glColorMaterial\n");
    glColorMaterial(GL_FRONT, GL_SHININESS); put_err("cm_shin");
    glColorMaterial(GL_LIGHT0, GL_AMBIENT); put_err("cm_face");
    glColorMaterial(GL_FRONT, GL_POSITION); put_err("cm_mode");
    glColor4f(0.9f, 0.8f, 0.7f, 0.6f);
    glColorMaterial(GL_BACK, GL_EMISSION); put_err("cm_back_emis");
    dump_material(GL_BACK);
    glEnable(GL_COLOR_MATERIAL); put_err("cm_enable");
    dump_material(GL_BACK);
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    dump_material(GL_BACK);
    glColorMaterial(GL_FRONT, GL_SPECULAR); put_err("cm_front_spec");
    dump_material(GL_FRONT);
    glMaterialfv(GL_FRONT, GL_SPECULAR, v4); put_err("mat_tracked");
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v4); put_err("mat_untracked");
    dump_material(GL_FRONT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.5f, 0.25f, 0.125f);
    glVertex3f(0, 0, 0);
    glColor3f(0.75f, 0.5f, 0.25f);
    glVertex3f(0, 0, 0);
    glEnd();
    dump_material(GL_FRONT);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.3f, 0.3f, 0.3f);
    dump_material(GL_FRONT);
    dump_gets();

    printf("## glMaterial inside glBegin/glEnd\n");
    glBegin(GL_TRIANGLES);
    glMaterialf(GL_FRONT, GL_SHININESS, 3.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, ad);
    glGetError();
    glEnd();
    put_err("mat_in_begin");
    dump_material(GL_FRONT);
    dump_material(GL_BACK);

    printf("## glNormal conversions\n");
    static const GLbyte bs[] = { -128, -127, -1, 0, 1, 63, 126, 127 };
    for (unsigned i = 0; i + 2 < sizeof bs; i++) {
        glNormal3b(bs[i], bs[i + 1], bs[i + 2]);
        GLfloat n[3];
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("nb", n, 3);
        const GLbyte bv[3] = { bs[i + 2], bs[i], bs[i + 1] };
        glNormal3bv(bv);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("nbv", n, 3);
    }
    static const GLshort ss[] = { -32768, -32767, -1, 0, 1, 12345, 32766, 32767 };
    for (unsigned i = 0; i + 2 < sizeof ss / sizeof ss[0]; i++) {
        glNormal3s(ss[i], ss[i + 1], ss[i + 2]);
        GLfloat n[3];
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("ns", n, 3);
        glNormal3sv(&ss[i]);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("nsv", n, 3);
    }
    static const GLint is[] = { -2147483647 - 1, -2147483647, -1, 0, 1, 123456789, 2147483646, 2147483647 };
    for (unsigned i = 0; i + 2 < sizeof is / sizeof is[0]; i++) {
        glNormal3i(is[i], is[i + 1], is[i + 2]);
        GLfloat n[3];
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("ni", n, 3);
        glNormal3iv(&is[i]);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("niv", n, 3);
    }
    glNormal3d(0.1, 1e-40, -3e38);
    {
        GLfloat n[3];
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("nd", n, 3);
        const GLdouble dv[3] = { 1.0 / 3.0, -2.0 / 3.0, 1e300 };
        glNormal3dv(dv);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("ndv", n, 3);
        const GLfloat fv[3] = { 0.5f, -0.25f, 4.0f };
        glNormal3fv(fv);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        put_f("nfv", n, 3);
    }

    printf("## glFog\n");
    glFogi(GL_FOG_MODE, GL_LINEAR); put_err("mode_linear");
    glFogf(GL_FOG_MODE, 3.0f); put_err("mode_bad");
    glFogf(GL_FOG_DENSITY, -0.5f); put_err("density_neg");
    glFogf(GL_FOG_DENSITY, 0.35f); put_err("density");
    glFogf(GL_FOG_START, -2.5f); put_err("start");
    glFogi(GL_FOG_END, 7); put_err("end");
    glFogf(GL_FOG_INDEX, 3.5f); put_err("index");
    const GLfloat fc[4] = { 1.5f, -0.25f, 0.5f, 0.75f };
    glFogfv(GL_FOG_COLOR, fc); put_err("color");
    dump_gets();
    const GLint fci[4] = { 0x40000000, -0x40000000, 0x7fffffff, 0 };
    glFogiv(GL_FOG_COLOR, fci); put_err("colori");
    glFogf(GL_FOG_COLOR, 0.5f); put_err("colorf");
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD); put_err("src_coord");
    glFogi(GL_FOG_COORD_SRC, GL_LINEAR); put_err("src_bad");
    glFogf(GL_LIGHTING, 1.0f); put_err("fog_bad");
    glHint(GL_FOG_HINT, GL_NICEST); put_err("hint_fog");
    glHint(GL_FOG_HINT, GL_LINEAR); put_err("hint_badmode");
    glHint(GL_FOG, GL_NICEST); put_err("hint_badtarget");
    glFogCoordf(-3.25f);
    dump_gets();
    glFogCoordd(2.5);
    dump_gets();

    printf("## enables\n");
    glEnable(GL_LIGHT0 + 8); put_err("en_light8");
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT7); glEnable(GL_NORMALIZE); glEnable(GL_RESCALE_NORMAL);
    glEnable(GL_FOG); glEnable(GL_COLOR_MATERIAL); put_err("enables");
    dump_gets();
    glDisable(GL_LIGHTING); glDisable(GL_LIGHT7); glDisable(GL_NORMALIZE); glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_FOG); glDisable(GL_COLOR_MATERIAL); put_err("disables");
    dump_gets();
}

static void rand_dir(GLfloat d[3]);
static float frand(float lo, float hi);

/* ---- part 3: feedback colours of two-sided lighting ------------------------------------------------- */

/* GL_FEEDBACK returns COL0, or BFC0 for back-facing triangles under two-sided lighting (the draw module's
 * twoside stage runs before feedback: llvmpipe-lighting-facts §0.1). */
static void feedback_part(void)
{
    static GLfloat fb[60000];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, W, H);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat bd[4] = { 0.1f, 0.9f, 0.3f, 1.0f }, fs[4] = { 0.7f, 0.7f, 0.7f, 1.0f };
    glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, fs);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glFeedbackBuffer(60000, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    for (int i = 0; i < 600; i++) {
        if (i == 300) glFrontFace(GL_CW);
        if (i == 450) glShadeModel(GL_FLAT);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++) {
            GLfloat n[3];
            rand_dir(n);
            glNormal3fv(n);
            const float x = frand(-1, 1), y = frand(-1, 1);
            glVertex3f(x, y, 0.0f);
        }
        glEnd();
    }
    const GLint n = glRenderMode(GL_RENDER);
    printf("# feedback values\n");
    put_i("fbcount", &n, 1);
    for (GLint i = 0; i + 8 <= n; i += 8)
        put_f("fb", &fb[i], 8);
    glFrontFace(GL_CCW);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    put_err("feedback");
}

/* ---- part 4: glMaterial between glBegin and glEnd splits the batch ----------------------------------- */

static void fb_triangle(void)
{
    for (int k = 0; k < 3; k++) {
        GLfloat n[3];
        rand_dir(n);
        glNormal3fv(n);
        const float x = frand(-1, 1), y = frand(-1, 1);
        glVertex3f(x, y, 0.0f);
    }
}

/* Blocks before the first per-vertex glMaterial of a batch are drawn with the material uniform (Mesa's
 * vbo upgrades its vertex format and draws them first); the ones after see it per vertex, which for the
 * shininess means the real LIT with exponent 0 instead of the degenerate one. */
static void material_batch_part(void)
{
    static GLfloat fb[60000];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat lp[4] = { 1.0f, 0.0f, -0.6f, 0.0f }, sp[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glMaterialfv(GL_FRONT, GL_SPECULAR, sp);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    for (int mode = 0; mode < 2; mode++) {
        glFeedbackBuffer(60000, GL_3D_COLOR, fb);
        glRenderMode(GL_FEEDBACK);
        for (int rep = 0; rep < 8; rep++) {
            glBegin(GL_TRIANGLES);
            for (int i = 0; i < 8; i++)
                fb_triangle();
            glEnd();
            glBegin(GL_TRIANGLES);
            fb_triangle();
            if (mode == 0) {
                glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
            } else {
                const GLfloat e[4] = { 0.02f * (float)rep, 0.0f, 0.01f, 1.0f };
                glMaterialfv(GL_FRONT, GL_EMISSION, e);
            }
            for (int i = 0; i < 8; i++)
                fb_triangle();
            glEnd();
            glBegin(GL_TRIANGLES);
            for (int i = 0; i < 8; i++)
                fb_triangle();
            glEnd();
            glFlush();
        }
        const GLint n = glRenderMode(GL_RENDER);
        printf("# material batch mode %d\n", mode);
        put_i("mbcount", &n, 1);
        for (GLint i = 0; i + 8 <= n; i += 8)
            put_f("mb", &fb[i], 8);
    }
    glDisable(GL_LIGHT0);
    put_err("material_batch");
}

/* ---- part 2: lit pixels -------------------------------------------------------------------------- */

static void rand_color(GLfloat c[4], float lo, float hi)
{
    for (int i = 0; i < 4; i++)
        c[i] = frand(lo, hi);
}

static void rand_dir(GLfloat d[3])
{
    for (;;) {
        for (int i = 0; i < 3; i++)
            d[i] = frand(-1, 1);
        const float l = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (l > 0.05f && l <= 1.0f)
            return;
    }
}

/* 4x4 inverse (double, Gauss-Jordan), column-major. */
static int invert4(double out[16], const double m[16])
{
    double a[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = m[c * 4 + r];
            a[r][4 + c] = r == c;
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c]))
                p = r;
        if (fabs(a[p][c]) < 1e-12)
            return 0;
        for (int k = 0; k < 8; k++) {
            const double t = a[c][k];
            a[c][k] = a[p][k];
            a[p][k] = t;
        }
        const double s = 1.0 / a[c][c];
        for (int k = 0; k < 8; k++)
            a[c][k] *= s;
        for (int r = 0; r < 4; r++)
            if (r != c) {
                const double f = a[r][c];
                for (int k = 0; k < 8; k++)
                    a[r][k] -= f * a[c][k];
            }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out[c * 4 + r] = a[r][4 + c];
    return 1;
}

struct light_setup {
    GLenum id;
    GLfloat pos[4], dir[3];
};

static void random_modelview_op(void)
{
    switch (irand(9)) {
    case 0:
    case 1: {
        GLfloat a[3];
        rand_dir(a);
        const float ang = frand(-180, 180);
        glRotatef(ang, a[0], a[1], a[2]);
        break;
    }
    case 2: {
        const int ax = irand(3);
        const float ang = frand(-180, 180);
        glRotatef(ang, ax == 0, ax == 1, ax == 2);
        break;
    }
    case 3: {
        const float x = frand(-2, 2), y = frand(-2, 2), z = frand(-2, 2);
        glTranslatef(x, y, z);
        break;
    }
    case 4: {
        const int k = irand(4);
        const float s = k == 0 ? 1.0f : (k == 1 ? -1.0f : frand(0.4f, 2.5f));
        glScalef(s, s, s);
        break;
    }
    case 5: {
        const float x = frand(0.4f, 2.5f), y = frand(0.4f, 2.5f), z = frand(0.4f, 2.5f);
        glScalef(irand(4) ? x : -x, y, z);
        break;
    }
    case 6: {
        double e[3], c[3];
        for (int i = 0; i < 3; i++) {
            e[i] = frand(-4, 4);
            c[i] = frand(-1, 1);
        }
        GLfloat u[3];
        rand_dir(u);
        gluLookAt(e[0], e[1], e[2], c[0], c[1], c[2], u[0], u[1], u[2]);
        break;
    }
    case 7: {
        GLfloat m[16];
        for (int i = 0; i < 16; i++)
            m[i] = (i % 5 == 0) ? frand(0.6f, 1.6f) : frand(-0.4f, 0.4f);
        m[3] = m[7] = m[11] = 0.0f;
        m[15] = 1.0f;
        if (irand(2))
            glLoadMatrixf(m);
        else
            glMultMatrixf(m);
        break;
    }
    default:
        glLoadIdentity();
        break;
    }
}

static void random_normal(void)
{
    switch (irand(6)) {
    case 0: {
        GLbyte b[3];
        for (int i = 0; i < 3; i++)
            b[i] = (GLbyte)(irand(256) - 128);
        if (irand(2)) glNormal3b(b[0], b[1], b[2]); else glNormal3bv(b);
        break;
    }
    case 1: {
        GLshort s[3];
        for (int i = 0; i < 3; i++)
            s[i] = (GLshort)(irand(65536) - 32768);
        if (irand(2)) glNormal3s(s[0], s[1], s[2]); else glNormal3sv(s);
        break;
    }
    case 2: {
        GLint v[3];
        for (int i = 0; i < 3; i++)
            v[i] = (GLint)rnd();
        if (irand(2)) glNormal3i(v[0], v[1], v[2]); else glNormal3iv(v);
        break;
    }
    case 3: {
        GLdouble d[3];
        for (int i = 0; i < 3; i++)
            d[i] = frand(-1.5f, 1.5f);
        if (irand(2)) glNormal3d(d[0], d[1], d[2]); else glNormal3dv(d);
        break;
    }
    default: {
        GLfloat n[3];
        rand_dir(n);
        const float s = irand(2) ? 1.0f / sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) : frand(0.3f, 2.0f);
        for (int i = 0; i < 3; i++)
            n[i] *= s;
        if (irand(2)) glNormal3f(n[0], n[1], n[2]); else glNormal3fv(n);
        break;
    }
    }
}

static void random_material(GLenum face)
{
    GLfloat c[4];
    rand_color(c, 0, 1); glMaterialfv(face, GL_AMBIENT, c);
    rand_color(c, 0, 1); glMaterialfv(face, GL_DIFFUSE, c);
    rand_color(c, 0, 1); glMaterialfv(face, GL_SPECULAR, c);
    rand_color(c, 0, irand(3) ? 0.3f : 1.0f); glMaterialfv(face, GL_EMISSION, c);
    const int k = irand(10);
    const float shin = k < 3 ? 0.0f : k == 3 ? 128.0f : k == 4 ? frand(0, 1) : frand(1, 128);
    glMaterialf(face, GL_SHININESS, shin);
}

static const GLenum cm_modes[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE };

/* What decides the vertex and fragment programs llvmpipe compiles: fixed for a row of cases, so that
 * each program is compiled once per row instead of once per case. */
struct structure {
    int nl;
    GLenum id[3];
    int kind[3];          /* 0 directional, 1 w = 1, 2 random w > 0, 3 w < 0 */
    bool spot[3], att[3];
    bool local_viewer, two_side, separate, normalize, rescale, fog, mat_inside;
    int shin_kind;        /* 0: both zero, 1: random */
    int cm;               /* -1 off, else mode index; cm_face */
    GLenum cm_face, fog_mode, fog_src;
};

static void random_structure(struct structure *st)
{
    /* Lights: 1-3 of the eight. */
    static const GLenum pool[] = { GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6,
                                   GL_LIGHT7 };
    st->nl = 1 + irand(3);
    bool used[8] = { false };
    for (int i = 0; i < st->nl; i++) {
        int j;
        do j = irand(8); while (used[j]);
        used[j] = true;
        st->id[i] = pool[j];
        st->kind[i] = irand(4);
        st->spot[i] = irand(3) == 0;
        st->att[i] = irand(5) < 2;
    }
    st->local_viewer = irand(4) == 0;
    st->two_side = irand(5) < 2;
    st->separate = irand(10) < 3;
    st->normalize = irand(10) < 3;
    st->rescale = irand(10) < 3;
    st->shin_kind = irand(4) == 0 ? 0 : 1;
    st->cm = irand(4) == 0 ? irand(5) : -1;
    /* glColorMaterial(GL_BACK) with two-sided lighting is broken in Mesa (lighting facts §5.3). */
    st->cm_face = irand(2) ? GL_FRONT : GL_FRONT_AND_BACK;
    st->fog = irand(5) == 0;
    static const GLenum modes[] = { GL_LINEAR, GL_EXP, GL_EXP2 };
    st->fog_mode = modes[irand(3)];
    st->fog_src = irand(4) == 0 ? GL_FOG_COORD : GL_FRAGMENT_DEPTH;
    st->mat_inside = irand(8) == 0;
}

static void one_case(const struct structure *st, int px, int py)
{
    struct light_setup ls[3];
    const int nl = st->nl;
    for (int i = 0; i < nl; i++)
        ls[i].id = st->id[i];
    for (int l = 0; l < 8; l++)
        glDisable(GL_LIGHT0 + l);

    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glPushMatrix();
    const int nops = irand(5);
    const int light_at = irand(nops + 1);
    for (int op = 0; op <= nops; op++) {
        if (op == light_at) {
            for (int i = 0; i < nl; i++) {
                struct light_setup *s = &ls[i];
                const int kind = st->kind[i];
                rand_dir(s->pos);
                if (kind == 0) {
                    s->pos[3] = 0.0f;
                } else {
                    for (int k = 0; k < 3; k++)
                        s->pos[k] *= 4.0f;
                    s->pos[3] = kind == 1 ? 1.0f : kind == 2 ? frand(0.3f, 2.0f) : -frand(0.5f, 2.0f);
                }
                glLightfv(s->id, GL_POSITION, s->pos);
                rand_dir(s->dir);
                glLightfv(s->id, GL_SPOT_DIRECTION, s->dir);
            }
        }
        if (op < nops)
            random_modelview_op();
    }
    for (int i = 0; i < nl; i++) {
        const GLenum id = ls[i].id;
        GLfloat c[4];
        glEnable(id);
        rand_color(c, 0, 0.5f); glLightfv(id, GL_AMBIENT, c);
        rand_color(c, 0, 1); glLightfv(id, GL_DIFFUSE, c);
        rand_color(c, 0, 1); glLightfv(id, GL_SPECULAR, c);
        if (st->spot[i]) {
            const int k = irand(4);
            glLightf(id, GL_SPOT_CUTOFF, k == 0 ? 90.0f : frand(5, 89));
            glLightf(id, GL_SPOT_EXPONENT, k == 1 ? 0.0f : k == 2 ? 128.0f : frand(0, 30));
        } else {
            glLightf(id, GL_SPOT_CUTOFF, 180.0f);
        }
        if (st->att[i]) {
            glLightf(id, GL_CONSTANT_ATTENUATION, frand(0.2f, 2));
            glLightf(id, GL_LINEAR_ATTENUATION, frand(0, 1));
            glLightf(id, GL_QUADRATIC_ATTENUATION, frand(0, 0.5f));
        } else {
            glLightf(id, GL_CONSTANT_ATTENUATION, 1.0f);
            glLightf(id, GL_LINEAR_ATTENUATION, 0.0f);
            glLightf(id, GL_QUADRATIC_ATTENUATION, 0.0f);
        }
    }
    GLfloat amb[4];
    rand_color(amb, 0, 0.4f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st->local_viewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, st->two_side);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, st->separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    random_material(GL_FRONT);
    random_material(GL_BACK);
    if (irand(4) == 0)
        random_material(GL_FRONT_AND_BACK);
    if (st->shin_kind == 0)
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    if (st->cm >= 0) {
        glColorMaterial(st->cm_face, cm_modes[st->cm]);
        glEnable(GL_COLOR_MATERIAL);
    }
    if (st->normalize) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
    if (st->rescale) glEnable(GL_RESCALE_NORMAL); else glDisable(GL_RESCALE_NORMAL);
    if (st->fog) {
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, st->fog_mode);
        glFogf(GL_FOG_DENSITY, frand(0, 1.5f));
        glFogf(GL_FOG_START, frand(-2, 2));
        glFogf(GL_FOG_END, frand(1, 8));
        GLfloat fc[4];
        rand_color(fc, 0, 1);
        glFogfv(GL_FOG_COLOR, fc);
        glFogi(GL_FOG_COORD_SRC, st->fog_src);
    } else {
        glDisable(GL_FOG);
    }

    /* Where V lands: an orthographic volume around its eye position. */
    GLfloat mvf[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mvf);
    double mv[16], inv[16];
    for (int i = 0; i < 16; i++)
        mv[i] = mvf[i];
    if (!invert4(inv, mv)) {
        glLoadIdentity();
        for (int i = 0; i < 16; i++)
            mv[i] = inv[i] = (i % 5 == 0);
    }
    GLfloat obj[3];
    for (int i = 0; i < 3; i++)
        obj[i] = frand(-2, 2);
    double eye[3];
    for (int r = 0; r < 3; r++)
        eye[r] = mv[r] * obj[0] + mv[4 + r] * obj[1] + mv[8 + r] * obj[2] + mv[12 + r];
    double R = 1.0;
    for (int r = 0; r < 3; r++)
        if (2.0 * fabs(eye[r]) + 1.0 > R)
            R = 2.0 * fabs(eye[r]) + 1.0;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-R, R, -R, R, -R, R);
    glMatrixMode(GL_MODELVIEW);
    glViewport(px, py, 1, 1);
    const bool cw = irand(2);
    glFrontFace(irand(2) ? GL_CW : GL_CCW);

    /* The fan corners in eye space, back to object space. */
    const double D = 4.0 * R;
    double corner[3][2] = { { -D, -D }, { D, -D }, { 0, D } };
    GLfloat cobj[3][3];
    for (int c = 0; c < 3; c++) {
        const double e[4] = { corner[c][0], corner[c][1], eye[2], 1.0 };
        for (int r = 0; r < 3; r++)
            cobj[c][r] = (GLfloat)(inv[r] * e[0] + inv[4 + r] * e[1] + inv[8 + r] * e[2] + inv[12 + r] * e[3]);
    }
    GLfloat vcol[4];
    rand_color(vcol, 0, 1);
    const bool mat_inside = st->mat_inside;
    GLfloat inside_em[4];
    rand_color(inside_em, 0, 0.5f);
    const float inside_shin = irand(2) ? 0.0f : frand(0, 64);
    const GLfloat fogc = frand(-6, 6);
    random_normal();
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 3; t++) {
        const int a = cw ? (t + 1) % 3 : t, b = cw ? t : (t + 1) % 3;
        glVertex3fv(cobj[a]);
        glVertex3fv(cobj[b]);
        if (t == 0) {
            glColor4fv(vcol);
            glFogCoordf(fogc);
            if (mat_inside) {
                glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, inside_em);
                glMaterialf(GL_FRONT, GL_SHININESS, inside_shin);
            }
        }
        glVertex3fv(obj);
    }
    glEnd();

    /* State read back. */
    for (int i = 0; i < nl; i++) {
        GLfloat p[4], d[4];
        glGetLightfv(ls[i].id, GL_POSITION, p);
        glGetLightfv(ls[i].id, GL_SPOT_DIRECTION, d);
        put_f("lpos", p, 4);
        put_f("ldir", d, 3);
    }
    for (int f = 0; f < 2; f++) {
        const GLenum face = f ? GL_BACK : GL_FRONT;
        for (int k = 0; k < 5; k++) {
            GLfloat v[4] = { 0, 0, 0, 0 };
            glGetMaterialfv(face, mat_pnames[k], v);
            put_f("mat", v, 4);
        }
    }
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    static unsigned char buf[W * H * 4];
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    /* LIGHTING_SEED overrides the seed of part 2 (for probing; the test uses the default). */
    const char *seed = getenv("LIGHTING_SEED");
    state_part();
    if (seed)
        rng = (uint32_t)strtoul(seed, NULL, 0) | 1u;
    feedback_part();
    material_batch_part();
    const unsigned long long state_cases = n_cases;

    /* Fresh defaults for part 2 would need a new context; reset what part 1 changed instead. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPushMatrix();
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glDisable(GL_DEPTH_TEST);
    glFogf(GL_FOG_COLOR, 0.0f);
    unsigned long long pixels = 0;
    for (int frame = 0; frame < FRAMES; frame++) {
        glViewport(0, 0, W, H);
        glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT);
        for (int py = 0; py < H; py++) {
            struct structure st;
            random_structure(&st);
            printf("# structure lights %d:", st.nl);
            for (int i = 0; i < st.nl; i++)
                printf(" %x/k%d/s%d/a%d", st.id[i], st.kind[i], st.spot[i], st.att[i]);
            printf(" lv %d ts %d sep %d norm %d resc %d shin %d cm %d/%x fog %d/%x/%x matin %d\n", st.local_viewer,
                   st.two_side, st.separate, st.normalize, st.rescale, st.shin_kind, st.cm, st.cm_face, st.fog,
                   st.fog_mode, st.fog_src, st.mat_inside);
            for (int px = 0; px < W; px++) {
                printf("# frame %d case %d %d\n", frame, px, py);
                one_case(&st, px, py);
            }
        }
        glFinish();
        for (int py = 0; py < H; py++)
            for (int px = 0; px < W; px++) {
                const unsigned char *p = &buf[(py * W + px) * 4];
                printf("# frame %d pixel %d %d\n", frame, px, py);
                printf("px:i %02x%02x%02x%02x\n", p[0], p[1], p[2], p[3]);
                n_cases++;
                pixels++;
            }
    }
    put_err("end");
    printf("summary %llu state values and %llu lit pixels (one random lighting case each)\n", state_cases, pixels);
    printf("cases %llu\n", n_cases);
    OSMesaDestroyContext(ctx);
    return 0;
}
