/* scene_registry.h — the list of every scene, built from scene_list.h by scene_registry.c. */
#ifndef MYGL_SCENE_REGISTRY_H
#define MYGL_SCENE_REGISTRY_H

#include "scene.h"

#ifdef __cplusplus
extern "C" {
#endif

extern const struct scene *const all_scenes[];
extern const int all_scenes_count;

#ifdef __cplusplus
}
#endif

#endif
