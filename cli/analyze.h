/* analyze.h: the pieces of `tcpchaos analyze` (cmd_analyze.c): its help, its options and its
 * report on stdout. The measurements live in analysis/ (ana.h). */
#ifndef TC_ANALYZE_H
#define TC_ANALYZE_H

#include <stdio.h>

#include "analysis/ana.h"

void analyze_usage(FILE *fp);
/* argv into o and the run directory: 0 go on; -1 after --help (exit 0); else the exit status
 * (message printed). */
int analyze_parse(int argc, char **argv, struct ana_opts *o, const char **dir);
/* The headline numbers on stdout (everything is in analysis.json); out: the directory. */
void analyze_print(const struct ana_opts *o, const struct ana_result *r, const char *out);

#endif
