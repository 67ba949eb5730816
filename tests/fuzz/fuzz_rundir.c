/* fuzz_rundir.c: libFuzzer harness of `tcpchaos compare`'s run-directory reader (analysis/rundir.c):
 * losses.csv, summary.json and analysis/analysis.json. The input is the three files separated
 * by lines "%%%%" (missing parts: the file is absent). */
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
        size_t to = n;
        for (size_t i = from; i + sizeof sep - 1 <= n; i++)
            if (!memcmp(data + i, sep, sizeof sep - 1)) {
                to = i;
                break;
            }
        fz_write(k, names[k], data + from, to - from);
        from = to + sizeof sep - 1;
    }
    struct rundir *r = malloc(sizeof *r);
    char err[512];
    if (rundir_load(r, fz_dir(), err, sizeof err) == 0) rundir_free(r);
    free(r);
    return 0;
}
