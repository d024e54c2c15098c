/* fog_exp — GL_FOG with GL_EXP over the scene the three fog modes share (scenes/scene_fog_rows.h). */
#include "scene_fog_rows.h"

static void draw(void)
{
    fog_rows_scene(GL_EXP);
}

const struct scene scene_fog_exp = {
    .name = "fog_exp", .summary = "GL_EXP fog over lit spheres and an unlit floor",
    .width = 160, .height = 120, .format = OSMESA_RGBA, .depth_bits = 24, .draw = draw,
};
