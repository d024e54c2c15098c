/* format_argb — an OSMESA_ARGB buffer (bytes A,R,G,B in memory) with the format test card drawn under a
 * rotation, and a clear colour whose alpha is 0.  Presses on the ARGB store, whose alpha byte comes
 * first, and on an alpha of 0 surviving the PNG round trip (no premultiplication). */
#include "scene.h"
#include "scene_shapes.h"

static void draw(void)
{
    glClearColor(0.9f, 0.5f, 0.1f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(8.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.85f, 0.85f, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    shape_format_card();
}

const struct scene scene_format_argb = {
    .name = "format_argb",
    .summary = "OSMESA_ARGB buffer: rotated colour/alpha test card, clear alpha 0",
    .width = 120, .height = 90, .format = OSMESA_ARGB,
    .draw = draw,
};
