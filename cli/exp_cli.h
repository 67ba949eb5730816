/* exp_cli.h: the run halves of the chaos commands, for their cli/cmd_NAME.c (each in
 * cli/NAME_run.c): the experiment on the loaded scenario into its output directory, then the
 * report on stdout. Each returns the command's exit status. */
#ifndef TC_EXP_CLI_H
#define TC_EXP_CLI_H

#include "chaos/exp_butterfly.h"
#include "chaos/exp_lyapunov.h"
#include "chaos/exp_orbit.h"
#include "cli/chaos_cli.h"

/* flows: --flows LIST, or NULL (every flow) */
int butterfly_cli_run(struct cc_common *cc, const struct scenario *sc, struct butterfly_opts *o,
                      const char *flows);
int lyapunov_cli_run(struct cc_common *cc, const struct scenario *sc, struct lyapunov_opts *o,
                     const char *dir);
int orbit_cli_run(struct cc_common *cc, const struct scenario *sc, struct orbit_exp_opts *o,
                  const struct exp_ctl *ctl);

#endif
