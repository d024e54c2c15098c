/*
 * compare_logs.c — runs two call-logging programs and compares their output line by line.
 * Usage: compare_logs <mesa-program> <mygl-program>.  Prints the number of GL calls compared (lines
 * not starting with '#'); fails on the first difference, on a different length, or when either log
 * recorded no calls at all (which would mean the GL calls were not interposed).
 */
#define _POSIX_C_SOURCE 200809L /* popen */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *read_all(const char *cmd, size_t *len)
{
    FILE *p = popen(cmd, "r");
    if (!p) { perror("popen"); exit(2); }
    size_t cap = 1 << 20, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while ((got = fread(buf + n, 1, cap - n - 1, p)) > 0) {
        n += got;
        if (cap - n < 2) buf = realloc(buf, cap *= 2);
    }
    buf[n] = 0;
    int rc = pclose(p);
    if (rc != 0) { fprintf(stderr, "FAIL: %s exited with status %d\n", cmd, rc); exit(1); }
    *len = n;
    return buf;
}

/* Compares the two logs; 0 when they hold the same calls, 1 otherwise. */
static int compare(char *a, char *b)
{
    long line = 0, calls = 0, context_line = 0;
    char *pa = a, *pb = b, *ctx = NULL;
    for (;;) {
        char *ea = strchr(pa, '\n'), *eb = strchr(pb, '\n');
        if (!ea || !eb) {
            if (ea || eb) {
                fprintf(stderr, "FAIL: logs differ in length after %ld lines (%s is shorter)\n", line,
                        ea ? "mygl" : "mesa");
                return 1;
            }
            break;
        }
        *ea = 0; *eb = 0;
        line++;
        if (pa[0] == '#') { ctx = pa; context_line = line; }
        if (strcmp(pa, pb) != 0) {
            fprintf(stderr, "FAIL at line %ld (after \"%s\" at line %ld)\n  mesa: %s\n  mygl: %s\n", line,
                    ctx ? ctx : "", context_line, pa, pb);
            return 1;
        }
        if (pa[0] != '#') calls++;
        pa = ea + 1; pb = eb + 1;
    }
    printf("compared %ld GL calls: identical\n", calls);
    if (calls == 0) { fprintf(stderr, "FAIL: no GL calls were recorded\n"); return 1; }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 3) { fprintf(stderr, "usage: %s mesa-prog mygl-prog\n", argv[0]); return 2; }
    size_t la, lb;
    char *a = read_all(argv[1], &la);
    char *b = read_all(argv[2], &lb);
    int rc = compare(a, b);
    free(a);
    free(b);
    return rc;
}
