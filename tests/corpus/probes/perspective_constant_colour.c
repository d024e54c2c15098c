/* perspective_constant_colour.c — reproducer of docs/glut.md bug 1 (not built by CMake):
 *   cc perspective_constant_colour.c $(pkg-config --cflags --libs osmesa glu) -o ref
 *   cc perspective_constant_colour.c -I<tree>/mygl/include -L<build>/mygl -lmygl -Wl,-rpath,<build>/mygl -o my
 *   GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 ./ref > a; ./my > b; diff a b | grep -c '^<'   (722 today; 0 with glOrtho) */
#include <GL/osmesa.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
int main(int argc, char **argv) {
  int with_normal = argc > 1 && argv[1][0] == 'n';
  int W = 64, H = 64; unsigned char *buf = calloc(W*H, 4);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H);
  glViewport(0,0,W,H); glMatrixMode(GL_PROJECTION); gluPerspective(45, 1, 1, 10); glMatrixMode(GL_MODELVIEW);
  glTranslatef(0,0,-3); glRotatef(50,1,0.3,0);
  glColor3f(0.5f, 0.5f, 0.55f);
  glBegin(GL_QUADS);
  if (with_normal) glNormal3f(0,0,1);
  glVertex3f(-1,-1,0); glVertex3f(1,-1,0.5); glVertex3f(1,1,0); glVertex3f(-1,1,-0.5);
  glEnd(); glFinish();
  for (int i = 0; i < W*H*4; i++) printf("%d\n", buf[i]);
  return 0; }
