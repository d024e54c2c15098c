/* feedback_lines.c — which feedback tokens lines and polygon edges produce (GL_LINE_TOKEN vs
 * GL_LINE_RESET_TOKEN) for GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP and GL_POLYGON in GL_LINE mode. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
int main(){ setenv("GALLIUM_OVERRIDE_CPU_CAPS","sse4.1",1);
  OSMesaContext c=OSMesaCreateContextExt(OSMESA_RGBA,24,0,0,NULL); static unsigned char buf[64*64*4]; OSMesaMakeCurrent(c,buf,GL_UNSIGNED_BYTE,64,64);
  static GLfloat fb[4096]; GLenum modes[]={GL_LINES,GL_LINE_STRIP,GL_LINE_LOOP,GL_POLYGON};
  for(int m=0;m<4;m++) for(int twice=0;twice<2;twice++){
    if(m==3) glPolygonMode(GL_FRONT_AND_BACK,GL_LINE);
    glFeedbackBuffer(4096,GL_2D,fb); glRenderMode(GL_FEEDBACK);
    for(int r=0;r<=twice;r++){ glBegin(modes[m]); glVertex2f(-0.5,-0.5); glVertex2f(0.5,-0.5); glVertex2f(0.5,0.5); glVertex2f(-0.5,0.4); glEnd(); }
    int n=glRenderMode(GL_RENDER); printf("mode %d x%d:",m,twice+1); for(int i=0;i<n;i++){ if(fb[i]>1700) printf(" %s", fb[i]==1794?"L":fb[i]==1799?"R":fb[i]==1793?"P":fb[i]==1795?"POLY":"?"); } printf("\n");}
  printf("cases 8\n"); return 0;}
