/* cmd_run.c: `tcpchaos run SCENARIO [-o DIR] [--duration S] [--set k=v]... [--cwnd MODE]
 * [--ns2-trace FILE] [--quiet]`: parse, run the packet-level simulator into a run directory
 * (chaos/run_write.h), print. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "chaos/run_write.h"
#include "cli/cli.h"
#include "cli/scen_opts.h"

static void run_usage(FILE *fp)
{
    fputs(
        "usage: tcpchaos run SCENARIO [options]\n"
        "Run SCENARIO (a libconfig file, see docs/scenarios.md) in the packet-level simulator.\n\n"
        "  -o, --output DIR     run directory (default runs/NAME); written atomically\n"
        "      --duration S     simulated seconds (overrides the scenario's duration)\n"
        "      --set KEY=VALUE  override any scenario setting, e.g. tcp.windowInit_=1,\n"
        "                       flows.tcp2.start=0.5, links.r0-r1.limit=80 (repeatable)\n"
        "      --cwnd MODE      cwnd.csv: 'every' change, a sample interval DT (s), or 'off'\n"
        "      --windows MODE   losses.csv: 'all' flows' windows per loss, 'loser' only, or\n"
        "                       'auto' (all up to 64 flows; the default)\n"
        "      --ns2-trace FILE also write an ns-2 queue trace (+ - r d lines) to FILE,\n"
        "                       byte-compatible with ns-2.35's trace-all; '-' for stdout\n"
        "  -q, --quiet          no per-flow table on stdout\n"
        "  -h, --help           this help\n\n"
        "Outputs: DIR/losses.csv, DIR/summary.json, DIR/cwnd.csv (docs/formats.md).\n"
        "Exit status: 0 done, 1 runtime failure, 2 bad scenario or options.\n",
        fp);
}

static void progress(void *ctx, const struct rw_progress *p)
{
    (void)ctx;
    double eps = p->elapsed > 0 ? (double)p->events / p->elapsed : 0;
    double eta = p->frac > 0 ? p->elapsed * (1 - p->frac) / p->frac : 0;
    fprintf(stderr, "\r[%s] t=%.0f/%.0f s  %5.1f%%  %.2fM ev/s  ETA %.0f s   %s", p->name, p->now,
            p->end, 100 * p->frac, eps / 1e6, eta, p->final ? "\n" : "");
    fflush(stderr);
}

static int run_to_dir(const struct scenario *sc, const char *dir, int quiet)
{
    struct rw_opts o = {.wall = 1, .progress = isatty(2) ? progress : NULL, .every = 0.25};
    struct rw_result res;
    char err[4400];
    int rc = rw_dir(sc, NULL, dir, &o, &res, err, sizeof err);
    if (rc != RW_OK) {
        fprintf(stderr, "tcpchaos run: %s\n", err);
        return rc == RW_REFUSED ? EXIT_BADINPUT : EXIT_FAIL;
    }
    if (!quiet) {
        FILE *fp = strcmp(sc->ns2_trace, "-") ? stdout : stderr; /* stdout carries the trace */
        double wall = res.wall;
        fprintf(fp, "%s: %.0f simulated s, %llu loss events, %.2f s wall (%.1fM events/s)\n",
                sc->name, res.st.sim_seconds, (unsigned long long)res.st.losses, wall,
                wall > 0 ? (double)res.st.events / wall / 1e6 : 0);
        summary_print(fp, sc, &res.st);
        fprintf(fp, "outputs: %s/ (losses.csv, summary.json%s)\n", dir,
                sc->cwnd ? ", cwnd.csv" : "");
    }
    rw_result_free(&res);
    return EXIT_OK;
}

int cmd_run(int argc, char **argv)
{
    struct scen_opts o;
    int rc = scen_opts_parse(&o, "run", argc, argv, 1, run_usage);
    if (rc >= 0) return rc;
    struct scenario sc;
    if ((rc = scen_opts_load(&o, &sc)) != 0) return rc;
    char dflt[256];
    const char *out = scen_opts_outdir(&o, &sc, "", dflt, sizeof dflt);
    rc = out ? run_to_dir(&sc, out, o.quiet) : EXIT_FAIL;
    scenario_free(&sc);
    return rc;
}
