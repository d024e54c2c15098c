/* fuzz_libfuzzer.c — libFuzzer entry point: the input bytes drive the same generator as the differential
 * fuzzer (fuzz_gen.c), the sequence runs on mygl only (mygl's sources are compiled into this executable with
 * -fsanitize=fuzzer,address,undefined), and anything a sanitizer or the OS objects to is a finding.
 * Every kind and feature is on, including those the OSMesa comparison must leave out. */
#include "fuzz_gen.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    fz_set_enabled("all", 1);
    for (int f = 0; f < FZ_FEAT_COUNT; f++) fz_feature_enabled[f] = 1;
    /* MYGL_FUZZ_DISABLE=name,name,...: kinds or features to leave out (CTest leaves out known bugs this way) */
    const char *env = getenv("MYGL_FUZZ_DISABLE");
    if (env) {
        char buf[512];
        snprintf(buf, sizeof buf, "%s", env);
        for (char *tok = strtok(buf, ", "); tok; tok = strtok(NULL, ", "))
            if (!fz_set_enabled(tok, 0)) fprintf(stderr, "MYGL_FUZZ_DISABLE: unknown name %s\n", tok);
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static struct fz_seq seq;
    struct fz_src src;
    fz_src_bytes(&src, data, size);
    fz_generate(&src, &seq, FZ_MAX_CALLS);
    fz_run(&seq, NULL, 0);
    return 0;
}
