/* orbit_cli.h: the run of `tcpchaos orbit`, for cli/cmd_orbit.c. */
#ifndef TC_ORBIT_CLI_H
#define TC_ORBIT_CLI_H

#include "chaos/exp_orbit.h"
#include "cli/chaos_cli.h"

/* Run the experiment on sc into its directory and print its report: the exit status. */
int orbit_cli_run(struct cc_common *cc, const struct scenario *sc, struct orbit_exp_opts *o,
                  const struct exp_ctl *ctl);

#endif
