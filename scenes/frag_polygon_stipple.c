/* frag_polygon_stipple — glPolygonStipple patterns (made in the scene, one with GL_UNPACK_LSB_FIRST)
 * on triangles and quads; the pattern is anchored to window coordinates on a buffer whose height is
 * not a multiple of 32, and stipple moves polygon offset and the quad split onto the draw path. */
#include "frag_common.h"

static void draw(void)
{
    GLubyte checker[128], stripes[128];
    for (int r = 0; r < 32; r++)
        for (int b = 0; b < 4; b++) {
            checker[r * 4 + b] = ((r / 4) & 1) ? 0xf0 : 0x0f;
            stripes[r * 4 + b] = (GLubyte)(0x81 << (r % 7));
        }
    glClearColor(0.9f, 0.9f, 0.85f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    frag_ortho(150, 110);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(checker);
    frag_tri(5, 5, 140, 20, 40, 100, 0.8f, 0.1f, 0.2f, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(stripes);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    const float c0[4] = { 0.1f, 0.3f, 0.9f, 1 }, c1[4] = { 0.1f, 0.9f, 0.3f, 1 };
    frag_quad(60, 30, 145, 105, c0, c1);
    glDisable(GL_POLYGON_STIPPLE);
    frag_tri(100, 5, 145, 10, 120, 40, 0.2f, 0.2f, 0.2f, 1);
}

const struct scene scene_frag_polygon_stipple = {
    .name = "frag_polygon_stipple", .summary = "polygon stipple anchored to the window, LSB_FIRST unpack, height 110",
    .width = 150, .height = 110, .depth_bits = 24, .draw = draw,
};
