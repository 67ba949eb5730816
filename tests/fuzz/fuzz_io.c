/* fuzz_io.c: see fuzz_io.h. */
#include "tests/fuzz/fuzz_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[256];

static void cleanup(void)
{
    static const char *const names[] = {
        "scenario.cfg", "losses.csv", "summary.json", "analysis/analysis.json",
        "analysis",     "trace.tr",   "sweep.cfg",    "sweep.json"};
    char p[512];
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        remove(p);
    }
    rmdir(dir);
}

const char *fz_dir(void)
{
    if (!dir[0]) {
        const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        snprintf(dir, sizeof dir, "%s/tcpchaos-fuzz.XXXXXX", base);
        if (!mkdtemp(dir)) abort();
        atexit(cleanup);
    }
    return dir;
}

const char *fz_write(int slot, const char *name, const uint8_t *data, size_t n)
{
    static char paths[4][512];
    char *p = paths[slot & 3];
    snprintf(p, sizeof paths[0], "%s/%s", fz_dir(), name);
    FILE *fp = fopen(p, "wb");
    if (!fp || fwrite(data, 1, n, fp) != n || fclose(fp) != 0) abort();
    return p;
}

void fz_remove(const char *name)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", fz_dir(), name);
    remove(p);
}
