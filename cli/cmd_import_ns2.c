/* cmd_import_ns2.c: `tcpchaos import-ns2 TRACE [--cwnd-trace FILE] [--scenario FILE
 * [--set K=V]...] -o DIR`: a run directory from an ns-2 run. */
#include "cli/cli.h"
#include "net/scenario.h"
#include "ns2/import.h"
#include "ns2/trace.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: tcpchaos import-ns2 TRACE [--cwnd-trace FILE] [--scenario FILE "
            "[--set KEY=VALUE]...] -o DIR\n"
            "  TRACE: an ns-2.35 trace (drop lines `d ...`, cwnd_ traces, and the tcpchaos-*\n"
            "  lines of a `tcpchaos export-ns2` script). Writes DIR/losses.csv, cwnd.csv (when\n"
            "  cwnd_ was traced) and summary.json; see docs/ns2.md.\n");
}

static int read_file(struct ns2_trace *t, const char *path, char *err, int len)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        snprintf(err, (size_t)len, "%s: %s", path, strerror(errno));
        return -1;
    }
    int rc = ns2_trace_read(t, fp, path, err, len);
    fclose(fp);
    return rc;
}

int cmd_import_ns2(int argc, char **argv)
{
    const char *trace = NULL, *cwnd = NULL, *scen = NULL, *out = NULL;
    const char *sets[64];
    int nsets = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return EXIT_OK;
        } else if (!strcmp(a, "--cwnd-trace") && more) {
            cwnd = argv[++i];
        } else if (!strcmp(a, "--scenario") && more) {
            scen = argv[++i];
        } else if (!strcmp(a, "--set") && more && nsets < 64) {
            sets[nsets++] = argv[++i];
        } else if (!strcmp(a, "-o") && more) {
            out = argv[++i];
        } else if (a[0] != '-' && !trace) {
            trace = a;
        } else {
            fprintf(stderr, "tcpchaos import-ns2: unexpected argument '%s'\n", a);
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (!trace || !out) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    char err[1200] = "";
    struct scenario *sc = NULL;
    struct sc_bottleneck bn, *bp = NULL;
    struct ns2_trace *t = malloc(sizeof *t);
    int rc = EXIT_BADINPUT;
    if (!t) return EXIT_FAIL;
    ns2_trace_init(t);
    if (scen) {
        sc = malloc(sizeof *sc);
        if (!sc || scenario_load(sc, scen, sets, nsets, err, sizeof err) != 0) goto done;
        char why[200];
        if (scenario_bottleneck(sc, &bn, why, sizeof why) == 0) bp = &bn;
    }
    if (read_file(t, trace, err, sizeof err) || (cwnd && read_file(t, cwnd, err, sizeof err)))
        goto done;
    if (sc && t->nflows < sc->nflows) t->nflows = sc->nflows;
    if (ns2_trace_finish(t, err, sizeof err)) goto done;
    struct outdir od;
    if (outdir_begin(&od, out) != 0) {
        snprintf(err, sizeof err, "%s", od.why);
        rc = od.refused ? EXIT_BADINPUT : EXIT_FAIL;
        goto done;
    }
    struct ns2_import_src src = {trace, sc, bp};
    if (ns2_import_write(t, &src, od.tmp, err, sizeof err) != 0 || outdir_commit(&od) != 0) {
        if (!err[0]) snprintf(err, sizeof err, "%s", od.why);
        outdir_abort(&od);
        rc = EXIT_FAIL;
        goto done;
    }
    fprintf(stderr, "import-ns2: %ld drops of %d flows -> %s\n", t->ndrops, t->nflows, out);
    rc = EXIT_OK;
done:
    if (rc != EXIT_OK) fprintf(stderr, "tcpchaos import-ns2: %s\n", err);
    ns2_trace_free(t);
    free(t);
    free(sc);
    return rc;
}
