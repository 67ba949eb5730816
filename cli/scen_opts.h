/* scen_opts.h: the command line that `tcpchaos run` and `tcpchaos model` share: SCENARIO,
 * -o DIR, --duration S, --set KEY=VALUE..., --cwnd MODE, --windows MODE, -q (and --ns2-trace
 * for run). */
#ifndef TC_SCEN_OPTS_H
#define TC_SCEN_OPTS_H

#include <stddef.h>
#include <stdio.h>

#include "net/scenario.h"

#define SO_MAX_SETS 128

struct scen_opts {
    const char *cmd; /* "run", "model": for messages */
    const char *file, *out, *cwnd, *ns2, *windows;
    const char *sets[SO_MAX_SETS + 1];
    int nsets, quiet;
    char durset[64];
};

/* Parse argv. Returns -1 to go on (o->file is the scenario), else the exit status to return
 * (0 after --help, EXIT_BADINPUT after a usage message). with_ns2: accept --ns2-trace. */
int scen_opts_parse(struct scen_opts *o, const char *cmd, int argc, char **argv, int with_ns2,
                    void (*usage)(FILE *));
/* Load the scenario with the overrides, then apply --cwnd and --ns2-trace. 0 (sc to be freed
 * with scenario_free) or EXIT_BADINPUT (message printed, nothing left to free). */
int scen_opts_load(struct scen_opts *o, struct scenario *sc);
/* -o, or runs/NAME<suffix> (runs/ created). NULL on failure (message printed). */
const char *scen_opts_outdir(const struct scen_opts *o, const struct scenario *sc,
                             const char *suffix, char *buf, size_t len);

#endif
