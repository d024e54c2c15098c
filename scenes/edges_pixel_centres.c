/* edges_pixel_centres — 1:1 orthographic with edges exactly through pixel centres: rectangles from
 * x.5 to x.5, triangles with left, right, top, bottom and 45-degree edges on centres, neighbours that
 * share an edge through centres (which one owns it?), edges at x.5 +- 0.5/256 and +- 1.5/256 (snapping
 * ties, round half to even), and edges on pixel boundaries.  Flat colours make ownership visible. */
#include "scene.h"

static void tri(float x0, float y0, float x1, float y1, float x2, float y2, float r, float g, float b)
{
    glColor3f(r, g, b);
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glVertex2f(x2, y2);
}

static void rect(float x0, float y0, float x1, float y1, float r, float g, float b)
{
    tri(x0, y0, x1, y0, x1, y1, r, g, b);
    tri(x0, y0, x1, y1, x0, y1, r, g, b);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 96.0, 0.0, 96.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    rect(2.5f, 2.5f, 6.5f, 6.5f, 1, 1, 1);                 /* covers columns 2-5, rows 2-5 */
    tri(10.5f, 2.5f, 20.5f, 2.5f, 10.5f, 12.5f, 1, 0, 0);   /* left + bottom edges on centres */
    tri(22.5f, 2.5f, 32.5f, 12.5f, 32.5f, 2.5f, 0, 1, 0);   /* right edge and 45-degree edge */
    tri(34.5f, 12.5f, 44.5f, 12.5f, 39.5f, 2.5f, 0, 0, 1);  /* top edge on centres */
    rect(48.5f, 2.5f, 56.5f, 12.5f, 1, 0.5f, 0);           /* two neighbours sharing x = 56.5 */
    rect(56.5f, 2.5f, 64.5f, 12.5f, 0, 0.5f, 1);
    tri(68.5f, 2.5f, 78.5f, 12.5f, 68.5f, 12.5f, 1, 1, 0);  /* neighbours sharing a diagonal */
    tri(68.5f, 2.5f, 78.5f, 2.5f, 78.5f, 12.5f, 0, 1, 1);
    for (int i = 0; i < 8; ++i) {                           /* tie offsets from the centre 2.5 */
        static const float off[8] = {0.5f, 1.5f, -0.5f, -1.5f, 2.5f, -2.5f, 0.25f, -0.75f};
        float e = (float)(4 * i) + 2.5f + off[i] / 256.0f, y = 20.5f;
        rect(e, y, e + 2.0f + off[i] / 256.0f, y + 6.0f + off[i] / 128.0f, 0.4f + 0.08f * (float)i, 1, 0.3f);
    }
    for (int i = 0; i < 8; ++i)                             /* edges on pixel boundaries */
        rect(2.0f + 5.0f * (float)i, 32.0f, 5.0f + 5.0f * (float)i, 32.0f + (float)(i + 1), 0.8f, 0.2f, 0.9f);
    for (int i = 0; i < 6; ++i) {                           /* fans of triangles meeting at a centre */
        float cx = 54.5f + 7.0f * (float)(i % 3), cy = 36.5f + 7.0f * (float)(i / 3);
        tri(cx, cy, cx + 3.0f, cy, cx, cy + 3.0f, 1, 0.2f * (float)i, 0);
        tri(cx, cy, cx, cy + 3.0f, cx - 3.0f, cy, 0, 1, 0.2f * (float)i);
        tri(cx, cy, cx - 3.0f, cy, cx, cy - 3.0f, 0.2f * (float)i, 0, 1);
        tri(cx, cy, cx, cy - 3.0f, cx + 3.0f, cy, 1, 1, 1);
    }
    for (int i = 0; i < 10; ++i) {                          /* slopes 1/2 .. 5 through centres */
        float x = 3.5f + 9.0f * (float)i, s = 0.5f * (float)(i + 1);
        tri(x, 50.5f, x + 6.0f, 50.5f, x + 6.0f, 50.5f + 6.0f * s > 94.5f ? 94.5f : 50.5f + 6.0f * s,
            0.1f * (float)i, 0.6f, 1.0f - 0.1f * (float)i);
    }
    glEnd();
}

const struct scene scene_edges_pixel_centres = {
    .name = "edges_pixel_centres",
    .summary = "edges exactly through pixel centres, shared edges, 1/512-px snapping ties, flat colours",
    .width = 96, .height = 96,
    .draw = draw,
};
