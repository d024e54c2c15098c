/* dropin_program.c: an ordinary Mesa program, compiled with the system headers and linked with
 * -lOSMesa -lGLU (Mesa's libraries).  tests/dropin_binary runs this one binary twice: as it is (Mesa) and
 * with LD_LIBRARY_PATH pointing at mygl's drop-in directory (mygl), with no rebuild in between.
 *
 * It renders a small lit-free scene (depth-tested smooth triangles and quads under gluPerspective and
 * gluLookAt, a glRotatef'd cube), writes the RGBA buffer as a binary PAM file (argv[1]) and prints, from
 * /proc/self/maps, the file every libOSMesa / libGLU / libmygl mapping came from, so the driver can tell
 * which library really ran.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 120

static void print_loaded_libraries(void)
{
    FILE *f = fopen("/proc/self/maps", "r");
    char line[4096], last[4096] = "";
    if (!f) {
        perror("/proc/self/maps");
        exit(2);
    }
    while (fgets(line, sizeof line, f)) {
        char *path = strchr(line, '/');
        if (!path)
            continue;
        path[strcspn(path, "\n")] = 0;
        if ((strstr(path, "libOSMesa") || strstr(path, "libGLU") || strstr(path, "libmygl") ||
             strstr(path, "libOpenGL") || strstr(path, "libgallium") || strstr(path, "libglapi")) &&
            strcmp(path, last) != 0) {
            printf("loaded: %s\n", path);
            strcpy(last, path);
        }
    }
    fclose(f);
}

static void cube(void)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++)
        for (int k = 0; k < 4; k++) {
            const float *p = v[q[f][k]];
            glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f + 0.5f * p[2]);
            glVertex3fv(p);
        }
    glEnd();
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: dropin_program OUT.pam\n");
        return 2;
    }
    unsigned char *buf = calloc(W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "dropin_program: cannot create an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)W / H, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.5, 2.0, 4.0, 0, 0, 0, 0, 1, 0);
    glPushMatrix();
    glRotatef(27.0f, 1.0f, 2.0f, 3.0f);
    cube();
    glPopMatrix();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-2.5f, -1.2f, -1.0f);
    glColor3f(0, 1, 0); glVertex3f(2.5f, -1.4f, 0.5f);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 1.8f, 0.2f);
    glEnd();
    glFinish();
    GLenum err = glGetError();

    print_loaded_libraries();
    printf("gl error: 0x%04x\n", err);

    FILE *out = fopen(argv[1], "wb");
    if (!out) {
        perror(argv[1]);
        return 1;
    }
    fprintf(out, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    for (int y = H - 1; y >= 0; y--)  /* OSMesa's buffer is bottom row first; PAM is top row first */
        fwrite(buf + (size_t)y * W * 4, 4, W, out);
    fclose(out);
    OSMesaDestroyContext(ctx);
    free(buf);
    return err == GL_NO_ERROR ? 0 : 1;
}
