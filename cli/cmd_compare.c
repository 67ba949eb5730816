/* cmd_compare.c: `tcpchaos compare DIR_A DIR_B [--json]`: parse, call analysis/cmp_report.h
 * (two runs side by side), print. */
#include "analysis/cmp_report.h"
#include "cli/cli.h"

#include <string.h>

static void usage(FILE *fp)
{
    fprintf(fp, "usage: tcpchaos compare DIR_A DIR_B [--json]\n"
                "  DIR_A, DIR_B: run directories (tcpchaos run, tcpchaos import-ns2, ...).\n");
}

int cmd_compare(int argc, char **argv)
{
    const char *da = NULL, *db = NULL;
    int as_json = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            as_json = 1;
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return EXIT_OK;
        } else if (argv[i][0] != '-' && !da)
            da = argv[i];
        else if (argv[i][0] != '-' && !db)
            db = argv[i];
        else {
            fprintf(stderr, "tcpchaos compare: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (!da || !db) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    char err[4400];
    int rc = cmp_dirs(da, db, as_json, stdout, err, sizeof err);
    if (rc == 0) return EXIT_OK;
    fprintf(stderr, "tcpchaos compare: %s\n", err);
    return rc == -1 ? EXIT_BADINPUT : EXIT_FAIL;
}
