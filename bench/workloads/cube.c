/* cube — a 256x256 rotated smooth cube, 12 triangles: what one frame costs beyond its pixels (per-frame
 * overhead: state, matrices, clear, finish). */
#include "cube_scene.h"
BENCH_MAIN(cube_workload)
