/* outdir_report.c: the CLI's message and exit status for an output directory it could not
 * write (core/outdir.h does the work). */
#include <stdio.h>

#include "cli/cli.h"

int outdir_report(const struct outdir *o, const char *cmd)
{
    fprintf(stderr, "tcpchaos %s: %s\n", cmd, o->why[0] ? o->why : "output directory failed");
    return o->refused ? EXIT_BADINPUT : EXIT_FAIL;
}
