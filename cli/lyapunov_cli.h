/* lyapunov_cli.h: the run of `tcpchaos lyapunov` without --fsle, for cli/cmd_lyapunov.c. */
#ifndef TC_LYAPUNOV_CLI_H
#define TC_LYAPUNOV_CLI_H

#include "chaos/exp_lyapunov.h"
#include "cli/chaos_cli.h"

/* Run the experiment into dir and print its report: the command's exit status. */
int lyapunov_cli_run(struct cc_common *cc, const struct scenario *sc, struct lyapunov_opts *o,
                     const char *dir);

#endif
