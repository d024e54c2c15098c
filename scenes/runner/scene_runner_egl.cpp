// scene_runner_egl.cpp — scene-runner-egl: scene_runner.cpp, unchanged, with its OSMesa context calls and
// glFinish routed to EGL + llvmpipe (see egl_osmesa_shim.h).
#include "egl_osmesa_shim.h"

#include "scene_runner.cpp"
