/* scene_registry.c — X-macro over scene_list.h: declares every scene_<name> and lists them. */
#include "scene_registry.h"

#define SCENE(name) extern const struct scene scene_##name;
#include "scene_list.h"
#undef SCENE

const struct scene *const all_scenes[] = {
#define SCENE(name) &scene_##name,
#include "scene_list.h"
#undef SCENE
};

const int all_scenes_count = (int)(sizeof all_scenes / sizeof all_scenes[0]);
