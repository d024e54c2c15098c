/* Every scene, one line each: SCENE(name) where scenes/name.c defines scene_name. */
