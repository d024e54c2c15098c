/* format_rgb — an OSMESA_RGB buffer (3 bytes a pixel, no alpha) of 97x61, so rows are 291 bytes, not a
 * multiple of 4.  Only clears: two clears with different colours and alphas; the runner saves alpha as
 * 255.  Presses on the packed 24-bit store, the odd row stride and the clear path.  Nothing is drawn,
 * because llvmpipe's triangle store into OSMESA_RGB is broken in Mesa 22.3 (it writes 4-byte RGBX
 * pixels into 3-byte slots; see docs/scenes.md), so a drawn RGB reference would record that defect. */
#include "scene.h"

static void draw(void)
{
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(0.1f, 0.6f, 0.9019608f, 0.3f);
    glClear(GL_COLOR_BUFFER_BIT);
}

const struct scene scene_format_rgb = {
    .name = "format_rgb",
    .summary = "OSMESA_RGB buffer 97x61 (291-byte rows), clears only (llvmpipe's RGB triangle store is broken)",
    .width = 97, .height = 61, .format = OSMESA_RGB, .depth_bits = 24,
    .draw = draw,
};
