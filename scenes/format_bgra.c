/* format_bgra — an OSMESA_BGRA buffer (bytes B,G,R,A in memory) showing the format test card: primary
 * bars, alpha steps, a grey ramp with falling alpha, and smooth triangles whose alpha varies.  The runner
 * converts to RGBA; a swapped channel shows at once.  Presses on the BGRA store and the alpha channel. */
#include "scene.h"
#include "scene_shapes.h"

static void draw(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    shape_format_card();
}

const struct scene scene_format_bgra = {
    .name = "format_bgra",
    .summary = "OSMESA_BGRA buffer: colour/alpha test card, clear (0.2,0.4,0.6,0.8)",
    .width = 128, .height = 96, .format = OSMESA_BGRA,
    .draw = draw,
};
