/* fuzz_rundir.c: libFuzzer harness of `tcpchaos compare`'s run-directory reader
 * (analysis/rundir.c): losses.csv, summary.json and analysis/analysis.json. The input is the three
 * files separated by lines "%%%%" (missing parts: the file is absent). */
#define _GNU_SOURCE /* memmem */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "analysis/rundir.h"
#include "tests/fuzz/fuzz_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t n)
{
    static const char *const names[] = {"losses.csv", "summary.json", "analysis/analysis.json"};
    static const char sep[] = "\n%%%%\n";
    char sub[512];
    snprintf(sub, sizeof sub, "%s/analysis", fz_dir());
    mkdir(sub, 0700);
    size_t from = 0;
    for (int k = 0; k < 3; k++) {
        if (from > n) {
            fz_remove(names[k]);
            continue;
        }
        /* one memmem, not a memcmp per byte (libFuzzer hooks both: the separator is learnt) */
        const uint8_t *at = memmem(data + from, n - from, sep, sizeof sep - 1);
        size_t to = at ? (size_t)(at - data) : n;
        fz_write(k, names[k], data + from, to - from);
        from = to + sizeof sep - 1;
    }
    struct rundir *r = malloc(sizeof *r);
    char err[512];
    if (rundir_load(r, fz_dir(), err, sizeof err) == 0) rundir_free(r);
    free(r);
    return 0;
}
