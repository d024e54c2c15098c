/* startup — process start to the first finished frame of the cube scene.  Run with --frames 0: the harness
 * creates the context, draws frame 0, finishes it, reads a pixel back and exits.  The driver times it from
 * spawn to the first finished frame (CLOCK_MONOTONIC printed by the harness) and from spawn to exit. */
#include "cube_scene.h"
BENCH_MAIN(cube_workload)
