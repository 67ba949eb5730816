/* cli.h: the tcpchaos command-line tool: one function per subcommand, plus the output helpers
 * every subcommand shares (atomic run directories, progress line). */
#ifndef TC_CLI_H
#define TC_CLI_H

#include <stdio.h>

#include "core/outdir.h"

/* Exit statuses: 0 success, 1 runtime failure, 2 bad input (usage, scenario, data). */
enum { EXIT_OK = 0, EXIT_FAIL = 1, EXIT_BADINPUT = 2 };

int cmd_run(int argc, char **argv);
int cmd_analyze(int argc, char **argv);
int cmd_model(int argc, char **argv);
int cmd_export_ns2(int argc, char **argv);
int cmd_import_ns2(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_butterfly(int argc, char **argv);
int cmd_lyapunov(int argc, char **argv);
int cmd_basin(int argc, char **argv);
int cmd_orbit(int argc, char **argv);
int cmd_sweep(int argc, char **argv);

/* Numbers from argv, the whole argument (cli_num.c): 0, or -1 (the caller names the option).
 * cli_range: "A:B" with A < B. */
int cli_double(const char *s, double *v);
int cli_long(const char *s, long lo, long hi, long *v);
int cli_int(const char *s, int lo, int hi, int *v);
int cli_range(const char *s, double *a, double *b);

/* Atomic output directories and files (core/outdir.h); the CLI's report of a refusal: */
/* Prints "tcpchaos CMD: why" and returns the exit status (2 refused, 1 failed). */
int outdir_report(const struct outdir *o, const char *cmd);

#endif
