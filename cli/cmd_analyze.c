/* cmd_analyze.c: `tcpchaos analyze DIR`: read the run directory, measure (analysis/ana_run) into
 * an atomic DIR/analysis/, print the headline numbers. */
#include <stdio.h>
#include <stdlib.h>

#include "analysis/ana.h"
#include "cli/analyze.h"
#include "cli/cli.h"

int cmd_analyze(int argc, char **argv)
{
    struct ana_opts o;
    ana_opts_default(&o);
    const char *dir = NULL;
    int rc = analyze_parse(argc, argv, &o, &dir);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    struct ana_input in = {0};
    int no_summary = 0;
    char out[4200], err[4400];
    if (ana_read_dir(dir, &in, &no_summary, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos analyze: %s\n", err);
        ana_input_free(&in);
        return EXIT_BADINPUT;
    }
    size_t used = ana_input_count_from(&in, o.skip);
    if (used < 2) {
        fprintf(stderr,
                "tcpchaos analyze: %s/losses.csv: %zu loss events after --skip %g: "
                "need at least 2\n",
                dir, used, o.skip);
        ana_input_free(&in);
        return EXIT_BADINPUT;
    }
    snprintf(out, sizeof out, "%s/analysis", dir);
    struct outdir od;
    if (outdir_begin(&od, out) != 0) {
        ana_input_free(&in);
        return outdir_report(&od, "analyze");
    }
    struct ana_result *r = malloc(sizeof *r);
    rc = r ? ana_run(&o, &in, od.tmp, r, err, sizeof err) : -1;
    if (!r) snprintf(err, sizeof err, "out of memory");
    if (rc == 0 && outdir_commit(&od) != 0) {
        snprintf(err, sizeof err, "%s", od.why);
        rc = -1;
    }
    if (rc != 0) {
        outdir_abort(&od);
        fprintf(stderr, "tcpchaos analyze: %s\n", err);
    } else {
        if (r->notice[0]) fprintf(stderr, "tcpchaos analyze: note: %s\n", r->notice);
        if (!r->has_Q)
            fprintf(stderr, "tcpchaos analyze: note: loss surface omitted: %s/summary.json %s\n",
                    dir, no_summary ? "not found (give --Q)" : "has no loss_surface.Q (give --Q)");
        analyze_print(&o, r, out);
    }
    free(r);
    ana_input_free(&in);
    return rc ? EXIT_FAIL : EXIT_OK;
}
