/* main.c: dispatch `tcpchaos COMMAND ...` to the subcommand table. */
#include "cli/cli.h"
#include "core/sigclean.h"
#include "version.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

struct command {
    const char *name;
    int (*fn)(int argc, char **argv);
    const char *help;
};

static const struct command commands[] = {
    {"run", cmd_run, "run a scenario in the packet-level simulator"},
    {"analyze", cmd_analyze, "chaos analysis of a run directory (entropies, section, dimensions)"},
    {"export-ns2", cmd_export_ns2, "write an ns-2.35 script equivalent to a scenario"},
    {"import-ns2", cmd_import_ns2, "make a run directory from an ns-2 trace"},
    {"compare", cmd_compare, "compare two run directories side by side"},
    {"butterfly", cmd_butterfly, "the butterfly effect: a perturbed twin of a running simulation"},
    {"lyapunov", cmd_lyapunov, "Lyapunov exponent of the loss map, next to K1"},
    {"basin", cmd_basin, "cellular chaos: which perturbations converge back (Fig. 8)"},
    {"orbit", cmd_orbit, "exact periodic orbits: transient, period, GOY cell count"},
    {"model", cmd_model, "run a scenario in the fluid+phase model (docs/model.md)"},
    {"sweep", cmd_sweep, "parameter study: axes x ensemble x engines, one table (docs/sweeps.md)"},
};

static void usage(FILE *fp)
{
    fprintf(fp, "usage: tcpchaos COMMAND [ARGS...]   (tcpchaos COMMAND --help for details)\n\n");
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(fp, "  %-12s %s\n", commands[i].name, commands[i].help);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return EXIT_OK;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("tcpchaos %s\n", TCPCHAOS_VERSION);
        return EXIT_OK;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name)) {
            sigclean_install(commands[i].name); /* SIGINT/TERM/HUP: no temporary left behind */
            int rc = commands[i].fn(argc - 1, argv + 1);
            /* stdout is buffered: a full disk or a closed pipe shows only now (compare's
             * report, a trace on stdout); a failed write is a failure, never a silent 0 */
            if ((fflush(stdout) != 0 || ferror(stdout)) && rc == EXIT_OK) {
                fprintf(stderr, "tcpchaos %s: writing to standard output failed: %s\n",
                        commands[i].name, errno ? strerror(errno) : "I/O error");
                rc = EXIT_FAIL;
            }
            return rc;
        }
    fprintf(stderr, "tcpchaos: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return EXIT_BADINPUT;
}
