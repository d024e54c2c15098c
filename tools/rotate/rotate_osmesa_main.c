#define _POSIX_C_SOURCE 200809L /* setenv */
/* mygl-rotate-osmesa ANGLE X Y Z — helper of mygl-rotate: Mesa's glRotatef matrix as 16 hex floats
 * (column-major).  A separate process, because Mesa and mygl export the same gl* names. */
#include "rotate_gl.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    float a[4], m[16];
    char *end;
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
    if (argc != 5) {
        fprintf(stderr, "mygl-rotate-osmesa: usage: mygl-rotate-osmesa ANGLE X Y Z\n");
        return 2;
    }
    for (int i = 0; i < 4; i++) {
        a[i] = strtof(argv[i + 1], &end);
        if (end == argv[i + 1] || *end) {
            fprintf(stderr, "mygl-rotate-osmesa: not a number: '%s'\n", argv[i + 1]);
            return 2;
        }
    }
    if (rotate_gl_matrix(a[0], a[1], a[2], a[3], m) != 0) {
        fprintf(stderr, "mygl-rotate-osmesa: cannot create an OSMesa context\n");
        return 1;
    }
    for (int i = 0; i < 16; i++) {
        uint32_t u;
        memcpy(&u, &m[i], sizeof u);
        printf("%08x%c", (unsigned)u, i == 15 ? '\n' : ' ');
    }
    return 0;
}
