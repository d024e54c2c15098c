/*
 * state_random.h — seeded random changes of GL 1.x state, one call per step, for the tests that
 * compare mygl's state handling with OSMesa's (attrib_dump.c, get_audit.c).  Each step picks one
 * state-setting command and random arguments from small sets (so values repeat and "no change" calls
 * happen too).  Errors the calls raise stay in the error flag for the caller to read.
 */
#ifndef STATE_RANDOM_H
#define STATE_RANDOM_H

#include <stdint.h>

static uint32_t rnd_state = 0x12345678u;
static void rnd_seed(uint32_t s) { rnd_state = s * 2654435761u + 0x9e3779b9u; if (!rnd_state) rnd_state = 1; }
static uint32_t rnd(void)
{
    rnd_state ^= rnd_state << 13;
    rnd_state ^= rnd_state >> 17;
    rnd_state ^= rnd_state << 5;
    return rnd_state;
}
static int rnd_int(int n) { return (int)(rnd() % (uint32_t)n); }
/* A float from a small set of quarters in [lo, hi]. */
static float rnd_q(float lo, float hi) { return lo + (hi - lo) * (float)rnd_int(9) / 8.0f; }
static GLenum rnd_pick(const GLenum *v, int n) { return v[rnd_int(n)]; }
#define PICK(arr) rnd_pick(arr, (int)(sizeof(arr) / sizeof(arr[0])))

static const GLenum rs_caps[] = {
    GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_CLIP_PLANE0, GL_CLIP_PLANE3, GL_COLOR_MATERIAL, GL_CULL_FACE,
    GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_LIGHT0, GL_LIGHT1, GL_LIGHT5, GL_LIGHTING, GL_LINE_SMOOTH,
    GL_LINE_STIPPLE, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP2_VERTEX_3,
    GL_MAP2_TEXTURE_COORD_2, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_SCISSOR_TEST,
    GL_STENCIL_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
};
static const GLenum rs_funcs[] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
static const GLenum rs_blend[] = { GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                                   GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_DST_COLOR, GL_SRC_ALPHA_SATURATE };
static const GLenum rs_logic[] = { GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_INVERT, GL_OR, GL_NAND, GL_SET };
static const GLenum rs_stencil_ops[] = { GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT };
static const GLenum rs_faces[] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };
static const GLenum rs_light_pnames[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                          GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                          GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION };
static const GLenum rs_mat_pnames[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
                                        GL_AMBIENT_AND_DIFFUSE };
static const GLenum rs_cm_modes[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE };
static const GLenum rs_hints[] = { GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                                   GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT };
static const GLenum rs_hint_modes[] = { GL_FASTEST, GL_NICEST, GL_DONT_CARE };
static const GLenum rs_env_modes[] = { GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD };
static const GLenum rs_gen_modes[] = { GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP };
static const GLenum rs_coords[] = { GL_S, GL_T, GL_R, GL_Q };
static const GLenum rs_min_filters[] = { GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR };
static const GLenum rs_wraps[] = { GL_CLAMP, GL_REPEAT, GL_CLAMP_TO_EDGE };
static const GLenum rs_fog_modes[] = { GL_LINEAR, GL_EXP, GL_EXP2 };
static const GLenum rs_transfer[] = { GL_RED_SCALE, GL_GREEN_BIAS, GL_ALPHA_SCALE, GL_DEPTH_SCALE, GL_DEPTH_BIAS,
                                      GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_MAP_COLOR };
static const GLenum rs_poly_modes[] = { GL_POINT, GL_LINE, GL_FILL };

static void rnd_vec4(GLfloat *v, float lo, float hi)
{
    for (int i = 0; i < 4; i++)
        v[i] = rnd_q(lo, hi);
}

/* Textures 1-3 (2D) and 4 (1D) with small images, so that bindings and parameters can vary. */
static void rs_make_textures(void)
{
    GLubyte img[4 * 4 * 4];
    for (int i = 0; i < (int)sizeof(img); i++)
        img[i] = (GLubyte)(i * 37 + 11);
    for (GLuint t = 1; t <= 3; t++) {
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    }
    glBindTexture(GL_TEXTURE_1D, 4);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

#define RS_KINDS 56

/* One random state change; `kind` < 0 picks the command at random too. */
static void rs_step(int kind)
{
    GLfloat v[4];
    if (kind < 0)
        kind = rnd_int(RS_KINDS);
    switch (kind) {
    case 0: glColor4f(rnd_q(-0.5f, 1.5f), rnd_q(0, 1), rnd_q(0, 1), rnd_q(0, 1)); break;
    case 1: glNormal3f(rnd_q(-1, 1), rnd_q(-1, 1), rnd_q(-1, 1)); break;
    case 2: glMultiTexCoord4f(GL_TEXTURE0 + (GLenum)rnd_int(2), rnd_q(-1, 2), rnd_q(-1, 2), rnd_q(0, 1), rnd_q(1, 2)); break;
    case 3: glRasterPos3f(rnd_q(-1.5f, 1), rnd_q(-1, 1), rnd_q(-1, 1)); break;
    case 4: glIndexf(rnd_q(0, 8)); break;
    case 5: glEdgeFlag((GLboolean)rnd_int(2)); break;
    case 6: glClearColor(rnd_q(-0.5f, 1.5f), rnd_q(0, 1), rnd_q(0, 1), rnd_q(0, 1)); break;
    case 7: glClearDepth(rnd_q(-0.5f, 1.5f)); break;
    case 8: glClearStencil(rnd_int(300)); break;
    case 9: glClearAccum(rnd_q(-1.5f, 1.5f), rnd_q(-1, 1), rnd_q(0, 1), rnd_q(0, 1)); break;
    case 10: glClearIndex(rnd_q(0, 8)); break;
    case 11: glColorMask((GLboolean)rnd_int(2), (GLboolean)rnd_int(2), (GLboolean)rnd_int(2), (GLboolean)rnd_int(2)); break;
    case 12: glDepthMask((GLboolean)rnd_int(2)); break;
    case 13: glDepthFunc(PICK(rs_funcs)); break;
    case 14: glAlphaFunc(PICK(rs_funcs), rnd_q(-0.5f, 1.5f)); break;
    case 15: glBlendFunc(PICK(rs_blend), PICK(rs_blend)); break;
    case 16: glBlendEquation(rnd_int(2) ? GL_FUNC_ADD : GL_FUNC_SUBTRACT); break;
    case 17: glBlendColor(rnd_q(-0.5f, 1.5f), rnd_q(0, 1), rnd_q(0, 1), rnd_q(0, 1)); break;
    case 18: glLogicOp(PICK(rs_logic)); break;
    case 19: case 20: case 21:
        if (rnd_int(2)) glEnable(PICK(rs_caps)); else glDisable(PICK(rs_caps));
        break;
    case 22: {
        const GLenum pname = PICK(rs_light_pnames);
        rnd_vec4(v, -2, 2);
        if (pname == GL_SPOT_EXPONENT) v[0] = rnd_q(0, 64);
        if (pname == GL_SPOT_CUTOFF) v[0] = rnd_int(3) ? rnd_q(0, 80) : 180.0f;
        if (pname == GL_CONSTANT_ATTENUATION || pname == GL_LINEAR_ATTENUATION ||
            pname == GL_QUADRATIC_ATTENUATION) v[0] = rnd_q(0, 2);
        glLightfv(GL_LIGHT0 + (GLenum)rnd_int(3), pname, v);
        break;
    }
    case 23:
        switch (rnd_int(4)) {
        case 0: rnd_vec4(v, 0, 1); glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v); break;
        case 1: glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, rnd_int(2)); break;
        case 2: glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, rnd_int(2)); break;
        default: glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, rnd_int(2) ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR); break;
        }
        break;
    case 24: {
        const GLenum pname = PICK(rs_mat_pnames);
        rnd_vec4(v, 0, 1);
        if (pname == GL_SHININESS) v[0] = rnd_q(0, 128);
        glMaterialfv(PICK(rs_faces), pname, v);
        break;
    }
    case 25: glColorMaterial(PICK(rs_faces), PICK(rs_cm_modes)); break;
    case 26: glShadeModel(rnd_int(2) ? GL_SMOOTH : GL_FLAT); break;
    case 27: glLineWidth(rnd_q(0.5f, 4)); break;
    case 28: glLineStipple(rnd_int(4) + 1, (GLushort)(rnd_int(2) ? 0xFFFF : rnd())); break;
    case 29: glPointSize(rnd_q(0.5f, 6)); break;
    case 30: glPolygonMode(PICK(rs_faces), PICK(rs_poly_modes)); break;
    case 31: glCullFace(PICK(rs_faces)); break;
    case 32: glFrontFace(rnd_int(2) ? GL_CW : GL_CCW); break;
    case 33: glPolygonOffset(rnd_q(-2, 2), rnd_q(-4, 4)); break;
    case 34: {
        GLubyte pat[128];
        const uint32_t base = rnd();
        for (int i = 0; i < 128; i++)
            pat[i] = (GLubyte)((base >> (i % 29)) ^ (GLubyte)(i * 7));
        glPolygonStipple(pat);
        break;
    }
    case 35: glScissor(rnd_int(40) - 4, rnd_int(40) - 4, rnd_int(60), rnd_int(60)); break;
    case 36: glStencilFunc(PICK(rs_funcs), rnd_int(300) - 20, (GLuint)rnd_int(256)); break;
    case 37: glStencilOp(PICK(rs_stencil_ops), PICK(rs_stencil_ops), PICK(rs_stencil_ops)); break;
    case 38: glStencilMask((GLuint)rnd_int(256)); break;
    case 39: glViewport(rnd_int(20) - 4, rnd_int(20) - 4, 20 + rnd_int(48), 20 + rnd_int(48)); break;
    case 40: glDepthRange(rnd_q(-0.5f, 1), rnd_q(0, 1.5f)); break;
    case 41: glMatrixMode(rnd_int(3) == 0 ? GL_PROJECTION : rnd_int(2) ? GL_MODELVIEW : GL_TEXTURE); break;
    case 42: {
        GLdouble p[4] = { rnd_q(-1, 1), rnd_q(-1, 1), rnd_q(-1, 1), rnd_q(-1, 1) };
        glClipPlane(GL_CLIP_PLANE0 + (GLenum)rnd_int(4), p);
        break;
    }
    case 43:
        if (rnd_int(2)) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)PICK(rs_env_modes));
        } else {
            rnd_vec4(v, 0, 1);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v);
        }
        break;
    case 44: {
        const GLenum c = PICK(rs_coords);
        const int what = rnd_int(3);
        rnd_vec4(v, -1, 1);
        if (what == 0) glTexGeni(c, GL_TEXTURE_GEN_MODE, (GLint)(c == GL_S || c == GL_T ? PICK(rs_gen_modes) : GL_OBJECT_LINEAR));
        else glTexGenfv(c, what == 1 ? GL_OBJECT_PLANE : GL_EYE_PLANE, v);
        break;
    }
    case 45:
        if (rnd_int(3)) glBindTexture(GL_TEXTURE_2D, (GLuint)rnd_int(4));
        else glBindTexture(GL_TEXTURE_1D, rnd_int(2) ? 4u : 0u);
        break;
    case 46: {
        const GLenum target = rnd_int(3) ? GL_TEXTURE_2D : GL_TEXTURE_1D;
        switch (rnd_int(5)) {
        case 0: glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)PICK(rs_min_filters)); break;
        case 1: glTexParameteri(target, GL_TEXTURE_MAG_FILTER, rnd_int(2) ? GL_NEAREST : GL_LINEAR); break;
        case 2: glTexParameteri(target, rnd_int(2) ? GL_TEXTURE_WRAP_S : GL_TEXTURE_WRAP_T, (GLint)PICK(rs_wraps)); break;
        case 3: rnd_vec4(v, 0, 1); glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, v); break;
        default: glTexParameterf(target, GL_TEXTURE_PRIORITY, rnd_q(0, 1)); break;
        }
        break;
    }
    case 47: glActiveTexture(GL_TEXTURE0 + (GLenum)rnd_int(2)); break;
    case 48:
        switch (rnd_int(6)) {
        case 0: glFogi(GL_FOG_MODE, (GLint)PICK(rs_fog_modes)); break;
        case 1: glFogf(GL_FOG_DENSITY, rnd_q(0, 2)); break;
        case 2: glFogf(GL_FOG_START, rnd_q(-1, 2)); break;
        case 3: glFogf(GL_FOG_END, rnd_q(0, 4)); break;
        case 4: glFogf(GL_FOG_INDEX, rnd_q(0, 4)); break;
        default: rnd_vec4(v, -0.5f, 1.5f); glFogfv(GL_FOG_COLOR, v); break;
        }
        break;
    case 49: glHint(PICK(rs_hints), PICK(rs_hint_modes)); break;
    case 50: glListBase((GLuint)rnd_int(5) * 10u); break;
    case 51: glPixelZoom(rnd_q(-2, 2), rnd_q(-2, 2)); break;
    case 52: {
        const GLenum p = PICK(rs_transfer);
        glPixelTransferf(p, p == GL_INDEX_SHIFT || p == GL_INDEX_OFFSET || p == GL_MAP_COLOR ? (float)rnd_int(3) : rnd_q(-1, 2));
        break;
    }
    case 53:
        if (rnd_int(2)) glMapGrid1f(rnd_int(20), rnd_q(-1, 1), rnd_q(0, 2));
        else glMapGrid2f(rnd_int(20), rnd_q(-1, 1), rnd_q(0, 2), rnd_int(20), rnd_q(-1, 1), rnd_q(0, 2));
        break;
    case 54:
        switch (rnd_int(3)) {
        case 0: glRotatef(rnd_q(-90, 90), rnd_q(-1, 1), rnd_q(-1, 1), 1); break;
        case 1: glTranslatef(rnd_q(-1, 1), rnd_q(-1, 1), rnd_q(-1, 1)); break;
        default: glLoadIdentity(); break;
        }
        break;
    default:
        switch (rnd_int(4)) {
        case 0: glPointParameterf(GL_POINT_SIZE_MIN, rnd_q(0, 2)); break;
        case 1: glPointParameterf(GL_POINT_SIZE_MAX, rnd_q(1, 64)); break;
        case 2: glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, rnd_q(0, 4)); break;
        default: glSampleCoverage(rnd_q(0, 1), (GLboolean)rnd_int(2)); break;
        }
        break;
    }
}

#endif
