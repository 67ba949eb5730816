/* cmd_fsle.h: the --fsle half of `tcpchaos lyapunov`, for cli/cmd_lyapunov.c. */
#ifndef TC_CMD_FSLE_H
#define TC_CMD_FSLE_H

#include <stdio.h>

#include "chaos/exp_fsle.h"
#include "cli/chaos_cli.h"

/* getopt values of the --fsle options (CC_LONGOPTS uses 0x100..) */
enum {
    FSLE_OPT_DELTA0 = 0x200,
    FSLE_OPT_RATIO,
    FSLE_OPT_THRESHOLDS,
    FSLE_OPT_MAX_EVENTS,
    FSLE_OPT_PLATEAU,
    FSLE_OPT_RENORM,
    FSLE_OPT_PROBES,
    FSLE_OPT_SEED
};
/* Long options of --fsle, to append to lyapunov's table. */
#define FSLE_LONGOPTS                                                                              \
    {"delta0", required_argument, 0, FSLE_OPT_DELTA0},                                             \
        {"ratio", required_argument, 0, FSLE_OPT_RATIO},                                           \
        {"thresholds", required_argument, 0, FSLE_OPT_THRESHOLDS},                                 \
        {"max-events", required_argument, 0, FSLE_OPT_MAX_EVENTS},                                 \
        {"plateau", required_argument, 0, FSLE_OPT_PLATEAU},                                       \
        {"renorm", required_argument, 0, FSLE_OPT_RENORM},                                         \
        {"probes", required_argument, 0, FSLE_OPT_PROBES},                                         \
    {                                                                                              \
        "seed", required_argument, 0, FSLE_OPT_SEED                                                \
    }

/* The --fsle lines of the help. */
void fsle_cli_usage(FILE *fp);
/* One --fsle option c (FSLE_OPT_*) into f; *only_f names it. 0 taken, 1 bad (message printed),
 * -1 not an --fsle option. */
int fsle_cli_option(struct cc_common *cc, int c, const char *arg, struct fsle_opts *f,
                    const char **only_f);
/* Run the FSLE into dir and print its report: the command's exit status. */
int fsle_cli_run(struct cc_common *cc, const struct scenario *sc, struct fsle_opts *o,
                 const char *dir);

#endif
