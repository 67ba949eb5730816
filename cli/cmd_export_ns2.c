/* cmd_export_ns2.c: `tcpchaos export-ns2 SCENARIO [-o FILE.tcl] [--trace FILE] [--cwnd]
 * [--set K=V]...`: an ns-2.35 script for the scenario. */
#include "cli/cli.h"
#include "net/scenario.h"
#include "ns2/export.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: tcpchaos export-ns2 SCENARIO [-o FILE.tcl] [--trace FILE] [--cwnd] "
            "[--trace-all FILE] "
            "[--set KEY=VALUE]...\n"
            "  Writes an ns-2.35 script (stdout without -o). Running it (`ns FILE.tcl`) writes\n"
            "  the trace FILE (default: FILE.tcl with .tr, or ns2.tr) for `tcpchaos import-ns2`.\n"
            "  --cwnd also traces every agent's cwnd_ and ssthresh_ (large for long runs).\n"
            "  --trace-all FILE also writes ns-2's own `$ns trace-all` queue trace to FILE\n"
            "  (compare it with `tcpchaos run --ns2-trace`).\n");
}

int cmd_export_ns2(int argc, char **argv)
{
    const char *scen = NULL, *out = NULL, *trace = NULL, *trace_all = NULL;
    const char *sets[64];
    int nsets = 0, cwnd = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return EXIT_OK;
        } else if (!strcmp(a, "-o") && more) {
            out = argv[++i];
        } else if (!strcmp(a, "--trace") && more) {
            trace = argv[++i];
        } else if (!strcmp(a, "--cwnd")) {
            cwnd = 1;
        } else if (!strcmp(a, "--trace-all") && more) {
            trace_all = argv[++i];
        } else if (!strcmp(a, "--set") && more && nsets < 64) {
            sets[nsets++] = argv[++i];
        } else if (a[0] != '-' && !scen) {
            scen = a;
        } else {
            fprintf(stderr, "tcpchaos export-ns2: unexpected argument '%s'\n", a);
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (!scen) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    char err[1200], tbuf[4096];
    struct scenario *sc = calloc(1, sizeof *sc);
    if (!sc) return EXIT_FAIL;
    if (scenario_load(sc, scen, sets, nsets, err, sizeof err) != 0 ||
        ns2_export_check(sc, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos export-ns2: %s: %s\n", scen, err);
        scenario_free(sc);
        free(sc);
        return EXIT_BADINPUT;
    }
    if (!trace) {
        size_t n = out ? strlen(out) : 0;
        if (n > 4 && !strcmp(out + n - 4, ".tcl"))
            snprintf(tbuf, sizeof tbuf, "%.*s.tr", (int)(n - 4), out);
        else
            snprintf(tbuf, sizeof tbuf, "%s", out ? "ns2.tr" : "ns2.tr");
        trace = tbuf;
    }
    if (strpbrk(trace, "{}\\\n")) {
        fprintf(stderr, "tcpchaos export-ns2: trace path '%s' has a Tcl-special character\n",
                trace);
        scenario_free(sc);
        free(sc);
        return EXIT_BADINPUT;
    }
    if (trace_all && strpbrk(trace_all, "{}\\\n")) {
        fprintf(stderr, "tcpchaos export-ns2: --trace-all path '%s' has a Tcl-special character\n",
                trace_all);
        scenario_free(sc);
        free(sc);
        return EXIT_BADINPUT;
    }
    struct ns2_export_opts o = {trace, cwnd, trace_all};
    int rc = EXIT_OK;
    if (out) {
        struct afile f;
        if (af_open(&f, out, NS2_EXPORT_MARK) != 0) {
            fprintf(stderr, "tcpchaos export-ns2: %s\n", f.why);
            rc = f.refused ? EXIT_BADINPUT : EXIT_FAIL;
        } else {
            errno = 0;
            if (af_close(&f, ns2_export_write(sc, &o, f.fp) == 0) != 0) {
                fprintf(stderr, "tcpchaos export-ns2: %s: write failed: %s (nothing written)\n",
                        out, errno ? strerror(errno) : "I/O error");
                rc = EXIT_FAIL;
            }
        }
    } else if (ns2_export_write(sc, &o, stdout) != 0 || fflush(stdout) != 0) {
        fprintf(stderr, "tcpchaos export-ns2: writing to standard output failed: %s\n",
                errno ? strerror(errno) : "I/O error");
        rc = EXIT_FAIL;
    }
    scenario_free(sc);
    free(sc);
    return rc;
}
