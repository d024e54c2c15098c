/* fuzz_main.c — the differential fuzzer's runner, built twice (fuzz_run_mygl, fuzz_run_osmesa).
 *
 *   fuzz_run --seeds FIRST COUNT      run the sequences of seeds FIRST..FIRST+COUNT-1, one block each:
 *                                     'seed N', the fz_run output, 'end N'; last line 'cases COUNT'
 *   fuzz_run --seed N --dump          print the call list of seed N (the text form fuzz_gen.c reads back)
 *   fuzz_run --calls FILE             run a call list (a reduced case, a regression)
 *   fuzz_run --bytes FILE             print the call list a libFuzzer input (crash-*, corpus file) stands for
 * Options (before the mode): --max-calls M (default 80), --image (print every pixel),
 *   --enable NAME / --disable NAME (a kind, a feature: specials errors lines_points, or 'all'),
 *   --list (kinds and features with their default state).
 * The generator settings must be the same on both builds for seeds to mean the same sequence.
 */
#include "fuzz_gen.h"

#include <stdlib.h>
#include <string.h>

static struct fz_seq seq;

int main(int argc, char **argv)
{
    int max_calls = 80, image = 0;
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--max-calls") && a + 1 < argc) {
            max_calls = atoi(argv[++a]);
        } else if (!strcmp(argv[a], "--image")) {
            image = 1;
        } else if ((!strcmp(argv[a], "--enable") || !strcmp(argv[a], "--disable")) && a + 1 < argc) {
            int on = !strcmp(argv[a], "--enable");
            if (!fz_set_enabled(argv[++a], on)) { fprintf(stderr, "unknown kind or feature %s\n", argv[a]); return 2; }
        } else if (!strcmp(argv[a], "--list")) {
            for (int k = 0; k < FZ_NKINDS; k++) printf("kind %s %d\n", FZ_KINDS[k].name, FZ_KINDS[k].enabled);
            for (int f = 0; f < FZ_FEAT_COUNT; f++) printf("feature %s %d\n", FZ_FEATURE_NAMES[f], fz_feature_enabled[f]);
            return 0;
        } else if (!strcmp(argv[a], "--seeds") && a + 2 < argc) {
            long first = atol(argv[a + 1]), count = atol(argv[a + 2]);
            for (long s = first; s < first + count; s++) {
                struct fz_src src;
                fz_src_seed(&src, (uint64_t)s);
                fz_generate(&src, &seq, max_calls);
                printf("seed %ld\n", s);
                fflush(stdout);
                fz_run(&seq, stdout, image);
                printf("end %ld\n", s);
                fflush(stdout);
            }
            printf("cases %ld\n", count);
            return 0;
        } else if (!strcmp(argv[a], "--seed") && a + 1 < argc) {
            struct fz_src src;
            fz_src_seed(&src, (uint64_t)atol(argv[++a]));
            fz_generate(&src, &seq, max_calls);
            if (a + 1 < argc && !strcmp(argv[a + 1], "--dump")) {
                fz_write(stdout, &seq);
                return 0;
            }
            printf("seed %s\n", argv[a]);
            fz_run(&seq, stdout, image);
            printf("end %s\ncases 1\n", argv[a]);
            return 0;
        } else if (!strcmp(argv[a], "--bytes") && a + 1 < argc) {
            /* a libFuzzer input: the same generator settings as fuzz_libfuzzer.c (everything on) */
            static uint8_t data[1 << 20];
            FILE *f = fopen(argv[++a], "rb");
            if (!f) { fprintf(stderr, "cannot read %s\n", argv[a]); return 2; }
            size_t n = fread(data, 1, sizeof data, f);
            fclose(f);
            fz_set_enabled("all", 1);
            for (int k = 0; k < FZ_FEAT_COUNT; k++) fz_feature_enabled[k] = 1;
            struct fz_src src;
            fz_src_bytes(&src, data, n);
            fz_generate(&src, &seq, FZ_MAX_CALLS);
            fz_write(stdout, &seq);
            return 0;
        } else if (!strcmp(argv[a], "--calls") && a + 1 < argc) {
            FILE *f = fopen(argv[++a], "r");
            if (!f || !fz_read(f, &seq)) { fprintf(stderr, "cannot read call list %s\n", argv[a]); return 2; }
            fclose(f);
            printf("seed file\n");
            fz_run(&seq, stdout, image);
            printf("end file\ncases 1\n");
            return 0;
        } else {
            fprintf(stderr, "usage: %s [--max-calls M] [--image] [--enable|--disable NAME]... "
                            "(--seeds FIRST COUNT | --seed N [--dump] | --calls FILE | --bytes FILE | --list)\n", argv[0]);
            return 2;
        }
    }
    fprintf(stderr, "no mode given\n");
    return 2;
}
