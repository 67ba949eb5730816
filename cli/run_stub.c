/* run_stub.c: TEMPORARY, branch `analysis` only: `run` is not on main yet, and main.c's table
 * references cmd_run. Delete this file when merging the simulator from main. */
#include "cli/cli.h"

#include <stdio.h>

int cmd_run(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "tcpchaos run: not built on this branch yet\n");
    return EXIT_FAIL;
}
