/* chaos_cli.h: what the chaos commands (butterfly, lyapunov, basin, orbit) share on the command
 * line: the scenario with --set/--duration overrides, -o, --workers, --no-render, checked
 * numbers, and writing a loss record in the losses.csv format. */
#ifndef TC_CHAOS_CLI_H
#define TC_CHAOS_CLI_H

#include <stdio.h>

#include "chaos/chaos.h"
#include "chaos/chaos_engine.h"
#include "chaos/exp.h"
#include "cli/cli.h"
#include "net/scenario.h"

#define CC_MAX_SETS 128

struct cc_common {
    const char *cmd; /* "butterfly", ... for messages */
    const char *out;
    const char *sets[CC_MAX_SETS + 1];
    int nsets;
    int workers, render, quiet;
    int model; /* --model: the fluid+phase model instead of the packet simulator */
    char durset[64];
    size_t cancel_after, arrived; /* TCPCHAOS_CANCEL_AFTER (tests): cancel after N results */
};

/* Long options every chaos command takes, to append to its own table (values 0x100..). */
enum {
    CC_OUT = 'o',
    CC_SET = 0x100,
    CC_DURATION,
    CC_WORKERS,
    CC_NORENDER,
    CC_MODEL,
    CC_QUIET = 'q'
};
#define CC_LONGOPTS                                                                                \
    {"output", required_argument, 0, CC_OUT}, {"set", required_argument, 0, CC_SET},               \
        {"duration", required_argument, 0, CC_DURATION},                                           \
        {"workers", required_argument, 0, CC_WORKERS}, {"model", no_argument, 0, CC_MODEL},        \
        {"no-render", no_argument, 0, CC_NORENDER},                                                \
    {                                                                                              \
        "quiet", no_argument, 0, CC_QUIET                                                          \
    }
#define CC_HELP                                                                                    \
    "  -o, --output DIR     output directory (default runs/NAME-CMD); written atomically\n"        \
    "      --set KEY=VALUE  override a scenario setting (repeatable; see tcpchaos run)\n"          \
    "      --duration S     simulated seconds available to the runs\n"                             \
    "      --workers N      worker processes (default: one per CPU)\n"                             \
    "      --no-render      write data and gnuplot scripts, do not run gnuplot\n"                  \
    "      --model          run on the fluid+phase model (docs/model.md), not the packets\n"       \
    "      --quiet          no result lines on stdout\n"

void cc_init(struct cc_common *o, const char *cmd);
/* Handle option c if it is a common one: 1 handled, 0 not ours, -1 bad value (message printed). */
int cc_option(struct cc_common *o, int c, const char *arg);
/* Load the scenario with the overrides; 0 or EXIT_BADINPUT (message printed). */
int cc_load(struct cc_common *o, const char *file, struct scenario *sc);
/* How the experiments run for this command line (engine, workers, progress bar on a
 * terminal, Ctrl-C handling). */
void cc_ctl(struct cc_common *o, struct exp_ctl *ctl);
/* An experiment's xxx_run result: 0, or the exit status after printing err. */
int cc_status(const struct cc_common *o, int rc, const char *err);
/* The output directory: -o, or runs/NAME-CMD (runs/ created). NULL on failure (printed). */
const char *cc_outdir(struct cc_common *o, const struct scenario *sc, char *buf, size_t len);
/* A number option within [lo, hi]: 0, or -1 with "tcpchaos CMD: --OPT: ..." printed. */
int cc_double(const struct cc_common *o, const char *opt, const char *s, double lo, double hi,
              double *v);
int cc_long(const struct cc_common *o, const char *opt, const char *s, long lo, long hi, long *v);
int cc_time(const struct cc_common *o, const char *opt, const char *s, tc_time *v);
/* The output directory's temporary copy, begun (0) or not (the exit status, printed: 2 when
 * DIR is not ours to replace). */
int cc_out_begin(const struct cc_common *o, const char *dir, struct outdir *od);
/* Commit it (bad == 0) or remove it; the figures notice on stderr. 0 or the exit status
 * (printed). */
int cc_out_end(const struct cc_common *o, struct outdir *od, int bad, const char *dir,
               const char *notice);

#endif
