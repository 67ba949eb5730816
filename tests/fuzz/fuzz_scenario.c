/* fuzz_scenario.c: libFuzzer harness of the scenario parser (net/scen_input.c + libconfig +
 * net/scenario.c) with --set overrides. The input is the scenario file, then optionally a line
 * "\n%%set\n" after which each line is one --set KEY=VALUE. */
#define _GNU_SOURCE /* memmem */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "net/scenario.h"
#include "tests/fuzz/fuzz_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t n)
{
    static const char mark[] = "\n%%set\n";
    /* one memmem, not a memcmp per byte (libFuzzer hooks both: the mark is learnt) */
    const uint8_t *at = memmem(data, n, mark, sizeof mark - 1);
    size_t cut = at ? (size_t)(at - data) + 1 : n;
    const char *path = fz_write(0, "scenario.cfg", data, cut);
    enum { MAXOV = 16 };
    char *ov[MAXOV];
    int nov = 0;
    if (cut < n) {
        size_t from = cut + sizeof mark - 2;
        char *rest = malloc(n - from + 1);
        memcpy(rest, data + from, n - from);
        rest[n - from] = '\0';
        char *save = rest, *line;
        while (nov < MAXOV && (line = strsep(&save, "\n")) != NULL)
            if (*line) ov[nov++] = strdup(line);
        free(rest);
    }
    struct scenario *sc = malloc(sizeof *sc);
    char err[512];
    fz_cfg_begin();
    if (scenario_load(sc, path, (const char *const *)ov, nov, err, sizeof err) == 0)
        scenario_free(sc); /* a failed load frees what it built itself */
    fz_cfg_end();
    free(sc);
    for (int i = 0; i < nov; i++)
        free(ov[i]);
    return 0;
}
