/* misc_dump.c — glDrawBuffer/glReadBuffer names, hints, colour index, sample coverage: errors and
 * read-back values, printed for the mygl and OSMesa builds to be compared line by line. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
int main(){ setenv("GALLIUM_OVERRIDE_CPU_CAPS","sse4.1",1);
  OSMesaContext c=OSMesaCreateContextExt(OSMESA_RGBA,24,0,0,NULL); static unsigned char buf[64*64*4]; OSMesaMakeCurrent(c,buf,GL_UNSIGNED_BYTE,64,64);
  GLenum bufs[]={GL_NONE,GL_FRONT,GL_BACK,GL_LEFT,GL_RIGHT,GL_FRONT_AND_BACK,GL_AUX0,GL_FRONT_LEFT,GL_BACK_LEFT,0x1234,GL_FRONT_RIGHT};
  for(int i=0;i<11;i++){ glDrawBuffer(bufs[i]); GLint v; glGetIntegerv(GL_DRAW_BUFFER,&v); printf("draw %x err %x now %x\n",bufs[i],glGetError(),v);
     glReadBuffer(bufs[i]); glGetIntegerv(GL_READ_BUFFER,&v); printf("read %x err %x now %x\n",bufs[i],glGetError(),v);}
  glDrawBuffer(GL_FRONT);
  GLenum hints[]={GL_PERSPECTIVE_CORRECTION_HINT,GL_POINT_SMOOTH_HINT,GL_LINE_SMOOTH_HINT,GL_POLYGON_SMOOTH_HINT,GL_FOG_HINT,GL_GENERATE_MIPMAP_HINT,GL_TEXTURE_COMPRESSION_HINT,0x1234};
  for(int i=0;i<8;i++){ glHint(hints[i],GL_NICEST); GLint v=-1; glGetIntegerv(hints[i],&v); printf("hint %x err %x v %x\n",hints[i],glGetError(),v);}
  glHint(GL_FOG_HINT,0x1234); printf("badmode err %x\n",glGetError());
  glIndexf(3.5f); GLfloat f; glGetFloatv(GL_CURRENT_INDEX,&f); printf("index %g err %x\n",f,glGetError());
  glClearIndex(2.25f); glGetFloatv(GL_INDEX_CLEAR_VALUE,&f); printf("clearindex %g err %x\n",f,glGetError());
  glSampleCoverage(0.3f,GL_TRUE); glGetFloatv(GL_SAMPLE_COVERAGE_VALUE,&f); GLint iv; glGetIntegerv(GL_SAMPLE_COVERAGE_INVERT,&iv); printf("cov %g %d err %x\n",f,iv,glGetError());
  glGetIntegerv(GL_SAMPLE_BUFFERS,&iv); printf("sb %d\n",iv); glGetIntegerv(GL_SAMPLES,&iv); printf("s %d err %x\n",iv,glGetError());
  printf("cases 36\n"); return 0;}
